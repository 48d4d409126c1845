#pragma once
// Gimbal: three rotations, body-fixed X-Y-Z; Mo stays at Fo.
//   q = [q0 q1 q2]  angles (rad): R_FM = Rx(q0) Ry(q1) Rz(q2) (Rotation::bodyFixedXYZ)
//   u = qdot        the angle rates (not the angular velocity)
// w_FM (in F) = W(q) qdot (BodyXYZKinematics.h). With u = qdot, H stays finite at
// q1 = +-pi/2 but loses rank there (gimbal lock). OpenSim's GimbalJoint.
#include "engine/tree/mobilizers/BodyXYZKinematics.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct GimbalMobilizer : QDotEqualsU<3> {
  static constexpr int kNq = 3;
  static constexpr int kNu = 3;
  int nq() const { return 3; }
  int nu() const { return 3; }
  static const char* kindName() { return "Gimbal"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::bodyFixedXYZ(Vec3(q[0], q[1], q[2])), Vec3::Zero());
  }
  /// Angular rows W(q), linear rows zero.
  void calcH_FM(const double* q, JointMatrix<3>& H_FM) const {
    H_FM.topRows<3>() = bodyXYZRatesToAngVelInF(q);
    H_FM.bottomRows<3>().setZero();
  }
  SpatialVec calcHDotU_FM(const double* q, const double* u) const {
    return spatialVec(bodyXYZAngAccelBias(q, u), Vec3::Zero());
  }
};

}  // namespace sinew
