// Semi-explicit Euler: first order, and on x'' = -x it conserves the shadow energy
// H~ = (q^2 + u^2 - h q u) / 2 exactly (to roundoff), so the energy error stays bounded
// over 1000 periods.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/integrators/SemiExplicitEulerIntegrator.h"
#include "tests/engine/integrators/IntegratorTestModels.h"

using namespace sinew;
using namespace sinew::testing;

TEST_CASE("semi-explicit Euler conserves a shadow energy over 1000 periods") {
  const auto system = springSlider(1.0);
  const double h = 0.01;
  SemiExplicitEulerIntegrator integ(*system, h);
  State s = system->makeState();
  s.updQ()[0] = 1;
  integ.initialize(s);
  const double e0 = 0.5;
  const double shadow0 = 0.5 * (1.0 - 0.0);
  double worstShadow = 0, worstEnergyEarly = 0, worstEnergyLate = 0;
  const double period = 2 * kPi;
  const long steps = static_cast<long>(1000 * period / h);
  for (long k = 0; k < steps; ++k) {
    const State& r = integ.step(1e9);
    const double q = r.getQ()[0], u = r.getU()[0];
    worstShadow = std::max(worstShadow, std::abs(0.5 * (q * q + u * u - h * q * u) - shadow0));
    const double energyError = std::abs(0.5 * (q * q + u * u) - e0) / e0;
    if (r.getTime() < 10 * period) worstEnergyEarly = std::max(worstEnergyEarly, energyError);
    if (r.getTime() > 990 * period) worstEnergyLate = std::max(worstEnergyLate, energyError);
  }
  MESSAGE("shadow energy error " << worstShadow << "; energy error early " << worstEnergyEarly
                                 << ", late " << worstEnergyLate);
  CHECK(worstShadow < 1e-11);
  CHECK(worstEnergyEarly <= h);  // O(h), bounded
  CHECK(worstEnergyLate <= 1.01 * worstEnergyEarly);
  CHECK(integ.getStatistics().derivativeEvaluations == 1 + integ.getStatistics().stepsTaken);
}

TEST_CASE("semi-explicit Euler converges with order 1") {
  const auto system = springSlider(1.0);
  std::vector<double> errors;
  for (double h : {0.02, 0.01, 0.005}) {
    SemiExplicitEulerIntegrator integ(*system, h);
    State s = system->makeState();
    s.updQ()[0] = 1;
    integ.initialize(s);
    errors.push_back(std::abs(integ.stepTo(2.0, 2.0).getQ()[0] - std::cos(2.0)));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    CAPTURE(order);
    CHECK(order > 0.9);
    CHECK(order < 1.1);
  }
}

TEST_CASE("semi-explicit Euler integrates a quaternion model and keeps it normalized") {
  const auto system = buildSystem(freeBlock());
  State s = system->makeState();
  s.updU() << 1.0, 5.0, 0.2, 0.5, 2.0, 0.0;
  system->realize(s, Stage::Velocity);
  const double e0 = system->calcEnergy(s);
  SemiExplicitEulerIntegrator integ(*system, 5e-4);
  integ.initialize(s);
  const State& f = integ.stepTo(2.0, 2.0);
  CHECK(std::abs(f.getQ().head<4>().norm() - 1) < 1e-14);
  system->realize(f, Stage::Velocity);
  CHECK(std::abs(system->calcEnergy(f) - e0) < 0.03 * std::abs(e0));  // O(h) under gravity
}
