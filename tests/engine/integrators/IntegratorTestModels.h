#pragma once
// Small models with known solutions for the integrator and Manager tests.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "engine/forces/MobilitySpringDamper.h"
#include "tests/models/TestModels.h"

namespace sinew::testing {

/// x'' = -(k/m) x: a 1 kg slider on a spring of stiffness k, no gravity; x(0) = x0,
/// u(0) = 0 gives x = x0 cos(w t), w = sqrt(k).
inline std::unique_ptr<System> springSlider(double stiffness) {
  auto system = std::make_unique<System>();
  const BodyIndex block = system->updTree().addBody(
      "block", kGround, Transform(), SliderMobilizer{}, Transform(),
      MassProperties(1.0, Vec3::Zero(), Inertia(1, 1, 1)));
  system->addForce<LinearMobilitySpring>(system->getTree(), block, 0, stiffness, 0.0);
  system->buildSystem();
  return system;
}

/// Adds NaN to the mobility force of one u from time tNaN on.
class NaNForceAfter final : public ForceElement {
 public:
  NaNForceAfter(int uIndex, double tNaN) : ForceElement("nan force"), u_(uIndex), t_(tNaN) {}
  void calcForces(const MultibodyTree&, const State& s, ForceAccumulator& forces) const override {
    if (s.getTime() >= t_) forces.mobilityForces[u_] += std::numeric_limits<double>::quiet_NaN();
  }

 private:
  int u_;
  double t_;
};

/// n uniform rods "rod1".."rodn" each pinned to ground (independent pendulums, so a
/// NaN in one's force stays in that one's udot), with gravity; u[i] is rod(i+1)'s.
inline ModelSpec pendulumComb(int n) {
  ModelSpec spec;
  spec.name = "comb" + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    BodySpec b;
    b.name = "rod" + std::to_string(i + 1);
    b.parent = 0;
    b.mobilizer = PinMobilizer{};
    b.X_PF = Transform(Vec3(2.0 * i, 0, 0));
    b.massProperties = unitRod();
    spec.bodies.push_back(b);
  }
  return spec;
}

/// pendulumComb(n) with NaNForceAfter(uIndex, tNaN).
inline std::unique_ptr<System> combWithNaN(int n, int uIndex, double tNaN) {
  const ModelSpec spec = pendulumComb(n);
  auto system = std::make_unique<System>();
  MultibodyTree& tree = system->updTree();
  for (const BodySpec& b : spec.bodies)
    tree.addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM, b.massProperties);
  system->addForce<Gravity>(spec.gravity);
  system->addForce<NaNForceAfter>(uIndex, tNaN);
  system->buildSystem();
  return system;
}

/// The chain of the benchmark: every joint at q0, u = 0.
inline State chainState(const System& system, double q0) {
  State s = system.makeState();
  s.updQ().setConstant(q0);
  return s;
}

}  // namespace sinew::testing
