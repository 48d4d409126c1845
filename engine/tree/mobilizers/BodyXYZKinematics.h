#pragma once
// Kinematics of body-fixed X-Y-Z angles q = [q0 q1 q2], R_FM = Rx(q0) Ry(q1) Rz(q2),
// shared by Gimbal, BallEuler, FreeEuler and Ellipsoid.
//
// The angular velocity of M in F, expressed in F, is w_FM = W(q) qdot, whose columns
// are the three rotation axes in F (Kane, Likins & Levinson 1983, Table 2.1, 1-2-3):
//   W = [x  Rx y  Rx Ry z] = [1   0     s1  ]
//                            [0  c0  -s0 c1 ]
//                            [0  s0   c0 c1 ]         (ci = cos qi, si = sin qi)
// and its inverse N(q) = W^-1 maps w_FM (in F) to the angle rates; det W = c1, so N is
// singular at q1 = +-pi/2 (gimbal lock: x and the third axis Rx Ry z align).
#include <cmath>

#include "engine/spatial/Spatial.h"

namespace sinew {

/// W(q): qdot -> w_FM in F (columns: the rotation axes expressed in F).
inline Mat33 bodyXYZRatesToAngVelInF(const double* q) {
  const double c0 = std::cos(q[0]), s0 = std::sin(q[0]);
  const double c1 = std::cos(q[1]), s1 = std::sin(q[1]);
  Mat33 W;
  W << 1, 0, s1,
       0, c0, -s0 * c1,
       0, s0, c0 * c1;
  return W;
}

/// N(q) = W(q)^-1: w_FM in F -> qdot. Singular at cos q1 = 0 (divides by it).
inline Mat33 angVelInFToBodyXYZRates(const double* q) {
  const double c0 = std::cos(q[0]), s0 = std::sin(q[0]);
  const double c1 = std::cos(q[1]), s1 = std::sin(q[1]);
  const double t1 = s1 / c1, oc1 = 1 / c1;
  Mat33 N;
  N << 1, s0 * t1, -c0 * t1,
       0, c0, s0,
       0, -s0 * oc1, c0 * oc1;
  return N;
}

/// Wdot(q, qdot) qdot: the velocity-dependent part of dw_FM/dt (in F), so that
/// wdot_FM = W qdotdot + this. Each axis turns with the rotations before it:
/// sum_j (w of the preceding rotations) x (axis_j qdot_j).
inline Vec3 bodyXYZAngAccelBias(const double* q, const double* qdot) {
  const double c0 = std::cos(q[0]), s0 = std::sin(q[0]);
  const double c1 = std::cos(q[1]), s1 = std::sin(q[1]);
  const double d01 = qdot[0] * qdot[1], d02 = qdot[0] * qdot[2], d12 = qdot[1] * qdot[2];
  // x cross (Rx y) = (0, -s0, c0); x cross (Rx Ry z) = (0, -c0 c1, -s0 c1);
  // (Rx y) cross (Rx Ry z) = (c1, s0 s1, -c0 s1).
  return Vec3(d12 * c1,
              -d01 * s0 - d02 * c0 * c1 + d12 * s0 * s1,
              d01 * c0 - d02 * s0 * c1 - d12 * c0 * s1);
}

/// qdot = N(q) w_FM for w_FM expressed in F.
inline Vec3 bodyXYZRatesFromAngVelInF(const double* q, const Vec3& w_FM) {
  return angVelInFToBodyXYZRates(q) * w_FM;
}

/// qdotdot = N (wdot - Wdot qdot), the time derivative of N(q) w_FM
/// (Ndot = -N Wdot N, so Ndot w = -N Wdot qdot).
inline Vec3 bodyXYZRateDotsFromAngAccelInF(const double* q, const Vec3& w_FM,
                                           const Vec3& wdot_FM) {
  const Mat33 N = angVelInFToBodyXYZRates(q);
  const Vec3 qdot = N * w_FM;
  return N * (wdot_FM - bodyXYZAngAccelBias(q, qdot.data()));
}

/// The q <-> u maps of a kind whose q are body-fixed X-Y-Z angles and whose u is w_FM
/// expressed in F (BallEuler, Ellipsoid), in the manner of QDotEqualsU.
struct BodyXYZAnglesWithAngVelInF {
  void calcQDot(const double* q, const double* u, double* qdot) const {
    Eigen::Map<Vec3>{qdot} = bodyXYZRatesFromAngVelInF(q, Eigen::Map<const Vec3>(u));
  }
  void calcQDotDot(const double* q, const double* u, const double* udot, double* qdotdot) const {
    Eigen::Map<Vec3>{qdotdot} = bodyXYZRateDotsFromAngAccelInF(q, Eigen::Map<const Vec3>(u),
                                                               Eigen::Map<const Vec3>(udot));
  }
  void calcUFromQDot(const double* q, const double* qdot, double* u) const {
    Eigen::Map<Vec3>{u} = bodyXYZRatesToAngVelInF(q) * Eigen::Map<const Vec3>(qdot);
  }
  void setDefaultQ(double* q) const { q[0] = q[1] = q[2] = 0; }
  bool normalizeQ(double*) const { return false; }
};

}  // namespace sinew
