// System-level behaviour: energy conservation, force elements with their own
// state variables, concurrency, allocation-free realization, build errors.
#include <doctest/doctest.h>

#include <cmath>
#include <thread>

#include "engine/forces/MobilitySpringDamper.h"
#include "engine/forces/TwoPointLinearSpring.h"
#include "engine/integrators/FixedStepIntegrator.h"
#include "tests/engine/AllocationCounter.h"
#include "tests/models/RandomTree.h"

using namespace sinew;
using namespace sinew::testing;

TEST_CASE("energy is conserved over 10 s with small-step RK4") {
  for (const ModelSpec& spec : {rodChain(2), rodChain(5), randomMixedTree(4, 6)}) {
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    State s = system->makeState();
    randomizeState(*system, s, 17);
    system->realize(s, Stage::Velocity);
    const double e0 = system->calcEnergy(s);
    FixedStepIntegrator rk4(*system, FixedStepMethod::RungeKutta4);
    double worst = 0;
    for (int i = 0; i < 20; ++i) {
      rk4.integrateTo(s, 0.5 * (i + 1), 1e-3);
      system->realize(s, Stage::Velocity);
      worst = std::max(worst, std::abs(system->calcEnergy(s) - e0));
    }
    CHECK(std::abs(s.getTime() - 10.0) < 1e-12);
    CHECK(worst <= 1e-6 * std::max(1.0, std::abs(e0)));
  }
}

TEST_CASE("a spring-mass slider oscillates at sqrt(k/m) and keeps its energy") {
  System system;
  const BodyIndex block = system.updTree().addBody(
      "block", kGround, Transform(), SliderMobilizer{}, Transform(),
      MassProperties(2.0, Vec3::Zero(), Inertia(1, 1, 1)));
  const auto& spring = system.addForce<LinearMobilitySpring>(system.getTree(), block, 0, 50.0, 0.1);
  system.buildSystem();
  State s = system.makeState();
  s.updQ()[0] = 0.3;
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  rk4.integrateTo(s, 1.0, 1e-3);
  const double omega = std::sqrt(50.0 / 2.0);
  CHECK(s.getQ()[0] == doctest::Approx(0.1 + 0.2 * std::cos(omega)).epsilon(1e-9));
  // The stiffness is an instance parameter: changing it takes effect without a rebuild.
  State stiffer = system.makeState();
  spring.setStiffness(stiffer, 200.0);
  stiffer.updQ()[0] = 0.3;
  system.realize(stiffer, Stage::Acceleration);
  CHECK(stiffer.getUDot()[0] == doctest::Approx(-200.0 * 0.2 / 2.0));
}

TEST_CASE("a two-point spring pulls bodies together with equal and opposite forces") {
  System system;
  MultibodyTree& tree = system.updTree();
  const MassProperties mp(1.0, Vec3::Zero(), Inertia(0.1, 0.1, 0.1));
  const BodyIndex a = tree.addBody("a", kGround, Transform(), FreeMobilizer{}, Transform(), mp);
  const BodyIndex b = tree.addBody("b", kGround, Transform(Vec3(2, 0, 0)), FreeMobilizer{},
                                   Transform(), mp);
  system.addForce<TwoPointLinearSpring>(a, Vec3(0.1, 0, 0), b, Vec3(-0.1, 0, 0), 10.0, 1.0);
  system.buildSystem();
  State s = system.makeState();
  system.realize(s, Stage::Acceleration);
  const auto& F = system.getAppliedForces(s).bodyForces_G;
  CHECK(F[a].tail<3>().x() == doctest::Approx(10.0 * 0.8));
  CHECK((F[a].tail<3>() + F[b].tail<3>()).norm() < 1e-14);
  CHECK(system.getTree().calcSystemMomentumAboutGroundOrigin(s).norm() == 0);
}

namespace {

// z' = (target - z) / tau, and z acts as a torque on the first mobility.
class FirstOrderTorque final : public ForceElement {
 public:
  FirstOrderTorque(double target, double tau) : ForceElement("lag"), target_(target), tau_(tau) {}
  void allocate(StateLayout& layout) override { z_ = layout.addZ("lag/torque", 0.0); }
  void calcForces(const MultibodyTree&, const State& s, ForceAccumulator& f) const override {
    f.mobilityForces[0] += s.getZ()[z_];
  }
  void calcZDot(const MultibodyTree&, const State& s, Vector& zdot) const override {
    zdot[z_] = (target_ - s.getZ()[z_]) / tau_;
  }

 private:
  double target_, tau_;
  int z_ = -1;
};

}  // namespace

TEST_CASE("a force element's state variable is integrated with the rest") {
  System system;
  system.updTree().addBody("wheel", kGround, Transform(), PinMobilizer{}, Transform(),
                           MassProperties(1.0, Vec3::Zero(), Inertia(0.5, 0.5, 0.5)));
  system.addForce<FirstOrderTorque>(2.0, 0.25);
  system.buildSystem();
  State s = system.makeState();
  CHECK(s.getZName(0) == "lag/torque");
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  rk4.integrateTo(s, 1.0, 1e-3);
  const double t = 1.0, tau = 0.25, I = 0.5;
  const double z = 2.0 * (1 - std::exp(-t / tau));
  // u = (1/I) * integral of z = (2/I) (t - tau (1 - e^{-t/tau}))
  const double u = 2.0 / I * (t - tau * (1 - std::exp(-t / tau)));
  CHECK(s.getZ()[0] == doctest::Approx(z).epsilon(1e-10));
  CHECK(s.getU()[0] == doctest::Approx(u).epsilon(1e-10));
}

/// The hook calls a CountingElement received.
struct HookCalls {
  int instance = 0, time = 0, position = 0, velocity = 0, forces = 0, zDot = 0, report = 0;
};

/// Declares the hooks it is given and counts the calls of every hook.
class CountingElement final : public ForceElement {
 public:
  CountingElement(std::string name, ForceElementHooks hooks, HookCalls& calls)
      : ForceElement(std::move(name)), hooks_(hooks), calls_(calls) {}
  ForceElementHooks getHooks() const override { return hooks_; }
  void realizeInstance(const MultibodyTree&, const State&) const override { ++calls_.instance; }
  void realizeTime(const MultibodyTree&, const State&) const override { ++calls_.time; }
  void realizePosition(const MultibodyTree&, const State&) const override { ++calls_.position; }
  void realizeVelocity(const MultibodyTree&, const State&) const override { ++calls_.velocity; }
  void calcForces(const MultibodyTree&, const State&, ForceAccumulator&) const override {
    ++calls_.forces;
  }
  void calcZDot(const MultibodyTree&, const State&, Vector&) const override { ++calls_.zDot; }
  void realizeReport(const MultibodyTree&, const State&) const override { ++calls_.report; }

 private:
  ForceElementHooks hooks_;
  HookCalls& calls_;
};

TEST_CASE("the System calls a force element's hooks only at the stages it declares") {
  System system;
  system.updTree().addBody("rod", kGround, Transform(), PinMobilizer{}, Transform(),
                           MassProperties(1.0, Vec3(0, -0.5, 0), Inertia(0.1, 0.1, 0.1)));
  HookCalls all, positionOnly, none;
  system.addForce<CountingElement>("all", ForceElementHooks{}, all);
  ForceElementHooks position = ForceElementHooks::none();
  position.realizePosition = true;
  system.addForce<CountingElement>("position only", position, positionOnly);
  system.addForce<CountingElement>("none", ForceElementHooks::none(), none);
  system.buildSystem();
  State s = system.makeState();
  system.realize(s, Stage::Report);
  CHECK(all.instance == 1);
  CHECK(all.time == 1);
  CHECK(all.position == 1);
  CHECK(all.velocity == 1);
  CHECK(all.zDot == 1);
  CHECK(all.report == 1);
  CHECK(positionOnly.position == 1);
  CHECK(positionOnly.instance + positionOnly.time + positionOnly.velocity + positionOnly.zDot +
            positionOnly.report == 0);
  CHECK(none.instance + none.time + none.position + none.velocity + none.zDot + none.report == 0);
  // calcForces is not optional.
  CHECK(all.forces == 1);
  CHECK(positionOnly.forces == 1);
  CHECK(none.forces == 1);
  // A new q realizes Position again, and only what depends on it.
  s.updQ()[0] = 0.3;
  system.realize(s, Stage::Acceleration);
  CHECK(all.time == 1);
  CHECK(all.position == 2);
  CHECK(all.velocity == 2);
  CHECK(positionOnly.position == 2);
  CHECK(none.forces == 2);
}

TEST_CASE("explicit Euler converges at first order") {
  const auto system = buildSystem(rodChain(1));
  auto finalAngle = [&](FixedStepMethod method, double h) {
    State s = system->makeState();
    s.updQ()[0] = 0.5;
    FixedStepIntegrator integrator(*system, method);
    integrator.integrateTo(s, 1.0, h);
    return s.getQ()[0];
  };
  const double exact = finalAngle(FixedStepMethod::RungeKutta4, 1e-4);
  const double e1 = std::abs(finalAngle(FixedStepMethod::ExplicitEuler, 1e-3) - exact);
  const double e2 = std::abs(finalAngle(FixedStepMethod::ExplicitEuler, 5e-4) - exact);
  CHECK(e1 / e2 == doctest::Approx(2.0).epsilon(0.05));
}

TEST_CASE("independent states realized on many threads match sequential results bitwise") {
  const auto system = buildSystem(randomMixedTree(9, 25));
  const int n = 8;
  std::vector<State> states(n, system->makeState());
  for (int i = 0; i < n; ++i) randomizeState(*system, states[i], 200 + i);
  std::vector<State> sequential = states;
  for (State& s : sequential) system->realize(s, Stage::Acceleration);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = t; i < n; i += 4)
        for (int repeat = 0; repeat < 50; ++repeat) {
          states[i].updQ()[0] += 0.0;  // invalidate, same values
          system->realize(states[i], Stage::Acceleration);
        }
    });
  for (std::thread& th : threads) th.join();
  for (int i = 0; i < n; ++i) CHECK(states[i].getUDot() == sequential[i].getUDot());
}

TEST_CASE("realize allocates nothing once the State exists") {
  for (const ModelSpec& spec : {rodChain(10), humanoid(), randomMixedTree(2, 28)}) {
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    State s = system->makeState();
    randomizeState(*system, s, 1);
    system->realize(s, Stage::Report);
    const Vector v = Vector::Ones(s.nu());
    Vector out(s.nu());
    startCountingAllocations();
    for (int i = 0; i < 10; ++i) {
      s.updQ()[0] += 1e-3;
      system->realize(s, Stage::Report);
      system->getTree().calcMInvV(s, v, out);
      system->getTree().calcMV(s, v, out);
    }
    CHECK(stopCountingAllocations() == 0);
  }
}

TEST_CASE("building a tree reports bad input clearly") {
  System system;
  MultibodyTree& tree = system.updTree();
  const MassProperties mp(1.0, Vec3::Zero(), Inertia(1, 1, 1));
  tree.addBody("a", kGround, Transform(), PinMobilizer{}, Transform(), mp);
  CHECK_THROWS_WITH_AS(tree.addBody("a", kGround, Transform(), PinMobilizer{}, Transform(), mp),
                       doctest::Contains("a body named 'a' already exists"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(tree.addBody("b", BodyIndex(7), Transform(), PinMobilizer{}, Transform(), mp),
                       doctest::Contains("unknown parent index 7"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(tree.findBody("c"), doctest::Contains("known bodies: ground, a"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(MassProperties(-1, Vec3::Zero(), Inertia()),
                       doctest::Contains("got -1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(system.makeState(), doctest::Contains("call buildSystem() first"),
                       std::logic_error);
  system.buildSystem();
  CHECK_THROWS_WITH_AS(system.updTree(), doctest::Contains("frozen"), std::logic_error);
  CHECK_THROWS_WITH_AS(system.addForce<Gravity>(Vec3(0, -1, 0)),
                       doctest::Contains("already built"), std::logic_error);
  State s = system.makeState();
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  CHECK_THROWS_WITH_AS(rk4.step(s, -1.0), doctest::Contains("got -1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(LinearMobilitySpring(system.getTree(), BodyIndex(1), 3, 1.0, 0.0),
                       doctest::Contains("has 1 mobilities; got mobility 3"),
                       std::invalid_argument);
}

TEST_CASE("a non-finite state stops the fixed-step integrator with the time") {
  System system;
  const BodyIndex b = system.updTree().addBody("b", kGround, Transform(), SliderMobilizer{},
                                               Transform(),
                                               MassProperties(1, Vec3::Zero(), Inertia(1, 1, 1)));
  system.addForce<LinearMobilitySpring>(system.getTree(), b, 0, 1e300, 0.0);
  system.buildSystem();
  State s = system.makeState();
  s.updQ()[0] = 1e10;
  FixedStepIntegrator euler(system, FixedStepMethod::ExplicitEuler);
  CHECK_THROWS_WITH_AS(euler.integrateTo(s, 1.0, 0.1), doctest::Contains("non-finite at t ="),
                       std::runtime_error);
}
