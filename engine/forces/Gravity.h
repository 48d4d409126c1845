#pragma once
// Uniform gravity: a force m*g at every body's mass center.
#include "engine/system/ForceElement.h"

namespace sinew {

class Gravity final : public ForceElement {
 public:
  /// g_G: gravitational acceleration in ground, e.g. (0, -9.80665, 0).
  explicit Gravity(const Vec3& g_G, std::string name = "gravity")
      : ForceElement(std::move(name)), g_G_(g_G) {}
  const Vec3& getGravity() const { return g_G_; }

  void calcForces(const MultibodyTree& tree, const State& s,
                  ForceAccumulator& forces) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  /// -sum m g . p_GBc (zero at the ground origin).
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;

 private:
  Vec3 g_G_;
};

}  // namespace sinew
