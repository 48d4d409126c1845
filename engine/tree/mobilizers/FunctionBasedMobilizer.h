#pragma once
// FunctionBased: up to six coordinates driving three rotations and three translations
// through functions of the coordinates (OpenSim's CustomJoint / SpatialTransform,
// Simbody's MobilizedBody::FunctionBased).
//   q = [q0 .. q(n-1)]  the mobilizer's n coordinates, 1 <= n <= 6 (nq = n)
//   u = qdot            (nu = n)
// Six axes, in this order: rotation1..3 with unit directions a1..a3 and translation1..3
// with unit directions b1..b3, all given in F; axis i displaces by f_i(x_i), where x_i
// lists the coordinates the axis's function takes (its `coordinates`, one per argument):
//   R_FM = R(f1, a1) R(f2, a2) R(f3, a3)   body-fixed: a2 turns with rotation 1, a3 with 1 and 2
//   p_FM = f4 b1 + f5 b2 + f6 b3           in F, not rotated
// An axis without a function displaces by 0 (OpenSim's Constant(0)).
// With e1 = a1, e2 = R1 a2, e3 = R1 R2 a3 (the axes in F) and fdot_i = sum_j df_i/dq_j u_j:
//   column j of H = [sum_i<3 e_i df_i/dq_j;  sum_k b_k df_(3+k)/dq_j]
//   HDotU = [sum_i<3 e_i fbias_i + (e1 fdot1) x e2 fdot2 + (e1 fdot1 + e2 fdot2) x e3 fdot3;
//            sum_k b_k fbias_(3+k)],   fbias_i = sum_jk d2f_i/dq_j dq_k u_j u_k.
// calcX_FM, calcH_FM and calcHDotU_FM do not allocate; the functions are shared
// (immutable), so copying the mobilizer is cheap and copies share them.
#include <array>
#include <memory>
#include <vector>

#include "engine/math/Function.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

/// One axis of a FunctionBasedMobilizer, as given by the model builder.
struct FunctionBasedAxis {
  /// f(x); null for no displacement (then `coordinates` must be empty).
  std::shared_ptr<const Function> function;
  /// f's arguments: indices into the mobilizer's q, one per argument (a coordinate may
  /// appear in several axes).
  std::vector<int> coordinates;
  /// Direction in F (normalized at construction; must be non-zero).
  Vec3 axis = Vec3::UnitX();
};

class FunctionBasedMobilizer {
 public:
  static constexpr int kNq = Eigen::Dynamic;
  static constexpr int kNu = Eigen::Dynamic;
  static constexpr int kNumAxes = 6;
  static constexpr int kMaxArguments = kMaxMobilities;

  /// rotation1..3, translation1..3: "rotation1" etc. as in OpenSim's SpatialTransform.
  static const char* axisName(int axis);
  /// Axes X, Y, Z, X, Y, Z without functions: a starting point to fill in.
  static std::array<FunctionBasedAxis, kNumAxes> unitAxes();

  /// Validates and throws std::invalid_argument naming the axis: coordinate count
  /// 1..6; per axis a non-zero direction, a function taking at most 6 arguments with
  /// second derivatives, one in-range coordinate index per argument.
  FunctionBasedMobilizer(int numCoordinates, const std::array<FunctionBasedAxis, kNumAxes>& axes);

  int nq() const { return n_; }
  int nu() const { return n_; }
  static const char* kindName() { return "FunctionBased"; }

  Transform calcX_FM(const double* q) const;
  /// H_FM is resized to 6 x nu() (within its fixed capacity; no allocation).
  void calcH_FM(const double* q, JointMatrix<Eigen::Dynamic>& H_FM) const;
  SpatialVec calcHDotU_FM(const double* q, const double* u) const;

  void calcQDot(const double*, const double* u, double* qdot) const { std::copy(u, u + n_, qdot); }
  void calcQDotDot(const double*, const double*, const double* udot, double* qdotdot) const {
    std::copy(udot, udot + n_, qdotdot);
  }
  void calcUFromQDot(const double*, const double* qdot, double* u) const {
    std::copy(qdot, qdot + n_, u);
  }
  void setDefaultQ(double* q) const { std::fill(q, q + n_, 0.0); }
  bool normalizeQ(double*) const { return false; }

  /// The axis directions in F after normalization (0..2 rotations, 3..5 translations).
  const Vec3& axisDirection(int axis) const { return axes_[axis].direction; }
  /// Axis `axis` as given (direction normalized), e.g. to rebuild the mobilizer elsewhere.
  FunctionBasedAxis getAxis(int axis) const {
    const AxisData& a = axes_.at(static_cast<std::size_t>(axis));
    FunctionBasedAxis given;
    given.function = a.function;
    given.coordinates.assign(a.coordinates.begin(), a.coordinates.begin() + a.numArguments);
    given.axis = a.direction;
    return given;
  }

 private:
  // One axis, flattened so that evaluation needs no heap: the argument indices live
  // in a fixed array.
  struct AxisData {
    std::shared_ptr<const Function> function;  // null: f = 0
    std::array<int, kMaxArguments> coordinates{};
    int numArguments = 0;
    Vec3 direction = Vec3::UnitX();
  };
  // f_i(q), and its rate and velocity-product terms for given u.
  double value(int axis, const double* q) const;
  double rate(int axis, const double* q, const double* u) const;
  double bias(int axis, const double* q, const double* u) const;
  // e1, e2, e3: the rotation axes in F at q (e2 = R1 a2, e3 = R1 R2 a3).
  std::array<Vec3, 3> rotationAxesInF(const double* q) const;

  int n_ = 0;
  std::array<AxisData, kNumAxes> axes_;
};

}  // namespace sinew
