#pragma once
// Screw: rotation about the common Z axis coupled to translation along Z by the pitch.
//   q = [theta]     angle of M about Fz (rad); Mo at (0, 0, pitch * theta) in F
//   u = [thetadot]  (u = qdot)
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct ScrewMobilizer : QDotEqualsU<1> {
  static constexpr int kNq = 1;
  static constexpr int kNu = 1;
  double pitch = 0;  ///< translation per radian (m/rad)
  int nq() const { return 1; }
  int nu() const { return 1; }
  static const char* kindName() { return "Screw"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::aboutAxis(Axis::Z, q[0]), Vec3(0, 0, pitch * q[0]));
  }
  void calcH_FM(const double*, JointMatrix<1>& H_FM) const { H_FM << 0, 0, 1, 0, 0, pitch; }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }
};

}  // namespace sinew
