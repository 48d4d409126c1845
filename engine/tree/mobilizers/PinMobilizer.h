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
  Transform calcX_GM(const Rotation& R_GF, const Vec3& p_GF, const double* q) const {
    return Transform(R_GF.postRotateAboutZ(q[0]), p_GF);
  }
  void calcH_FM_InG(const Mat33& R_GF, Matrix6x6& H_G) const {
    H_G.col(0).head<3>() = R_GF.col(2);
    H_G.col(0).tail<3>().setZero();
  }
};

}  // namespace sinew
