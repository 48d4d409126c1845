#pragma once
// Universal (Hooke/U joint): rotation about Fx, then about the new (once-turned) y.
//   q = [rx ry]   body-fixed X-Y angles (rad): R_FM = Rx(rx) Ry(ry); Mo stays at Fo
//   u = qdot      [rxdot rydot]
// w_FM (in F) = x rxdot + Rx(rx) y rydot; OpenSim's UniversalJoint.
#include <cmath>

#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct UniversalMobilizer : QDotEqualsU<2> {
  static constexpr int kNq = 2;
  static constexpr int kNu = 2;
  int nq() const { return 2; }
  int nu() const { return 2; }
  static const char* kindName() { return "Universal"; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::aboutAxis(Axis::X, q[0]) * Rotation::aboutAxis(Axis::Y, q[1]),
                     Vec3::Zero());
  }
  /// Columns [x; 0] and [Rx y; 0] = [(0, c0, s0); 0].
  void calcH_FM(const double* q, JointMatrix<2>& H_FM) const {
    const double c0 = std::cos(q[0]), s0 = std::sin(q[0]);
    H_FM << 1, 0,
            0, c0,
            0, s0,
            0, 0,
            0, 0,
            0, 0;
  }
  /// The second axis turns with the first: (x rxdot) x (Rx y) rydot.
  SpatialVec calcHDotU_FM(const double* q, const double* u) const {
    const double c0 = std::cos(q[0]), s0 = std::sin(q[0]);
    const double u01 = u[0] * u[1];
    return spatialVec(Vec3(0, -s0 * u01, c0 * u01), Vec3::Zero());
  }
};

}  // namespace sinew
