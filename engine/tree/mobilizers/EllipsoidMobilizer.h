#pragma once
// Ellipsoid: M turns freely while Mo slides on an ellipsoid fixed in F, centred at
// Fo, with semi-axes (a, b, c) = radii along Fx, Fy, Fz; M's z axis n = R_FM z is
// the outward direction at Mo.
//   q = [q0 q1 q2]  body-fixed X-Y-Z angles (rad): R_FM = Rx(q0) Ry(q1) Rz(q2) (nq = 3)
//   u = w_FM        angular velocity of M in F, expressed in F (nu = 3); u != qdot
//   qdot = N(q) u as for BallEuler (BodyXYZKinematics.h), SINGULAR at q1 = +-pi/2.
// Mo's position is a function of n only (q2 spins M about its normal):
//   kScaledNormal (default)  p_FM = S n, S = diag(a, b, c). This is what Simbody's
//       MobilizedBody::Ellipsoid computes (RBNodeEllipsoid::calcX_FM), and so what
//       OpenSim's EllipsoidJoint simulates; Pinocchio's ellipsoid joint and Seth et al.
//       2010 use the same map. The point is on the surface, since |S^-1 p| = |n| = 1,
//       but its surface normal S^-1 n / |S^-1 n| equals n only on a sphere. (Simbody's
//       source comment speaks of "the point where the surface normal is aligned with
//       Mz"; its code, matched here, does not do that for unequal radii.)
//   kTrueNormal  p_FM = D n / s, D = diag(a^2, b^2, c^2), s = sqrt(n^T D n): the
//       surface point whose outward normal is exactly n.
// Both agree on a sphere, and at q = 0, where X_FM = (1, (0, 0, c)): unlike most
// kinds, the reference pose is NOT the identity transform (as in Simbody).
// V_FM = [w; dp/dn (w x n)], so H = [1; -J [n]x] with J = dp/dn:
//   scaled: J = S;   true: J = (D - p p^T) / s   (symmetric).
// HDotU = [0; J (w x ndot) + Jdot ndot], ndot = w x n; Jdot ndot = 0 for the scaled
// map and -(2 pdot (p.ndot) + p (pdot.ndot)) / s for the true one, pdot = J ndot
// (from Jdot = -(pdot p^T + p pdot^T)/s - J sdot/s, sdot = p.ndot).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/tree/mobilizers/BodyXYZKinematics.h"
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

/// Where Mo sits for a given normal n (see EllipsoidMobilizer.h).
enum class EllipsoidPlacement {
  kScaledNormal,  ///< p = diag(a, b, c) n: Simbody / OpenSim EllipsoidJoint
  kTrueNormal,    ///< p = D n / sqrt(n^T D n): the surface point whose normal is n
};

class EllipsoidMobilizer : public BodyXYZAnglesWithAngVelInF {
 public:
  static constexpr int kNq = 3;
  static constexpr int kNu = 3;

  /// Unit sphere.
  EllipsoidMobilizer() = default;
  /// Throws std::invalid_argument unless every radius is positive and finite.
  explicit EllipsoidMobilizer(const Vec3& radii,
                              EllipsoidPlacement placement = EllipsoidPlacement::kScaledNormal)
      : radii_(radii), placement_(placement) {
    if (!(radii.minCoeff() > 0) || !radii.allFinite()) {
      std::ostringstream out;
      out << "EllipsoidMobilizer: radii must be positive and finite; got (" << radii.x() << ", "
          << radii.y() << ", " << radii.z()
          << "); give the three semi-axis lengths along Fx, Fy, Fz";
      throw std::invalid_argument(out.str());
    }
  }

  int nq() const { return 3; }
  int nu() const { return 3; }
  static const char* kindName() { return "Ellipsoid"; }
  const Vec3& radii() const { return radii_; }
  EllipsoidPlacement placement() const { return placement_; }

  Transform calcX_FM(const double* q) const {
    return Transform(Rotation::bodyFixedXYZ(Vec3(q[0], q[1], q[2])), surfacePoint(normal(q)));
  }
  void calcH_FM(const double* q, JointMatrix<3>& H_FM) const {
    const Vec3 n = normal(q);
    const Vec3 p = surfacePoint(n);
    H_FM.topRows<3>().setIdentity();
    for (int j = 0; j < 3; ++j) H_FM.col(j).tail<3>() = applyJ(n, p, Vec3::Unit(j).cross(n));
  }
  SpatialVec calcHDotU_FM(const double* q, const double* u) const {
    const Vec3 n = normal(q);
    const Vec3 p = surfacePoint(n);
    const Vec3 w = Eigen::Map<const Vec3>(u);
    const Vec3 ndot = w.cross(n);
    Vec3 a = applyJ(n, p, w.cross(ndot));
    if (placement_ == EllipsoidPlacement::kTrueNormal) {
      const Vec3 pdot = applyJ(n, p, ndot);
      a -= (2 * p.dot(ndot) * pdot + pdot.dot(ndot) * p) / scale(n);
    }
    return spatialVec(Vec3::Zero(), a);
  }
  // calcQDot, calcQDotDot, calcUFromQDot, setDefaultQ, normalizeQ: as BallEuler's.

 private:
  /// n = R_FM z = Rx(q0) Ry(q1) z.
  static Vec3 normal(const double* q) {
    const double c0 = std::cos(q[0]), s0 = std::sin(q[0]);
    const double c1 = std::cos(q[1]), s1 = std::sin(q[1]);
    return Vec3(s1, -s0 * c1, c0 * c1);
  }
  /// s = sqrt(n^T D n) (true placement only).
  double scale(const Vec3& n) const { return std::sqrt(n.dot(radii_.cwiseAbs2().cwiseProduct(n))); }
  Vec3 surfacePoint(const Vec3& n) const {
    if (placement_ == EllipsoidPlacement::kScaledNormal) return radii_.cwiseProduct(n);
    return radii_.cwiseAbs2().cwiseProduct(n) / scale(n);
  }
  /// dp/dn applied to v (p = surfacePoint(n)).
  Vec3 applyJ(const Vec3& n, const Vec3& p, const Vec3& v) const {
    if (placement_ == EllipsoidPlacement::kScaledNormal) return radii_.cwiseProduct(v);
    return (radii_.cwiseAbs2().cwiseProduct(v) - p.dot(v) * p) / scale(n);
  }

  Vec3 radii_ = Vec3::Ones();
  EllipsoidPlacement placement_ = EllipsoidPlacement::kScaledNormal;
};

}  // namespace sinew
