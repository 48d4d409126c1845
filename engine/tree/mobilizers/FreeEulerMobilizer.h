#pragma once
// FreeEuler: unrestricted rotation (body-fixed X-Y-Z angles) and translation.
//   q = [q0 q1 q2  px py pz]  angles (rad): R_FM = Rx(q0) Ry(q1) Rz(q2); then p_FM,
//                             Mo's position in F (nq = 6)
//   u = [w_FM  v_FMo]         angular velocity of M in F and velocity of Mo in F,
//                             both expressed in F (nu = 6); v_FMo = d/dt p_FM
//   qdot = [N(q) w_FM; v_FMo] with N = W^-1 (BodyXYZKinematics.h), SINGULAR at
//   q1 = +-pi/2 (cos q1 = 0), as for BallEuler.
// OpenSim's FreeJoint (Simbody's MobilizedBody::Free with setUseEulerAngles(true)).
// H = 1 (6x6) is constant.
#include "engine/tree/mobilizers/BodyXYZKinematics.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct FreeEulerMobilizer {
  static constexpr int kNq = 6;
  static constexpr int kNu = 6;
  int nq() const { return 6; }
  int nu() const { return 6; }
  static const char* kindName() { return "FreeEuler"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::bodyFixedXYZ(Vec3(q[0], q[1], q[2])), Vec3(q[3], q[4], q[5]));
  }
  void calcH_FM(const double*, JointMatrix<6>& H_FM) const { H_FM.setIdentity(); }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }

  void calcQDot(const double* q, const double* u, double* qdot) const {
    Eigen::Map<Vec3>{qdot} = bodyXYZRatesFromAngVelInF(q, Eigen::Map<const Vec3>(u));
    std::copy(u + 3, u + 6, qdot + 3);
  }
  void calcQDotDot(const double* q, const double* u, const double* udot, double* qdotdot) const {
    Eigen::Map<Vec3>{qdotdot} = bodyXYZRateDotsFromAngAccelInF(q, Eigen::Map<const Vec3>(u),
                                                               Eigen::Map<const Vec3>(udot));
    std::copy(udot + 3, udot + 6, qdotdot + 3);
  }
  void calcUFromQDot(const double* q, const double* qdot, double* u) const {
    Eigen::Map<Vec3>{u} = bodyXYZRatesToAngVelInF(q) * Eigen::Map<const Vec3>(qdot);
    std::copy(qdot + 3, qdot + 6, u + 3);
  }
  void setDefaultQ(double* q) const { std::fill(q, q + 6, 0.0); }
  bool normalizeQ(double*) const { return false; }
};

}  // namespace sinew
