// Controls: own values, controllers' contributions, clamping, invalidation,
// and a PD controller driving a pendulum (engine/controls).
#include <doctest/doctest.h>

#include <cmath>

#include "engine/forces/Gravity.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "engine/system/System.h"

using namespace sinew;

namespace {

/// tau = control on mobility 0 of body 1.
class JointMotor final : public ControlledElement {
 public:
  using ControlledElement::ControlledElement;
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override {
    f.mobilityForces[tree.getBody(BodyIndex(1)).uStart] += getControl(s);
  }
};

/// Adds a constant to one control.
class ConstantController final : public ControllerElement {
 public:
  ConstantController(int control, double value)
      : ControllerElement("constant"), control_(control), value_(value) {}
  void addInControls(const MultibodyTree&, const State&, Vector& controls) const override {
    controls[control_] += value_;
  }

 private:
  int control_;
  double value_;
};

/// tau = kp (q_target - q) - kv u on the pendulum (guide 4.1's PD pattern).
class PdController final : public ControllerElement {
 public:
  PdController(double kp, double kv, double target)
      : ControllerElement("pd"), kp_(kp), kv_(kv), target_(target) {}
  void addInControls(const MultibodyTree&, const State& s, Vector& controls) const override {
    controls[0] += kp_ * (target_ - s.getQ()[0]) - kv_ * s.getU()[0];
  }

 private:
  double kp_, kv_, target_;
};

struct Pendulum {
  System system;
  const JointMotor* motor = nullptr;
};

std::unique_ptr<Pendulum> makePendulum(ControlRange range, double constant = 0,
                                        bool withPd = false) {
  auto p = std::make_unique<Pendulum>();
  p->system.updTree().addBody("rod", BodyIndex(0), Transform(), PinMobilizer{}, Transform(),
                              MassProperties(1.0, Vec3(0, -0.5, 0), Inertia(1.0 / 12, 1e-6, 1.0 / 12)));
  p->system.addForce<Gravity>(Vec3(0, -9.80665, 0));
  p->motor = &p->system.addForce<JointMotor>("motor", range);
  if (constant != 0) p->system.addController(std::make_unique<ConstantController>(0, constant));
  if (withPd) p->system.addController(std::make_unique<PdController>(400.0, 40.0, 0.5));
  p->system.buildSystem();
  return p;
}

}  // namespace

TEST_CASE("controls: own value, controller contributions and clamping") {
  auto p = makePendulum({-2.0, 3.0}, 1.5);
  const System& system = p->system;
  REQUIRE(system.getNumControls() == 1);
  CHECK(&system.getControlledElement(0) == p->motor);
  State s = system.makeState();
  system.realize(s, Stage::Acceleration);
  CHECK(p->motor->getControl(s) == 1.5);  // own 0 + controller 1.5
  const double udotWithControl = s.getUDot()[0];

  p->motor->setOwnControl(s, 1.0);
  CHECK(s.getStage() == Stage::Position);
  system.realize(s, Stage::Velocity);
  CHECK(p->motor->getControl(s) == 2.5);
  p->motor->setOwnControl(s, 10.0);
  system.realize(s, Stage::Velocity);
  CHECK(p->motor->getControl(s) == 3.0);  // clamped to max
  p->motor->setOwnControl(s, -10.0);
  system.realize(s, Stage::Acceleration);
  CHECK(p->motor->getControl(s) == -2.0);  // clamped to min
  // Torque -2 instead of 1.5 changes udot by -3.5 / I about the pin (1/3 kg m^2).
  CHECK(s.getUDot()[0] - udotWithControl == doctest::Approx(-3.5 * 3.0).epsilon(1e-12));
  CHECK(system.getControls(s)[0] == -2.0);
}

TEST_CASE("controls: every State has its own control values") {
  auto p = makePendulum({});
  State a = p->system.makeState();
  State b = a;
  p->motor->setOwnControl(a, 0.7);
  p->system.realize(a, Stage::Velocity);
  p->system.realize(b, Stage::Velocity);
  CHECK(p->motor->getControl(a) == 0.7);
  CHECK(p->motor->getControl(b) == 0.0);
}

TEST_CASE("controls: errors name the element and the stage") {
  CHECK_THROWS_WITH_AS(makePendulum({1.0, 0.0}), doctest::Contains("'motor'"), std::invalid_argument);
  auto p = makePendulum({});
  State s = p->system.makeState();
  CHECK_THROWS_WITH_AS(p->motor->getControl(s), doctest::Contains("Velocity"), std::logic_error);
  CHECK_THROWS_WITH_AS(p->motor->setOwnControl(s, std::nan("")), doctest::Contains("'motor'"),
                       std::invalid_argument);
  CHECK_THROWS_AS(p->system.addController(std::make_unique<ConstantController>(0, 1.0)),
                  std::logic_error);
}

TEST_CASE("controls: a PD controller drives the pendulum to its target") {
  auto p = makePendulum({}, 0.0, /*withPd=*/true);
  RungeKuttaMersonIntegrator integrator(p->system);
  integrator.setAccuracy(1e-8);
  Manager manager(p->system, integrator);
  State final = manager.integrate(p->system.makeState(), 5.0);
  // Equilibrium of kp (0.5 - q) = m g (l/2) sin q.
  const double q = final.getQ()[0];
  CHECK(400.0 * (0.5 - q) == doctest::Approx(9.80665 * 0.5 * std::sin(q)).epsilon(1e-5));
  CHECK(std::abs(final.getU()[0]) < 1e-5);
}
