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
};

}  // namespace sinew
