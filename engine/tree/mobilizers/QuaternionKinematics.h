#pragma once
// Kinematics of an orientation quaternion q = [w x y z] (scalar first, Rotation.h)
// of R_FM, with the angular velocity w_FM expressed in F (space frame), shared by
// Ball and Free.
//
//   qdot = 1/2 [0; w_FM] (x) q = 1/2 E(q) w_FM,   E(q) = [   -v^T     ]   v = [x y z]
//                                                         [ w 1 - [v]x ]
// (Hamilton product; with w_FM expressed in M it would be q (x) [0; w_M] and
// E = [-v^T; w 1 + [v]x] instead.) E^T E = |q|^2 1 and E^T q = 0, so
//   w_FM = 2 E(q)^T qdot / |q|^2
// is the least-squares inverse: exact for any qdot tangent to the unit sphere and
// discarding the radial (norm-changing) part otherwise. E is linear in q, so
//   qdotdot = 1/2 (E(q) wdot + E(qdot) w).
#include "engine/spatial/Spatial.h"

namespace sinew {

using QuaternionRateMatrix = Eigen::Matrix<double, 4, 3>;

/// E(q) above; q need not be unit.
inline QuaternionRateMatrix quaternionRateMatrix(const double* q) {
  QuaternionRateMatrix E;
  E << -q[1], -q[2], -q[3],
        q[0],  q[3], -q[2],
       -q[3],  q[0],  q[1],
        q[2], -q[1],  q[0];
  return E;
}

/// qdot = 1/2 E(q) w_FM (4 values written).
inline void quaternionDotFromAngVelInF(const double* q, const Vec3& w_FM, double* qdot) {
  Eigen::Map<Vec4>{qdot} = 0.5 * quaternionRateMatrix(q) * w_FM;
}

/// w_FM = 2 E(q)^T qdot / |q|^2.
inline Vec3 angVelInFFromQuaternionDot(const double* q, const double* qdot) {
  const double norm2 = Eigen::Map<const Vec4>(q).squaredNorm();
  return (2 / norm2) * (quaternionRateMatrix(q).transpose() * Eigen::Map<const Vec4>(qdot));
}

/// qdotdot = 1/2 (E(q) wdot_FM + E(qdot) w_FM) with qdot = 1/2 E(q) w_FM.
inline void quaternionDotDotFromAngAccelInF(const double* q, const Vec3& w_FM,
                                            const Vec3& wdot_FM, double* qdotdot) {
  Vec4 qdot;
  quaternionDotFromAngVelInF(q, w_FM, qdot.data());
  Eigen::Map<Vec4>{qdotdot} =
      0.5 * (quaternionRateMatrix(q) * wdot_FM + quaternionRateMatrix(qdot.data()) * w_FM);
}

/// Scales q to unit length. A zero q becomes the identity [1 0 0 0]; a non-finite q
/// stays non-finite, for the step-boundary check to report.
inline void normalizeQuaternion(double* q) {
  Eigen::Map<Vec4> quat(q);
  const double norm = quat.norm();
  if (norm == 0)
    quat << 1, 0, 0, 0;
  else
    quat /= norm;
}

}  // namespace sinew
