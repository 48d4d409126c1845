#pragma once
// Free with a quaternion: unrestricted rotation and translation.
//   q = [w x y z  px py pz]  quaternion of R_FM (scalar first, need not be unit),
//                            then p_FM, Mo's position in F (nq = 7)
//   u = [w_FM  v_FMo]        angular velocity of M in F and velocity of Mo in F,
//                            both expressed in F (nu = 6); v_FMo = d/dt p_FM
//   qdot = [1/2 E(q) w_FM; v_FMo] (QuaternionKinematics.h).
// Simbody's MobilizedBody::Free in quaternion mode. H = 1 (6x6) is constant.
// The Euler-angle flavour, FreeEulerMobilizer, is in FreeEulerMobilizer.h (included
// here so that Mobilizer.h sees the whole Free family through this header).
#include "engine/tree/mobilizers/FreeEulerMobilizer.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"
#include "engine/tree/mobilizers/QuaternionKinematics.h"

namespace sinew {

struct FreeMobilizer {
  static constexpr int kNq = 7;
  static constexpr int kNu = 6;
  int nq() const { return 7; }
  int nu() const { return 6; }
  static const char* kindName() { return "Free"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::fromQuaternion(Quaternion(q[0], q[1], q[2], q[3])),
                     Vec3(q[4], q[5], q[6]));
  }
  void calcH_FM(const double*, JointMatrix<6>& H_FM) const { H_FM.setIdentity(); }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }

  void calcQDot(const double* q, const double* u, double* qdot) const {
    quaternionDotFromAngVelInF(q, Eigen::Map<const Vec3>(u), qdot);
    std::copy(u + 3, u + 6, qdot + 4);
  }
  void calcQDotDot(const double* q, const double* u, const double* udot, double* qdotdot) const {
    quaternionDotDotFromAngAccelInF(q, Eigen::Map<const Vec3>(u), Eigen::Map<const Vec3>(udot),
                                    qdotdot);
    std::copy(udot + 3, udot + 6, qdotdot + 4);
  }
  void calcUFromQDot(const double* q, const double* qdot, double* u) const {
    Eigen::Map<Vec3>{u} = angVelInFFromQuaternionDot(q, qdot);
    std::copy(qdot + 4, qdot + 7, u + 3);
  }
  void setDefaultQ(double* q) const {
    std::fill(q, q + 7, 0.0);
    q[0] = 1;
  }
  bool normalizeQ(double* q) const {
    normalizeQuaternion(q);
    return true;
  }
};

}  // namespace sinew
