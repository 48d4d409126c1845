#pragma once
// BallEuler: a Ball whose orientation is three body-fixed X-Y-Z angles; Mo stays at Fo.
//   q = [q0 q1 q2]  angles (rad): R_FM = Rx(q0) Ry(q1) Rz(q2) (nq = 3)
//   u = w_FM        angular velocity of M in F, expressed in F (nu = 3); u != qdot
//   qdot = N(q) u with N = W^-1 (BodyXYZKinematics.h).
// N is SINGULAR at q1 = +-pi/2 (cos q1 = 0, gimbal lock): calcQDot and calcQDotDot
// divide by cos q1 there. H = [1; 0] itself stays regular.
// OpenSim's BallJoint (Simbody's MobilizedBody::Ball with setUseEulerAngles(true)).
#include "engine/tree/mobilizers/BodyXYZKinematics.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct BallEulerMobilizer : BodyXYZAnglesWithAngVelInF {
  static constexpr int kNq = 3;
  static constexpr int kNu = 3;
  int nq() const { return 3; }
  int nu() const { return 3; }
  static const char* kindName() { return "BallEuler"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::bodyFixedXYZ(Vec3(q[0], q[1], q[2])), Vec3::Zero());
  }
  void calcH_FM(const double*, JointMatrix<3>& H_FM) const {
    H_FM.topRows<3>().setIdentity();
    H_FM.bottomRows<3>().setZero();
  }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }
};

}  // namespace sinew
