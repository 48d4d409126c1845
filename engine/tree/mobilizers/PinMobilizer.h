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

  // Fast path used by the position pass (same result as the general one). Its
  // X_GM is the pass's own: R_GF R(Z, q) from the sin and cos it formed first.
  void calcH_FM_InG(const Mat33& R_GF, Matrix6x6& H_G) const {
    H_G.col(0).head<3>() = R_GF.col(2);
    H_G.col(0).tail<3>().setZero();
  }
};

}  // namespace sinew
