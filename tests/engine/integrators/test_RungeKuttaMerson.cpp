// Runge-Kutta-Merson: convergence order, achieved against requested accuracy (harmonic
// oscillator, pendulum), step rejection on a stiff spring, the exact evaluation count,
// Simbody's step counts on the benchmark chain, quaternion models, allocation-free steps.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/engine/AllocationCounter.h"
#include "tests/engine/integrators/IntegratorTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

/// |q(T) - cos T| for x'' = -x from x = 1 with steps forced to h (min = max = h, an
/// accuracy so loose that no step is rejected).
double fixedStepOscillatorError(double h, double T) {
  const auto system = springSlider(1.0);
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e6);
  integ.setInitialStepSize(h);
  integ.setMinimumStepSize(h);
  integ.setMaximumStepSize(h);
  State s = system->makeState();
  s.updQ()[0] = 1;
  integ.initialize(s);
  return std::abs(integ.stepTo(T, T).getQ()[0] - std::cos(T));
}

void checkEvaluationCount(const Integrator& integ) {
  const IntegratorStatistics& st = integ.getStatistics();
  CHECK(st.derivativeEvaluations == 1 + 4 * st.stepsAttempted + st.stepsTaken);
  CHECK(st.stepsAttempted == st.stepsTaken + st.errorTestFailures + st.projectionFailures);
}

}  // namespace

TEST_CASE("RK-Merson converges with global order 4 at fixed steps") {
  std::vector<double> errors;
  for (double h : {0.2, 0.1, 0.05, 0.025}) errors.push_back(fixedStepOscillatorError(h, 4.0));
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    CAPTURE(order);
    CHECK(order > 3.9);
    CHECK(order < 4.2);
  }
}

TEST_CASE("RK-Merson keeps every step's local error at the requested accuracy") {
  // x'' = -x has the exact flow (q, u) -> (q cos h + u sin h, -q sin h + u cos h), so the
  // error each accepted step commits is known. |q|, |u| <= 1 keeps the weights absolute.
  const auto system = springSlider(1.0);
  const double T = 2 * kPi;
  double previousGlobal = 0;
  for (double acc : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
    CAPTURE(acc);
    RungeKuttaMersonIntegrator integ(*system);
    integ.setAccuracy(acc);
    State s = system->makeState();
    s.updQ()[0] = 1;
    integ.initialize(s);
    double worstLocal = 0, worstGlobal = 0;
    while (integ.getTime() < T) {
      const double t0 = integ.getTime();
      const double q0 = integ.getState().getQ()[0], u0 = integ.getState().getU()[0];
      const State& s1 = integ.step(T);
      const double h = s1.getTime() - t0;
      const double dq = s1.getQ()[0] - (q0 * std::cos(h) + u0 * std::sin(h));
      const double du = s1.getU()[0] - (-q0 * std::sin(h) + u0 * std::cos(h));
      worstLocal = std::max({worstLocal, std::abs(dq), std::abs(du)});
      worstGlobal = std::max(worstGlobal, std::abs(s1.getQ()[0] - std::cos(s1.getTime())));
    }
    MESSAGE("acc " << acc << ": worst local error " << worstLocal << ", worst global "
                   << worstGlobal << " over one period, " << integ.getStatistics().stepsTaken
                   << " steps");
    // The estimate is of the embedded 3rd-order result's error; for a linear system that
    // result is 5th order, so the estimate is about the propagated result's own error.
    CHECK(worstLocal <= 1.5 * acc);
    CHECK(worstLocal >= acc / 100);  // not wastefully conservative either
    // The global error after one period: the local errors of the steps add up.
    CHECK(worstGlobal <= 50 * acc);
    if (previousGlobal > 0) CHECK(worstGlobal < previousGlobal / 3);
    previousGlobal = worstGlobal;
    checkEvaluationCount(integ);
  }
}

TEST_CASE("RK-Merson's reports at fixed intervals track cos t within the step accuracy") {
  const auto system = springSlider(1.0);
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e-6);
  State s = system->makeState();
  s.updQ()[0] = 1;
  integ.initialize(s);
  double worst = 0;
  for (int k = 1; k <= 1000; ++k) {
    const double t = 2 * kPi * k / 1000;
    const State& r = integ.stepTo(t, 2 * kPi);
    CHECK(r.getTime() == t);
    worst = std::max(worst, std::abs(r.getQ()[0] - std::cos(t)));
  }
  CHECK(worst <= 50 * 1e-6);
  // Far fewer steps than reports: the reports come from the Hermite interpolant.
  CHECK(integ.getStatistics().stepsTaken < 100);
}

TEST_CASE("RK-Merson on a pendulum matches a tight reference within the requested accuracy") {
  const auto system = buildSystem(rodChain(2));
  const double T = 3.0;
  const State s0 = chainState(*system, 0.5);
  RungeKutta4Integrator reference(*system, 2e-4);
  reference.initialize(s0);
  const State& ref = reference.stepTo(T, T);
  const Vector qRef = ref.getQ(), uRef = ref.getU();
  double previous = 0;
  for (double acc : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
    CAPTURE(acc);
    RungeKuttaMersonIntegrator integ(*system);
    integ.setAccuracy(acc);
    integ.initialize(s0);
    const State& s = integ.stepTo(T, T);
    const double error = std::max((s.getQ() - qRef).lpNorm<Eigen::Infinity>(),
                                  (s.getU() - uRef).lpNorm<Eigen::Infinity>());
    MESSAGE("acc " << acc << ": error at t = 3 s " << error << " in "
                   << integ.getStatistics().stepsTaken << " steps");
    CHECK(error <= 10 * acc);
    if (previous > 0) CHECK(error < previous / 3);
    previous = error;
  }
}

TEST_CASE("RK-Merson rejects steps on a stiff spring and then follows it") {
  const auto system = springSlider(1e6);  // w = 1000 rad/s; the first 0.01 s step is far too long
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e-6);
  State s = system->makeState();
  s.updQ()[0] = 1e-3;
  integ.initialize(s);
  const State& f = integ.stepTo(0.05, 0.05);
  const IntegratorStatistics& st = integ.getStatistics();
  CHECK(st.errorTestFailures > 0);
  CHECK(st.projectionFailures == 0);
  checkEvaluationCount(integ);
  CHECK(f.getQ()[0] == doctest::Approx(1e-3 * std::cos(1000 * 0.05)).epsilon(1e-3).scale(1e-3));
}

TEST_CASE("RK-Merson reproduces Simbody's step sequence on the benchmark chain") {
  // Simbody 3.7 on the same model (bench Integrate/chain10_rkm*/simbody): 1153 steps,
  // 1479 attempts, 7070 realizations at 1e-4; 3662, 4211, 20507 at 1e-6.
  const auto system = buildSystem(rodChain(10));
  struct Expected { double accuracy; long taken, attempted, evaluations; };
  for (const Expected e : {Expected{1e-4, 1153, 1479, 7070}, Expected{1e-6, 3662, 4211, 20507}}) {
    CAPTURE(e.accuracy);
    RungeKuttaMersonIntegrator integ(*system);
    integ.setAccuracy(e.accuracy);
    const State s0 = chainState(*system, 0.5);
    integ.initialize(s0);
    const State& f = integ.stepTo(10, 10);
    CHECK(f.getTime() == 10.0);
    const IntegratorStatistics& st = integ.getStatistics();
    CHECK(st.stepsTaken == e.taken);
    CHECK(st.stepsAttempted == e.attempted);
    CHECK(st.derivativeEvaluations == e.evaluations);
    checkEvaluationCount(integ);
    system->realize(s0, Stage::Velocity);
    system->realize(f, Stage::Velocity);
    const double drift = std::abs(system->calcEnergy(f) - system->calcEnergy(s0)) /
                         std::abs(system->calcEnergy(s0));
    CHECK(drift < 2 * e.accuracy);
  }
}

TEST_CASE("RK-Merson keeps quaternions normalized on a tumbling block and the humanoid") {
  {
    const auto system = buildSystem(freeBlock());
    State s = system->makeState();
    s.updU() << 1.0, 5.0, 0.2, 0.5, 2.0, 0.0;  // w_FM then v_FM: near the unstable middle axis
    system->realize(s, Stage::Velocity);
    const double e0 = system->calcEnergy(s);
    RungeKuttaMersonIntegrator integ(*system);
    integ.setAccuracy(1e-6);
    integ.initialize(s);
    double worstNorm = 0;
    for (int k = 1; k <= 100; ++k) {
      const State& r = integ.stepTo(0.1 * k, 10.0);
      worstNorm = std::max(worstNorm, std::abs(r.getQ().head<4>().norm() - 1));
    }
    CHECK(worstNorm < 1e-14);
    const State& f = integ.getState();
    system->realize(f, Stage::Velocity);
    CHECK(std::abs(system->calcEnergy(f) - e0) < 1e-4 * std::abs(e0));
    checkEvaluationCount(integ);
  }
  {
    const auto system = buildSystem(humanoid());
    State s = system->makeState();
    randomizeState(*system, s, 7);
    RungeKuttaMersonIntegrator integ(*system);
    integ.setAccuracy(1e-5);
    integ.initialize(s);
    const State& f = integ.stepTo(1.0, 1.0);
    CHECK(f.getTime() == 1.0);
    const MultibodyTree& tree = system->getTree();
    for (int b = 1; b < tree.getNumBodies(); ++b) {
      const Body& body = tree.getBody(BodyIndex(b));
      if (body.nq == body.nu) continue;  // quaternion mobilizers have nq = nu + 1
      CAPTURE(body.name);
      CHECK(std::abs(f.getQ().segment<4>(body.qStart).norm() - 1) < 1e-14);
    }
    CHECK(f.getQ().allFinite());
    CHECK(f.getU().allFinite());
  }
}

TEST_CASE("RK-Merson steps without allocating") {
  const auto system = buildSystem(rodChain(10));
  RungeKuttaMersonIntegrator integ(*system);
  integ.setAccuracy(1e-6);
  integ.initialize(chainState(*system, 0.5));
  integ.stepTo(0.1, 10);  // warm up
  startCountingAllocations();
  for (int k = 2; k <= 20; ++k) integ.stepTo(0.1 * k, 10);
  const long allocations = stopCountingAllocations();
  CHECK(allocations == 0);
  CHECK(integ.getTime() == doctest::Approx(2.0));
}
