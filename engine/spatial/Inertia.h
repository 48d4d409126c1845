#pragma once
// Rotational inertia, mass properties, and spatial / articulated-body inertias.
#include <string>

#include "engine/spatial/Rotation.h"
#include "engine/spatial/SmallKernels.h"

namespace sinew {

/// A symmetric, positive semi-definite 3x3 rotational inertia about some point,
/// expressed in some frame, that satisfies the triangle inequality
/// (each principal moment <= the sum of the other two).
class Inertia {
 public:
  Inertia() : I_(Mat33::Zero()) {}
  /// Principal-axis form.
  Inertia(double Ixx, double Iyy, double Izz) : Inertia(Ixx, Iyy, Izz, 0, 0, 0) {}
  /// Matrix entries in OpenSim's order: Ixx Iyy Izz Ixy Ixz Iyz (the matrix
  /// entries I(0,1), I(0,2), I(1,2), not negated products). Throws
  /// std::invalid_argument naming the violated condition.
  Inertia(double Ixx, double Iyy, double Izz, double Ixy, double Ixz, double Iyz);
  /// From a full matrix; throws if it is not symmetric (to 1e-12 relative) or
  /// not a physical inertia. `context` names the component in the message.
  static Inertia fromMatrix(const Mat33& I, const std::string& context = "Inertia");

  static Inertia pointMass(double mass, const Vec3& p) { return shiftedPointInertia(mass, p); }
  static Inertia solidSphere(double mass, double radius);
  static Inertia solidBox(double mass, const Vec3& halfLengths);
  static Inertia solidCylinderAlongY(double mass, double radius, double halfHeight);
  /// Thin rod of length L along the given axis, about its center.
  static Inertia thinRod(double mass, double length, Axis axis);

  const Mat33& matrix() const { return I_; }
  Vec3 moments() const { return I_.diagonal(); }
  Vec3 products() const { return Vec3(I_(0, 1), I_(0, 2), I_(1, 2)); }

  /// Given this inertia about the mass center Bc, the inertia about a point S
  /// with p = p_BcS (parallel-axis theorem).
  Inertia shiftFromMassCenter(const Vec3& p_BcS, double mass) const;
  /// Given this inertia about a point S, the inertia about the mass center Bc
  /// with p = p_BcS. Throws if the result is not a physical inertia.
  Inertia shiftToMassCenter(const Vec3& p_BcS, double mass) const;
  /// The same inertia expressed in frame A, given R_AB (this is in B).
  Inertia reexpress(const Rotation& R_AB) const;

  Inertia operator+(const Inertia& other) const { return Inertia(I_ + other.I_, Trusted{}); }

 private:
  struct Trusted {};
  Inertia(const Mat33& I, Trusted) : I_(I) {}
  static Inertia shiftedPointInertia(double mass, const Vec3& p);
  Mat33 I_;
};

/// Mass, mass center and central inertia of a rigid body, all in the body frame B.
struct MassProperties {
  double mass = 0;
  Vec3 p_BBc = Vec3::Zero();    ///< mass center location from Bo, in B
  Inertia I_Bc_B;               ///< inertia about the mass center, in B

  MassProperties() = default;
  /// Throws std::invalid_argument for a negative or non-finite mass.
  MassProperties(double mass, const Vec3& p_BBc, const Inertia& I_Bc_B);
  /// Inertia about the body origin Bo, in B.
  Inertia inertiaAboutOrigin() const { return I_Bc_B.shiftFromMassCenter(-p_BBc, mass); }
};

/// Spatial inertia about a point O (the body origin), expressed in some frame:
///   M = [ I_O      m [c]x ]
///       [ -m [c]x  m 1    ]   with c the mass center measured from O.
/// Then the spatial momentum about O is M * [w; v_O].
struct SpatialInertia {
  double mass = 0;
  Vec3 c = Vec3::Zero();       ///< mass center from O
  Mat33 I_O = Mat33::Zero();   ///< rotational inertia about O

  SpatialMat toMatrix() const;
  SpatialVec operator*(const SpatialVec& V) const {
    const Vec3 w = V.head<3>(), v = V.tail<3>();
    return spatialVec(I_O * w + mass * c.cross(v), mass * v - mass * c.cross(w));
  }
};

/// Symmetric 6x6 articulated-body inertia P = [A B; B^T C] with A, C symmetric.
struct ArticulatedInertia {
  Mat33 A = Mat33::Zero();
  Mat33 B = Mat33::Zero();
  Mat33 C = Mat33::Zero();

  ArticulatedInertia() = default;

  static ArticulatedInertia fromSpatialInertia(const SpatialInertia& M);
  /// *this = M, in place (the inward passes start every body from its own M).
  void assign(const SpatialInertia& M);
  SpatialMat toMatrix() const;
  /// P V, reading only the upper triangles of A and C.
  SINEW_ALWAYS_INLINE SpatialVec operator*(const SpatialVec& V) const {
    const Vec3 w = V.head<3>(), v = V.tail<3>();
    return spatialVec(mulSymmetric(A, w) + mul(B, v), mulTransposed(B, w) + mulSymmetric(C, v));
  }
  /// phi(p) P phi(p)^T: the same articulated inertia taken about a point moved
  /// by -p, i.e. from child origin Bo to parent origin Po with p = p_PoBo.
  ArticulatedInertia shiftedToParent(const Vec3& p_PoBo) const;
  /// parent += phi(p) P phi(p)^T, without temporaries (the mass-matrix pass).
  SINEW_ALWAYS_INLINE void addShiftedTo(ArticulatedInertia& parent, const Vec3& p_PoBo) const;
};

inline ArticulatedInertia ArticulatedInertia::fromSpatialInertia(const SpatialInertia& M) {
  ArticulatedInertia P;
  P.assign(M);
  return P;
}

SINEW_ALWAYS_INLINE void ArticulatedInertia::assign(const SpatialInertia& M) {
  A = M.I_O;
  const Vec3 mc = M.mass * M.c;
  const double m = M.mass;
  B(0, 0) = 0, B(0, 1) = -mc.z(), B(0, 2) = mc.y();
  B(1, 0) = mc.z(), B(1, 1) = 0, B(1, 2) = -mc.x();
  B(2, 0) = -mc.y(), B(2, 1) = mc.x(), B(2, 2) = 0;
  setSymmetric(m, 0, 0, m, 0, m, C);
}

SINEW_ALWAYS_INLINE void ArticulatedInertia::addShiftedTo(ArticulatedInertia& parent,
                                                       const Vec3& p) const {
  // Reads: this P = [A B; B^T C] (A, C symmetric; only their upper triangles are
  // read) and p = p_PoBo. Writes: parent += phi(p) P phi(p)^T, i.e.
  //   A' = A + px B^T - B px - px C px,  B' = B + px C,  C' = C  (see shiftedToParent).
  // With W = -(B + px C / 2) px the update of A is the symmetric A + W + W^T, and
  // products with px are cross products: (px M).col(j) = p x M.col(j),
  // (-M px).row(j) = (p x M.row(j))^T.
  const auto cross = [&p](double x, double y, double z) {
    return Vec3(p.y() * z - p.z() * y, p.z() * x - p.x() * z, p.x() * y - p.y() * x);
  };
  const Vec3 pxC0 = cross(C(0, 0), C(0, 1), C(0, 2));
  const Vec3 pxC1 = cross(C(0, 1), C(1, 1), C(1, 2));
  const Vec3 pxC2 = cross(C(0, 2), C(1, 2), C(2, 2));
  Mat33 Y;  // B + px C / 2
  Y.col(0) = B.col(0) + 0.5 * pxC0;
  Y.col(1) = B.col(1) + 0.5 * pxC1;
  Y.col(2) = B.col(2) + 0.5 * pxC2;
  const Vec3 W0 = cross(Y(0, 0), Y(0, 1), Y(0, 2));  // rows of W, as columns
  const Vec3 W1 = cross(Y(1, 0), Y(1, 1), Y(1, 2));
  const Vec3 W2 = cross(Y(2, 0), Y(2, 1), Y(2, 2));
  const double a00 = A(0, 0) + 2 * W0.x(), a11 = A(1, 1) + 2 * W1.y();
  const double a22 = A(2, 2) + 2 * W2.z();
  const double a01 = A(0, 1) + W0.y() + W1.x();
  const double a02 = A(0, 2) + W0.z() + W2.x();
  const double a12 = A(1, 2) + W1.z() + W2.y();
  Mat33& Ap = parent.A;
  Ap(0, 0) += a00, Ap(1, 1) += a11, Ap(2, 2) += a22;
  Ap(0, 1) += a01, Ap(1, 0) += a01;
  Ap(0, 2) += a02, Ap(2, 0) += a02;
  Ap(1, 2) += a12, Ap(2, 1) += a12;
  parent.B.col(0) += B.col(0) + pxC0;
  parent.B.col(1) += B.col(1) + pxC1;
  parent.B.col(2) += B.col(2) + pxC2;
  parent.C += C;
}

}  // namespace sinew
