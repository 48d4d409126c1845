#pragma once
// Transform X_AB = (R_AB, p_AB): frame B's pose in A (guide 5.4.4). Applied to a
// point with `*` (rotated and shifted) and to a vector with `rotate`.
#include "engine/spatial/Rotation.h"

namespace sinew {

class Transform {
 public:
  Transform() : p_(Vec3::Zero()) {}
  Transform(const Rotation& R_AB, const Vec3& p_AB) : R_(R_AB), p_(p_AB) {}
  explicit Transform(const Vec3& p_AB) : p_(p_AB) {}

  const Rotation& R() const { return R_; }
  const Vec3& p() const { return p_; }
  void setR(const Rotation& R_AB) { R_ = R_AB; }
  void setP(const Vec3& p_AB) { p_ = p_AB; }
  /// R's nine entries (column-major) and then p's three, for a kernel that
  /// writes in place a pose it formed as a product of rotations (so R stays
  /// orthonormal).
  double* updStorage() { return R_.m_.data(); }
  const double* storage() const { return R_.m_.data(); }

  /// X_BA.
  Transform inverse() const {
    const Rotation R_BA = R_.transpose();
    return Transform(R_BA, -(R_BA.m_ * p_));
  }
  /// Point S measured from B's origin in B -> measured from A's origin in A.
  Vec3 operator*(const Vec3& p_BS) const { return R_.m_ * p_BS + p_; }
  /// Vector expressed in B -> the same vector expressed in A.
  Vec3 rotate(const Vec3& v_B) const { return R_.m_ * v_B; }

  friend Transform operator*(const Transform& X_AB, const Transform& X_BC) {
    return Transform(X_AB.R_ * X_BC.R_, X_AB.R_.matrix() * X_BC.p_ + X_AB.p_);
  }

 private:
  Rotation R_;
  Vec3 p_;
};
static_assert(sizeof(Transform) == 12 * sizeof(double), "Transform::updStorage: R then p");

}  // namespace sinew
