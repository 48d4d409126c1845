#pragma once
// Internal to contact/: the pieces both contact force elements share.
#include <algorithm>

#include "engine/spatial/Spatial.h"
#include "engine/state/State.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew::contact_detail {

/// A body's pose origin and spatial velocity, read once per contact pair.
struct BodyMotion {
  Vec3 p_GBo, w_GB, v_GBo;
  static BodyMotion of(const MultibodyTree& tree, const State& s, BodyIndex b) {
    const SpatialVec& V_GB = tree.getBodyVelocity(s, b);
    return {tree.getBodyTransform(s, b).p(), angular(V_GB), linear(V_GB)};
  }
  Vec3 velocityOfPoint(const Vec3& p_GP) const { return v_GBo + w_GB.cross(p_GP - p_GBo); }
  /// Force f at point P as a spatial force about Bo.
  SpatialVec forceAt(const Vec3& p_GP, const Vec3& f_G) const {
    return spatialVec((p_GP - p_GBo).cross(f_G), f_G);
  }
};

/// Friction magnitude per unit normal force, Hollars' model as Simbody's
/// ElasticFoundationForce and HuntCrossleyForce use it:
///   mu(vs) = min(vs/vt, 1) (mu_d + 2 (mu_s - mu_d) / (1 + (vs/vt)^2)) + mu_v vs,
/// a continuous ramp through zero slip (so no true stiction; drift below ~vt).
inline double frictionPerNormalForce(double slipSpeed, double transitionVelocity,
                                     double staticFriction, double dynamicFriction,
                                     double viscousFriction) {
  const double ratio = slipSpeed / transitionVelocity;
  return std::min(ratio, 1.0) *
             (dynamicFriction + 2 * (staticFriction - dynamicFriction) / (1 + ratio * ratio)) +
         viscousFriction * slipSpeed;
}

}  // namespace sinew::contact_detail
