// What every Integrator shares (Integrator.h): reporting that leaves the step sequence
// alone, the final time hit exactly, bitwise repeatability, argument checks and each
// failure path with its message.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/integrators/DormandPrince54Integrator.h"
#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/integrators/SemiExplicitEulerIntegrator.h"
#include "tests/engine/integrators/IntegratorTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

std::unique_ptr<Integrator> makeIntegrator(const std::string& method, const System& system) {
  if (method == "RungeKuttaMerson") return std::make_unique<RungeKuttaMersonIntegrator>(system);
  if (method == "DormandPrince54") return std::make_unique<DormandPrince54Integrator>(system);
  if (method == "RungeKutta4") return std::make_unique<RungeKutta4Integrator>(system, 3e-3);
  return std::make_unique<SemiExplicitEulerIntegrator>(system, 1e-3);
}

const char* const kMethods[] = {"RungeKuttaMerson", "DormandPrince54", "RungeKutta4",
                                "SemiExplicitEuler"};

/// The message of the IntegrationError `run` throws (fails the test if none).
template <class F>
IntegrationError catchIntegrationError(F&& run) {
  try {
    run();
  } catch (const IntegrationError& e) {
    return e;
  }
  FAIL("no IntegrationError was thrown");
  return IntegrationError(IntegrationError::Kind::NonFinite, 0, "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("reporting at fixed intervals leaves the final state bitwise unchanged") {
  const auto system = buildSystem(rodChain(5));
  const State s0 = chainState(*system, 0.5);
  for (const char* method : kMethods) {
    CAPTURE(method);
    const auto quiet = makeIntegrator(method, *system);
    quiet->setAccuracy(1e-5);
    quiet->initialize(s0);
    const State& a = quiet->stepTo(2.0, 2.0);
    const auto chatty = makeIntegrator(method, *system);
    chatty->setAccuracy(1e-5);
    chatty->initialize(s0);
    for (int k = 1; k <= 70; ++k) {
      const State& r = chatty->stepTo(k * (2.0 / 70), 2.0);
      CHECK(r.getTime() == doctest::Approx(k * (2.0 / 70)));
    }
    const State& b = chatty->getState();
    CHECK(a.getTime() == 2.0);
    CHECK(b.getTime() == 2.0);
    CHECK(a.getQ() == b.getQ());
    CHECK(a.getU() == b.getU());
    CHECK(quiet->getStatistics().stepsTaken == chatty->getStatistics().stepsTaken);
    CHECK(quiet->getStatistics().derivativeEvaluations ==
          chatty->getStatistics().derivativeEvaluations);
  }
}

TEST_CASE("repeated runs are bitwise identical") {
  const auto system = buildSystem(humanoid());
  State s0 = system->makeState();
  randomizeState(*system, s0, 3);
  for (const char* method : kMethods) {
    CAPTURE(method);
    const auto integ = makeIntegrator(method, *system);
    integ->setAccuracy(1e-4);
    integ->initialize(s0);
    const Vector q1 = integ->stepTo(0.3, 0.3).getQ();
    const long evaluations = integ->getStatistics().derivativeEvaluations;
    integ->initialize(s0);
    const Vector q2 = integ->stepTo(0.3, 0.3).getQ();
    CHECK(q1 == q2);
    CHECK(integ->getStatistics().derivativeEvaluations == evaluations);
  }
}

TEST_CASE("the final time is hit exactly and steps stay within the step bounds") {
  const auto system = buildSystem(rodChain(3));
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e-3);
  integ.setMaximumStepSize(0.05);
  integ.initialize(chainState(*system, 0.5));
  const double tf = 1.0 / 3.0;
  while (integ.getTime() < tf) {
    const double t0 = integ.getTime();
    const State& s = integ.step(tf);
    CHECK(s.getTime() - t0 <= 0.05 * (1 + 1e-3));
  }
  CHECK(integ.getTime() == tf);
  CHECK(integ.getAdvancedTime() == tf);
  // Further calls at the final time do nothing.
  const long taken = integ.getStatistics().stepsTaken;
  integ.step(tf);
  integ.stepTo(tf, tf);
  CHECK(integ.getStatistics().stepsTaken == taken);
}

TEST_CASE("settings and call order are checked") {
  const auto system = buildSystem(rodChain(2));
  RungeKuttaMersonIntegrator integ(*system);
  CHECK(integ.getAccuracy() == 1e-3);
  CHECK(integ.getConstraintTolerance() == doctest::Approx(1e-4));
  integ.setAccuracy(1e-6);
  CHECK(integ.getConstraintTolerance() == doctest::Approx(1e-7));
  CHECK(integ.getInitialStepSize() == 0.01);
  CHECK_THROWS_WITH_AS(integ.setAccuracy(0), doctest::Contains("must be positive"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(integ.stepTo(1, 1), doctest::Contains("call initialize() first"),
                       std::logic_error);
  integ.setMinimumStepSize(0.1);
  integ.setMaximumStepSize(0.01);
  CHECK_THROWS_WITH_AS(integ.initialize(chainState(*system, 0.5)),
                       doctest::Contains("exceeds the maximum step size"), std::invalid_argument);
  integ.setMinimumStepSize(0);
  integ.initialize(chainState(*system, 0.5));
  integ.stepTo(0.5, 1.0);
  CHECK_THROWS_WITH_AS(integ.stepTo(0.4, 1.0), doctest::Contains("report times must not decrease"),
                       std::invalid_argument);
  integ.stepTo(1.0, 1.0);
  CHECK_THROWS_WITH_AS(integ.stepTo(1.0, 0.5), doctest::Contains("is before the integrator's time"),
                       std::invalid_argument);
  const auto other = buildSystem(rodChain(2));
  CHECK_THROWS_AS(integ.initialize(other->makeState()), std::invalid_argument);
}

TEST_CASE("a NaN force stops an error-controlled run with the variable and the time") {
  // Body rod4's force becomes NaN at t = 1.25: attempts reaching it are rejected (the step
  // shrinks 10x each time, as in Simbody) until the step underflows just before 1.25.
  const auto system = combWithNaN(5, 3, 1.25);
  for (const char* method : {"RungeKuttaMerson", "DormandPrince54"}) {
    CAPTURE(method);
    const auto integ = makeIntegrator(method, *system);
    integ->initialize(chainState(*system, 0.5));
    const IntegrationError e = catchIntegrationError([&] { integ->stepTo(2.0, 2.0); });
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(contains(what, method));
    CHECK(e.getKind() == IntegrationError::Kind::StepSizeUnderflow);
    CHECK(contains(what, "Unable to advance time past t = 1.2"));
    CHECK(contains(what, "the time derivative of u[3] (body 'rod4', mobility 0) is NaN at t = 1.25"));
    CHECK(e.getTime() < 1.25);
    CHECK(e.getTime() > 1.2499);
    // The integrator is left at its last good state.
    CHECK(integ->getState().getTime() == e.getTime());
    CHECK(integ->getState().getU().allFinite());
  }
}

TEST_CASE("a NaN force stops a fixed-step run at once") {
  const auto system = combWithNaN(5, 3, 1.25);
  for (const char* method : {"RungeKutta4", "SemiExplicitEuler"}) {
    CAPTURE(method);
    const auto integ = makeIntegrator(method, *system);
    integ->initialize(chainState(*system, 0.5));
    const IntegrationError e = catchIntegrationError([&] { integ->stepTo(2.0, 2.0); });
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(e.getKind() == IntegrationError::Kind::NonFinite);
    CHECK(contains(what, "u[3] (body 'rod4', mobility 0) is NaN at t = 1.25"));
    CHECK(e.getTime() < 1.26);
    CHECK(e.getTime() > 1.24);
  }
}

TEST_CASE("a NaN in the initial state is named") {
  const auto system = buildSystem(rodChain(3));
  State s = chainState(*system, 0.5);
  s.updQ()[1] = std::nan("");
  RungeKuttaMersonIntegrator integ(*system);
  const IntegrationError e = catchIntegrationError([&] { integ.initialize(s); });
  CHECK(e.getKind() == IntegrationError::Kind::NonFinite);
  CHECK(std::string(e.what()) ==
        "RungeKuttaMerson: q[1] (body 'rod2', coordinate 0) is NaN at t = 0 in the initial "
        "state; set a finite initial state");
}

TEST_CASE("the step limit stops a run with its message") {
  const auto system = buildSystem(rodChain(3));
  RungeKuttaMersonIntegrator integ(*system);
  integ.setMaximumNumberOfSteps(10);
  integ.initialize(chainState(*system, 0.5));
  const IntegrationError e = catchIntegrationError([&] { integ.stepTo(10.0, 10.0); });
  CHECK(e.getKind() == IntegrationError::Kind::StepLimit);
  CHECK(contains(e.what(), "reached the maximum number of steps (10) at t = "));
  CHECK(integ.getStatistics().stepsTaken == 10);
  CHECK(e.getTime() == integ.getAdvancedTime());
}

TEST_CASE("an error test failing at the minimum step size is a step-size underflow") {
  const auto system = springSlider(1e6);
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e-8);
  integ.setMinimumStepSize(1e-2);
  State s = system->makeState();
  s.updQ()[0] = 1e-3;
  integ.initialize(s);
  const IntegrationError e = catchIntegrationError([&] { integ.stepTo(1.0, 1.0); });
  CAPTURE(std::string(e.what()));
  CHECK(e.getKind() == IntegrationError::Kind::StepSizeUnderflow);
  CHECK(contains(e.what(), "RungeKuttaMerson: Unable to advance time past t = 0: the error test "
                           "fails at the minimum step size 0.01"));
  CHECK(e.getTime() == 0);
  CHECK(integ.getState().getQ()[0] == 1e-3);
}

TEST_CASE("too many consecutive failed attempts stop a run with its message") {
  const auto system = springSlider(1e6);
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e-10);
  integ.setInitialStepSize(1.0);
  integ.setMaximumConsecutiveFailures(2);
  State s = system->makeState();
  s.updQ()[0] = 1e-3;
  integ.initialize(s);
  const IntegrationError e = catchIntegrationError([&] { integ.stepTo(1.0, 1.0); });
  CAPTURE(std::string(e.what()));
  CHECK(e.getKind() == IntegrationError::Kind::TooManyFailures);
  CHECK(contains(e.what(), "RungeKuttaMerson: too many failed steps: 2 consecutive attempts "
                           "from t = 0 were rejected"));
  CHECK(integ.getStatistics().errorTestFailures == 2);
  CHECK(integ.getStatistics().stepsTaken == 0);
}
