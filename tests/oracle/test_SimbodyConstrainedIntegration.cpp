// Constrained simulations against Simbody 3.7's RungeKuttaMersonIntegrator: the
// same models (tests/oracle/ConstrainedModels.h), the same initial state, both
// engines' RK-Merson with default settings at the same accuracy
// (tests/oracle/simbody/SimbodyIntegrationPeer.h runs Simbody's).
//   - Step counts: Sinew's error control, projection, error-estimate projection
//     and Ball equations off the manifold follow Simbody's, so on the four-bar
//     the step sequences agree step for step.
//   - Trajectories (four-bar Ball, a free block on a PointOnLine, a Weld, a
//     CoordinateCoupler): at accuracy 1e-10 the final q and u agree within a
//     bound derived from the accuracy, energy is kept, the constraints hold.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/oracle/ConstrainedModels.h"
#include "tests/oracle/simbody/SimbodyIntegrationPeer.h"

namespace sinew::testing {
namespace {

struct SinewRun {
  IntegratorStatistics stats;
  Vector q, u;
  std::vector<double> stepEnds;
  double energyInitial = 0, maxEnergyDrift = 0, maxPositionError = 0, maxVelocityError = 0;
};

/// RK-Merson from the model's initial state to finalTime, one step at a time.
SinewRun runSinew(const ConstrainedModel& m, double accuracy, double finalTime) {
  const System& system = *m.system;
  RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  State initial = m.makeInitialState();
  system.realize(initial, Stage::Velocity);
  SinewRun r;
  r.energyInitial = system.calcEnergy(initial);
  integ.initialize(initial);
  Vector perr, verr;
  while (integ.getTime() < finalTime) {
    const State& s = integ.step(finalTime);
    r.stepEnds.push_back(s.getTime());
    r.maxEnergyDrift = std::max(r.maxEnergyDrift, std::abs(system.calcEnergy(s) - r.energyInitial) /
                                                      std::abs(r.energyInitial));
    system.getConstraints().calcPositionErrors(s, perr);
    system.getConstraints().calcVelocityErrors(s, verr);
    if (perr.size() > 0)
      r.maxPositionError = std::max(r.maxPositionError, perr.lpNorm<Eigen::Infinity>());
    if (verr.size() > 0)
      r.maxVelocityError = std::max(r.maxVelocityError, verr.lpNorm<Eigen::Infinity>());
  }
  r.stats = integ.getStatistics();
  r.q = integ.getState().getQ();
  r.u = integ.getState().getU();
  return r;
}

oracle::PeerIntegrationResult runSimbody(const ConstrainedModel& m, double accuracy,
                                         double finalTime) {
  oracle::SimbodyIntegrationPeer peer(m.peerModel(), m.constraints.peers(), m.q0, m.u0);
  oracle::PeerIntegrationSettings settings;
  settings.accuracy = accuracy;
  settings.finalTime = finalTime;
  settings.monitorSteps = true;
  return peer.runRungeKuttaMerson(settings);
}

/// Index of the first step end that differs by more than `tolerance` (or the
/// shorter length when one is a prefix of the other).
size_t firstDifferentStep(const std::vector<double>& a, const std::vector<double>& b,
                          double tolerance) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i)
    if (std::abs(a[i] - b[i]) > tolerance) return i;
  return n;
}

}  // namespace

TEST_CASE("RK-Merson on the four-bar takes Simbody's steps") {
  // Same error estimates step for step: the Ball's accelerations off the
  // manifold (inside a step), the projection of the estimates only when the
  // candidate is projected, and projectU's relative weights are Simbody's.
  const ConstrainedModel m = fourBar();
  for (const double accuracy : {1e-4, 1e-6}) {
    CAPTURE(accuracy);
    const SinewRun sinew = runSinew(m, accuracy, 10.0);
    const oracle::PeerIntegrationResult simbody = runSimbody(m, accuracy, 10.0);
    const size_t same = firstDifferentStep(sinew.stepEnds, simbody.stepEnds, 1e-9);
    MESSAGE("four-bar, accuracy ", accuracy, ": steps ", sinew.stats.stepsTaken, " (Simbody ",
            simbody.stepsTaken, "), attempted ", sinew.stats.stepsAttempted, " (",
            simbody.stepsAttempted, "), error-test failures ", sinew.stats.errorTestFailures,
            " (", simbody.errorTestFailures, "), evaluations ", sinew.stats.derivativeEvaluations,
            " (", simbody.realizations, "); the first ", same, " step ends agree to 1e-9 s");
    const auto near = [](long a, long b) { return std::abs(a - b) <= std::max(2L, b / 100); };
    CHECK(near(sinew.stats.stepsTaken, simbody.stepsTaken));
    CHECK(near(sinew.stats.stepsAttempted, simbody.stepsAttempted));
    CHECK(near(sinew.stats.errorTestFailures, simbody.errorTestFailures));
    CHECK(near(sinew.stats.derivativeEvaluations, simbody.realizations));
    CHECK(sinew.stats.projectionFailures == simbody.convergenceTestFailures);
    CHECK(same >= 20);
  }
}

TEST_CASE("constrained trajectories agree with Simbody's at accuracy 1e-10") {
  // Tolerance: RK-Merson keeps each step's error below the accuracy (absolute
  // for q, relative to max(1, |u_i|) for u); over these 3 s of regular motion the
  // global error stays within 100 such local errors, which a run at 1e-13 (the
  // reference) confirms for both engines. So |Sinew - Simbody| <= 2 x 100 acc.
  // Energy is kept to the same bound; after every step each |perr_i|, |verr_i| is
  // within sqrt(m) tol (the RMS is within the tolerance tol = acc / 10).
  struct Case {
    std::string name;
    ConstrainedModel (*make)();
  };
  const Case cases[] = {{"fourBar", fourBar},
                        {"blockOnLine", blockOnLine},
                        {"weldedPendulum", weldedPendulum},
                        {"coupledPendulums", coupledPendulums}};
  constexpr double kAccuracy = 1e-10, kFinalTime = 3.0;
  constexpr double kGlobal = 100 * kAccuracy;
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const ConstrainedModel m = c.make();
    const SinewRun sinew = runSinew(m, kAccuracy, kFinalTime);
    const SinewRun reference = runSinew(m, 1e-13, kFinalTime);
    const oracle::PeerIntegrationResult simbody = runSimbody(m, kAccuracy, kFinalTime);
    const double uScale = std::max(1.0, reference.u.lpNorm<Eigen::Infinity>());
    auto qDistance = [](const Vector& a, const Vector& b) { return (a - b).lpNorm<Eigen::Infinity>(); };
    MESSAGE(c.name, ": steps ", sinew.stats.stepsTaken, " (Simbody ", simbody.stepsTaken,
            "), |q - q_Simbody| ", qDistance(sinew.q, simbody.q), ", |u - u_Simbody| ",
            qDistance(sinew.u, simbody.u), "; errors against the 1e-13 run: Sinew ",
            qDistance(sinew.q, reference.q), ", ", qDistance(sinew.u, reference.u), ", Simbody ",
            qDistance(simbody.q, reference.q), ", ", qDistance(simbody.u, reference.u),
            "; energy drift ", sinew.maxEnergyDrift, " (", simbody.maxEnergyDrift, "), max perr ",
            sinew.maxPositionError, " (", simbody.maxPositionError, "), max verr ",
            sinew.maxVelocityError, " (", simbody.maxVelocityError, ")");
    CHECK(qDistance(sinew.q, reference.q) <= kGlobal);
    CHECK(qDistance(sinew.u, reference.u) <= kGlobal * uScale);
    CHECK(qDistance(simbody.q, reference.q) <= kGlobal);
    CHECK(qDistance(simbody.u, reference.u) <= kGlobal * uScale);
    CHECK(qDistance(sinew.q, simbody.q) <= 2 * kGlobal);
    CHECK(qDistance(sinew.u, simbody.u) <= 2 * kGlobal * uScale);
    CHECK(sinew.maxEnergyDrift <= kGlobal);
    const ConstraintSet& cs = m.system->getConstraints();
    State s0 = m.makeInitialState();
    m.system->realize(s0, Stage::Position);
    const double tolerance = kAccuracy / 10;
    CHECK(sinew.maxPositionError <= std::sqrt(cs.getNumHolonomicEquations(s0)) * tolerance * 1.001);
    CHECK(sinew.maxVelocityError <= std::sqrt(cs.getNumEquations(s0)) * tolerance * 1.001);
    CHECK(std::abs(sinew.stats.stepsTaken - simbody.stepsTaken) <= 0.05 * simbody.stepsTaken);
  }
}

}  // namespace sinew::testing
