#pragma once
// Pin: rotation about the common Z axis of F and M.
//   q = [theta]  angle of M about Fz (rad)
//   u = [thetadot] (u = qdot)
#include <cmath>

#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct PinMobilizer : QDotEqualsU<1> {
  static constexpr int kNq = 1;
  static constexpr int kNu = 1;
  int nq() const { return 1; }
  int nu() const { return 1; }
  static const char* kindName() { return "Pin"; }

  Transform calcX_FM(const double* q) const { return Transform(Rotation::aboutAxis(Axis::Z, q[0]), Vec3::Zero()); }
  void calcH_FM(const double*, JointMatrix<1>& H_FM) const {
    H_FM << 0, 0, 1, 0, 0, 0;
  }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }

  // Fast paths used by the position pass (same results as the general ones).
  Transform calcX_GM(const Transform& X_GF, const double* q) const {
    return Transform(X_GF.R().postRotateAboutZ(q[0]), X_GF.p());
  }
  void calcH_FM_InG(const Mat33& R_GF, JointMatrix<1>& H) const {
    H << R_GF.col(2), Vec3::Zero();
  }
};

}  // namespace sinew
