#pragma once
// Planar: rotation about the common Z axis and translation in F's x-y plane.
//   q = [rz tx ty]  angle of M about Fz (rad); p_FM = (tx, ty, 0) in F (m), not rotated
//   u = qdot        [rzdot txdot tydot]
// OpenSim's PlanarJoint (Simbody's MobilizedBody::Planar). H is constant.
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct PlanarMobilizer : QDotEqualsU<3> {
  static constexpr int kNq = 3;
  static constexpr int kNu = 3;
  int nq() const { return 3; }
  int nu() const { return 3; }
  static const char* kindName() { return "Planar"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::aboutAxis(Axis::Z, q[0]), Vec3(q[1], q[2], 0));
  }
  /// Columns [z; 0], [0; x], [0; y].
  void calcH_FM(const double*, JointMatrix<3>& H_FM) const {
    H_FM.setZero();
    H_FM(2, 0) = 1;
    H_FM(3, 1) = 1;
    H_FM(4, 2) = 1;
  }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }
};

}  // namespace sinew
