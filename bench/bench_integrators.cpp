// Integrate/<model>_<method><accuracy>/<engine>: a whole simulation per iteration.
//   chain10_rkm1e-4, _rkm1e-6: 10 s of rodChain(10) from q = 0.5 rad on every joint,
//     u = 0 (no constraints).
//   fourbar_rkm1e-4, _rkm1e-6: 10 s of the four-bar closed by a Ball
//     (tests/oracle/ConstrainedModels.h fourBar(): link lengths, masses, gravity and
//     the assembled initial state are defined there).
// RK-Merson at the accuracy, other settings default (constraint tolerance accuracy/10):
// Sinew's RungeKuttaMersonIntegrator (stepTo(10, 10)) beside Simbody's
// RungeKuttaMersonIntegrator with a TimeStepper and setFinalTime(10)
// (bench/simbody/IntegratorPeer.h). Only the simulation is timed.
// Counters, from the timed run: steps (taken), attempted, rejected (error-test
// failures; Simbody counts failed projections there too), projFail (projection
// failures), evaluations (Sinew: realizations to Acceleration; Simbody:
// getNumRealizations()), drift = |E(10) - E(0)| / |E(0)|. From one extra untimed run
// that stops after every step (same step sequence): maxDrift (over the step ends) and
// maxPerr, the largest position-constraint error |perr_i| at a step end.
//   sinew_bench --benchmark_filter='Integrate/'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/models/TestModels.h"
#include "tests/oracle/ConstrainedModels.h"

#if SINEW_HAVE_SIMBODY
#include "bench/simbody/IntegratorPeer.h"
#endif

namespace sinew::bench {
namespace {

constexpr double kFinalTime = 10.0;
constexpr double kInitialAngle = 0.5;

/// A benchmark model: its System, initial state and the plain description for Simbody.
struct Fixture {
  std::unique_ptr<System> system;
  State initial;
  oracle::PeerModel peerModel;
  std::vector<oracle::PeerConstraint> peerConstraints;
};

Fixture makeChain() {
  Fixture f;
  const testing::ModelSpec spec = testing::rodChain(10);
  f.system = testing::buildSystem(spec);
  f.initial = f.system->makeState();
  f.initial.updQ().setConstant(kInitialAngle);
  f.peerModel = testing::toPeerModel(spec, *f.system);
  return f;
}

Fixture makeFourBar() {
  testing::ConstrainedModel m = testing::fourBar();
  Fixture f;
  f.initial = m.makeInitialState();
  f.peerModel = m.peerModel();
  f.peerConstraints = m.constraints.peers();
  f.system = std::move(m.system);
  return f;
}

const Fixture& fixture(const std::string& model) {
  static const Fixture chain = makeChain();
  static const Fixture fourBar = makeFourBar();
  return model == "chain10" ? chain : fourBar;
}

struct Counts {
  double taken = 0, attempted = 0, rejected = 0, projectionFailures = 0, evaluations = 0;
  double e0 = 0, e1 = 0, maxDrift = 0, maxPerr = 0;
};

void setCounters(benchmark::State& state, const Counts& c) {
  state.counters["steps"] = c.taken;
  state.counters["attempted"] = c.attempted;
  state.counters["rejected"] = c.rejected;
  state.counters["projFail"] = c.projectionFailures;
  state.counters["evaluations"] = c.evaluations;
  state.counters["drift"] = std::abs(c.e1 - c.e0) / std::abs(c.e0);
  state.counters["maxDrift"] = c.maxDrift;
  state.counters["maxPerr"] = c.maxPerr;
}

/// Steps one at a time to kFinalTime: the largest energy drift and |perr_i| at step ends.
void monitorSinew(const Fixture& f, double accuracy, Counts& c) {
  const System& system = *f.system;
  RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  integ.initialize(f.initial);
  Vector perr;
  while (integ.getTime() < kFinalTime) {
    const State& s = integ.step(kFinalTime);
    c.maxDrift = std::max(c.maxDrift, std::abs(system.calcEnergy(s) - c.e0) / std::abs(c.e0));
    if (system.getNumConstraints() == 0) continue;
    system.getConstraints().calcPositionErrors(s, perr);
    if (perr.size() > 0) c.maxPerr = std::max(c.maxPerr, perr.lpNorm<Eigen::Infinity>());
  }
}

void integrateSinew(benchmark::State& state, const std::string& model, double accuracy) {
  const Fixture& f = fixture(model);
  const System& system = *f.system;
  RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  for (auto _ : state) {
    integ.initialize(f.initial);
    const State& final = integ.stepTo(kFinalTime, kFinalTime);
    benchmark::DoNotOptimize(final.getQ().data());
  }
  const IntegratorStatistics& st = integ.getStatistics();
  State initial = f.initial;
  system.realize(initial, Stage::Velocity);
  Counts c{static_cast<double>(st.stepsTaken),  static_cast<double>(st.stepsAttempted),
           static_cast<double>(st.errorTestFailures), static_cast<double>(st.projectionFailures),
           static_cast<double>(st.derivativeEvaluations), system.calcEnergy(initial),
           system.calcEnergy(integ.getState())};
  monitorSinew(f, accuracy, c);
  setCounters(state, c);
}

#if SINEW_HAVE_SIMBODY
void integrateSimbody(benchmark::State& state, const std::string& model, double accuracy) {
  const Fixture& f = fixture(model);
  SimbodyIntegrationPeer peer(f.peerModel, f.peerConstraints, f.initial.getQ(), f.initial.getU());
  PeerIntegrationSettings settings;
  settings.accuracy = accuracy;
  settings.finalTime = kFinalTime;
  PeerIntegrationResult r;
  for (auto _ : state) {
    r = peer.runRungeKuttaMerson(settings);
    benchmark::DoNotOptimize(&r);  // (a double through DoNotOptimize's "+r" comes back garbled)
  }
  settings.monitorSteps = true;
  const PeerIntegrationResult monitored = peer.runRungeKuttaMerson(settings);
  const double projectionFailures = static_cast<double>(r.qProjectionFailures + r.uProjectionFailures);
  setCounters(state, Counts{static_cast<double>(r.stepsTaken), static_cast<double>(r.stepsAttempted),
                            static_cast<double>(r.errorTestFailures), projectionFailures,
                            static_cast<double>(r.realizations), r.energyInitial, r.energyFinal,
                            monitored.maxEnergyDrift, monitored.maxPositionError});
}
#endif

const bool registered = [] {
  for (const std::string model : {"chain10", "fourbar"}) {
    for (const auto& [suffix, accuracy] : {std::pair{"1e-4", 1e-4}, std::pair{"1e-6", 1e-6}}) {
      const std::string prefix = "Integrate/" + model + "_rkm" + suffix + "/";
      benchmark::RegisterBenchmark((prefix + "sinew").c_str(), integrateSinew, model, accuracy)
          ->Iterations(5)
          ->Repetitions(3)
          ->Unit(benchmark::kMillisecond);
#if SINEW_HAVE_SIMBODY
      benchmark::RegisterBenchmark((prefix + "simbody").c_str(), integrateSimbody, model,
                                   accuracy)
          ->Iterations(3)
          ->Repetitions(3)
          ->Unit(benchmark::kMillisecond);
#endif
    }
  }
  return true;
}();

}  // namespace
}  // namespace sinew::bench
