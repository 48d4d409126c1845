// RK4 under the Integrator base: order 4, the exact evaluation count, and agreement
// with the stand-alone FixedStepIntegrator.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "engine/integrators/FixedStepIntegrator.h"
#include "engine/integrators/RungeKutta4Integrator.h"
#include "tests/engine/integrators/IntegratorTestModels.h"

using namespace sinew;
using namespace sinew::testing;

TEST_CASE("RK4 converges with order 4 and costs 4 evaluations a step") {
  const auto system = springSlider(1.0);
  std::vector<double> errors;
  for (double h : {0.1, 0.05, 0.025}) {
    RungeKutta4Integrator integ(*system, h);
    State s = system->makeState();
    s.updQ()[0] = 1;
    integ.initialize(s);
    errors.push_back(std::abs(integ.stepTo(4.0, 4.0).getQ()[0] - std::cos(4.0)));
    const IntegratorStatistics& st = integ.getStatistics();
    CHECK(st.stepsTaken == static_cast<long>(std::lround(4.0 / h)));
    CHECK(st.stepsAttempted == st.stepsTaken);
    CHECK(st.derivativeEvaluations == 1 + 4 * st.stepsTaken);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    CAPTURE(order);
    CHECK(order > 3.9);
    CHECK(order < 4.2);
  }
}

TEST_CASE("RK4 agrees with FixedStepIntegrator") {
  const auto system = buildSystem(rodChain(5));
  const State s0 = chainState(*system, 0.5);
  RungeKutta4Integrator integ(*system, 1e-3);
  integ.initialize(s0);
  const State& a = integ.stepTo(1.0, 1.0);
  State b = s0;
  FixedStepIntegrator old(*system, FixedStepMethod::RungeKutta4);
  old.integrateTo(b, 1.0, 1e-3);
  CHECK((a.getQ() - b.getQ()).lpNorm<Eigen::Infinity>() < 1e-12);
  CHECK((a.getU() - b.getU()).lpNorm<Eigen::Infinity>() < 1e-12);
}
