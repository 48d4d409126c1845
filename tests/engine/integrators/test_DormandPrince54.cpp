// Dormand-Prince 5(4): convergence order, achieved accuracy, first-same-as-last
// evaluation count, dense output between steps.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/integrators/DormandPrince54Integrator.h"
#include "tests/engine/integrators/IntegratorTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

double fixedStepOscillatorError(double h, double T) {
  const auto system = springSlider(1.0);
  DormandPrince54Integrator integ(*system);
  integ.setAccuracy(1e6);
  integ.setInitialStepSize(h);
  integ.setMinimumStepSize(h);
  integ.setMaximumStepSize(h);
  State s = system->makeState();
  s.updQ()[0] = 1;
  integ.initialize(s);
  return std::abs(integ.stepTo(T, T).getQ()[0] - std::cos(T));
}

}  // namespace

TEST_CASE("DOPRI5 converges with global order 5 at fixed steps") {
  std::vector<double> errors;
  for (double h : {0.2, 0.1, 0.05, 0.025}) errors.push_back(fixedStepOscillatorError(h, 4.0));
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    CAPTURE(order);
    CHECK(order > 4.8);
    CHECK(order < 5.4);
  }
}

TEST_CASE("DOPRI5 achieves the requested accuracy on the oscillator also between steps") {
  const auto system = springSlider(1.0);
  const double T = 2 * kPi;
  for (double acc : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
    CAPTURE(acc);
    DormandPrince54Integrator integ(*system);
    integ.setAccuracy(acc);
    State s = system->makeState();
    s.updQ()[0] = 1;
    integ.initialize(s);
    double worst = 0;
    for (int k = 1; k <= 500; ++k) {  // mostly dense output
      const double t = T * k / 500;
      const State& r = integ.stepTo(t, T);
      worst = std::max({worst, std::abs(r.getQ()[0] - std::cos(t)),
                        std::abs(r.getU()[0] + std::sin(t))});
    }
    MESSAGE("acc " << acc << ": worst error " << worst << " in "
                   << integ.getStatistics().stepsTaken << " steps");
    CHECK(worst <= 10 * acc);
    CHECK(worst >= acc / 100);
    const IntegratorStatistics& st = integ.getStatistics();
    // First same as last: no evaluation at the end of a step (no quaternions here).
    CHECK(st.derivativeEvaluations == 1 + 6 * st.stepsAttempted);
    CHECK(st.stepsAttempted == st.stepsTaken + st.errorTestFailures + st.projectionFailures);
  }
}

TEST_CASE("DOPRI5's dense output is more accurate than a cubic Hermite between steps") {
  // One long step of x'' = -x: the 4th-order continuous extension against the exact
  // solution at mid-step, and its convergence (error ~ h^5 at fixed theta).
  const auto system = springSlider(1.0);
  std::vector<double> errors;
  for (double h : {0.4, 0.2, 0.1}) {
    DormandPrince54Integrator integ(*system);
    integ.setAccuracy(1e6);
    integ.setInitialStepSize(h);
    State s = system->makeState();
    s.updQ()[0] = 1;
    integ.initialize(s);
    const double t = 0.37 * h;
    const State& r = integ.stepTo(t, 10.0);
    CHECK(integ.getAdvancedTime() == h);
    errors.push_back(std::abs(r.getQ()[0] - std::cos(t)));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    CAPTURE(order);
    CHECK(order > 4.5);
  }
}

TEST_CASE("DOPRI5 re-evaluates the end derivative when projection normalizes quaternions") {
  const auto system = buildSystem(freeBlock());
  State s = system->makeState();
  s.updU() << 1.0, 5.0, 0.2, 0.5, 2.0, 0.0;
  DormandPrince54Integrator integ(*system);
  integ.setAccuracy(1e-6);
  integ.initialize(s);
  const State& f = integ.stepTo(5.0, 5.0);
  CHECK(std::abs(f.getQ().head<4>().norm() - 1) < 1e-14);
  const IntegratorStatistics& st = integ.getStatistics();
  CHECK(st.derivativeEvaluations == 1 + 6 * st.stepsAttempted + st.stepsTaken);
}
