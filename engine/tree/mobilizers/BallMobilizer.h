#pragma once
// Ball (spherical) with a quaternion: three rotations; Mo stays at Fo.
//   q = [w x y z]   quaternion of R_FM, scalar first (nq = 4); need not be unit:
//                   X_FM normalizes it, normalizeQ() projects it back
//   u = w_FM        angular velocity of M in F, expressed in F (nu = 3)
//   qdot = N(q) u = 1/2 E(q) w_FM, the space-frame form qdot = 1/2 [0; w_FM] (x) q
//   (QuaternionKinematics.h); calcUFromQDot is its least-squares inverse.
// Simbody's MobilizedBody::Ball in quaternion mode. H = [1; 0] is constant.
// The Euler-angle flavour, BallEulerMobilizer, is in BallEulerMobilizer.h (included
// here so that Mobilizer.h sees the whole Ball family through this header).
#include "engine/tree/mobilizers/BallEulerMobilizer.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"
#include "engine/tree/mobilizers/QuaternionKinematics.h"

namespace sinew {

struct BallMobilizer {
  static constexpr int kNq = 4;
  static constexpr int kNu = 3;
  int nq() const { return 4; }
  int nu() const { return 3; }
  static const char* kindName() { return "Ball"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::fromQuaternion(Quaternion(q[0], q[1], q[2], q[3])), Vec3::Zero());
  }
  void calcH_FM(const double*, JointMatrix<3>& H_FM) const {
    H_FM.topRows<3>().setIdentity();
    H_FM.bottomRows<3>().setZero();
  }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }

  void calcQDot(const double* q, const double* u, double* qdot) const {
    quaternionDotFromAngVelInF(q, Eigen::Map<const Vec3>(u), qdot);
  }
  void calcQDotDot(const double* q, const double* u, const double* udot, double* qdotdot) const {
    quaternionDotDotFromAngAccelInF(q, Eigen::Map<const Vec3>(u), Eigen::Map<const Vec3>(udot),
                                    qdotdot);
  }
  void calcUFromQDot(const double* q, const double* qdot, double* u) const {
    Eigen::Map<Vec3>{u} = angVelInFFromQuaternionDot(q, qdot);
  }
  void setDefaultQ(double* q) const {
    q[0] = 1;
    q[1] = q[2] = q[3] = 0;
  }
  bool normalizeQ(double* q) const {
    normalizeQuaternion(q);
    return true;
  }
};

}  // namespace sinew
