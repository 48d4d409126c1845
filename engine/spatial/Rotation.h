#pragma once
// Rotation: a 3x3 orthonormal matrix R_AB whose columns are B's axes expressed in A
// (guide 5.4.3). Built from angle sequences, axis-angle or quaternions, and
// converted back. Construction always yields an orthonormal matrix.
#include <array>
#include <cmath>

#include "engine/spatial/SinCos.h"
#include "engine/spatial/Spatial.h"

namespace sinew {

enum class Axis { X = 0, Y = 1, Z = 2 };

/// Unit quaternion [w, x, y, z] (scalar first, as Simbody's Quaternion).
using Quaternion = Vec4;

class Rotation {
 public:
  /// The identity.
  Rotation() : m_(Mat33::Identity()) {}

  /// Wraps a matrix that is already orthonormal to working precision; throws
  /// std::invalid_argument if it is not (||R^T R - 1|| > 1e-9 or det < 0).
  static Rotation fromMatrix(const Mat33& R);
  /// Nearest orthonormal matrix to an approximate one (polar decomposition).
  static Rotation fromApproximateMatrix(const Mat33& R);

  static Rotation aboutAxis(Axis axis, double angle);
  /// Rotation by `angle` about a unit or non-unit direction (normalized; a zero
  /// direction throws std::invalid_argument).
  static Rotation aboutDirection(const Vec3& direction, double angle);
  /// Body-fixed sequence: R = R(a1, q1) * R(a2, q2) * R(a3, q3) (each axis of
  /// the frame already turned by the previous rotations). Any 3 axes with
  /// a1 != a2 and a2 != a3 (Euler and Cardan/Bryant sequences).
  static Rotation bodyFixed(const std::array<Axis, 3>& axes, const Vec3& angles);
  /// Space-fixed sequence: rotations about the fixed axes a1, then a2, then a3:
  /// R = R(a3, q3) * R(a2, q2) * R(a1, q1).
  static Rotation spaceFixed(const std::array<Axis, 3>& axes, const Vec3& angles);
  static Rotation bodyFixedXYZ(const Vec3& angles) {
    return bodyFixed({Axis::X, Axis::Y, Axis::Z}, angles);
  }
  /// From a quaternion [w x y z]; normalized first (zero throws).
  static Rotation fromQuaternion(const Quaternion& q);

  /// Angles (q1, q2, q3) of a body-fixed sequence reproducing this rotation.
  /// For Cardan sequences q2 is in [-pi/2, pi/2]; for Euler sequences in [0, pi].
  /// At a singularity (gimbal lock) q3 is set to 0.
  Vec3 toBodyFixed(const std::array<Axis, 3>& axes) const;
  Vec3 toSpaceFixed(const std::array<Axis, 3>& axes) const;
  Vec3 toBodyFixedXYZ() const { return toBodyFixed({Axis::X, Axis::Y, Axis::Z}); }
  /// Unit quaternion with w >= 0.
  Quaternion toQuaternion() const;
  /// [angle; unit axis] with angle in [0, pi]; axis (1,0,0) for the identity.
  Vec4 toAngleAxis() const;

  const Mat33& matrix() const { return m_; }
  Vec3 x() const { return m_.col(0); }
  Vec3 y() const { return m_.col(1); }
  Vec3 z() const { return m_.col(2); }
  Rotation transpose() const { return Rotation(m_.transpose(), Trusted{}); }
  Rotation inverse() const { return transpose(); }

  /// R_AC = R_AB * R(Z, angle) in 12 multiplications, from the angle's sin and cos
  /// (the position pass's Pins).
  Rotation postRotateAboutZ(const SinCos& sc) const {
    const double c = sc.cos, s = sc.sin;
    Mat33 m;
    m.col(0) = c * m_.col(0) + s * m_.col(1);
    m.col(1) = c * m_.col(1) - s * m_.col(0);
    m.col(2) = m_.col(2);
    return Rotation(m, Trusted{});
  }

  friend Rotation operator*(const Rotation& R_AB, const Rotation& R_BC) {
    return Rotation(R_AB.m_ * R_BC.m_, Trusted{});
  }
  friend Vec3 operator*(const Rotation& R_AB, const Vec3& v_B) { return R_AB.m_ * v_B; }

  /// Largest deviation of R^T R from the identity (0 for a perfect rotation).
  double orthonormalityError() const;

 private:
  struct Trusted {};
  Rotation(const Mat33& m, Trusted) : m_(m) {}
  Mat33 m_;

  friend class Transform;
  friend class RotationAboutZTerms;
};

/// R_AC(angle) = R_AB R(Z, angle) R_BC for fixed R_AB and R_BC, in its linear
/// form K0 + cos(angle) K1 + sin(angle) K2: with a_k the columns of R_AB and b_k
/// the rows of R_BC, K0 = a_2 b_2^T, K1 = a_0 b_0^T + a_1 b_1^T and
/// K2 = a_1 b_0^T - a_0 b_1^T. 18 multiplications per angle instead of the 66
/// of two products (a Pin whose frames F and M are both fixed in A and C).
class RotationAboutZTerms {
 public:
  RotationAboutZTerms() = default;
  RotationAboutZTerms(const Rotation& R_AB, const Rotation& R_BC) {
    const Mat33& A = R_AB.matrix();
    const Mat33& B = R_BC.matrix();
    K0_ = A.col(2) * B.row(2);
    K1_ = A.col(0) * B.row(0) + A.col(1) * B.row(1);
    K2_ = A.col(1) * B.row(0) - A.col(0) * B.row(1);
  }
  Rotation at(const SinCos& angle) const {
    Mat33 m;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        m(i, j) = K0_(i, j) + angle.cos * K1_(i, j) + angle.sin * K2_(i, j);
    return Rotation(m, Rotation::Trusted{});
  }

 private:
  Mat33 K0_ = Mat33::Zero(), K1_ = Mat33::Zero(), K2_ = Mat33::Zero();
};

}  // namespace sinew
