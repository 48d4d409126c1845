// Integrate/<model>_<method><accuracy>/<engine>: a whole simulation per iteration.
// Integrate/chain10_rkm1e-4 and _rkm1e-6: 10 s of rodChain(10) from q = 0.5 rad on every
// joint, u = 0, with RK-Merson at the accuracy; Sinew's RungeKuttaMersonIntegrator
// (stepTo(10, 10)) beside Simbody's RungeKuttaMersonIntegrator with a TimeStepper and
// setFinalTime(10) (bench/simbody/IntegratorPeer.h). Counters: steps taken, steps
// attempted, error-test failures, derivative evaluations (Simbody: realizations),
// E(0), E(10) and the relative energy drift |E(10) - E(0)| / |E(0)|.
//   sinew_bench --benchmark_filter='Integrate/'
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/models/TestModels.h"

#if SINEW_HAVE_SIMBODY
#include "bench/simbody/IntegratorPeer.h"
#include "tests/oracle/SimbodyModels.h"
#endif

namespace sinew::bench {
namespace {

constexpr double kFinalTime = 10.0;
constexpr double kInitialAngle = 0.5;

struct ChainFixture {
  testing::ModelSpec spec = testing::rodChain(10);
  std::unique_ptr<System> system = testing::buildSystem(spec);
  State initial = makeInitial(*system);

  static State makeInitial(const System& system) {
    State s = system.makeState();
    s.updQ().setConstant(kInitialAngle);
    return s;
  }
};

const ChainFixture& chainFixture() {
  static const ChainFixture fixture;
  return fixture;
}

void setCounters(benchmark::State& state, double taken, double attempted, double failures,
                 double evaluations, double e0, double e1) {
  state.counters["steps"] = taken;
  state.counters["attempted"] = attempted;
  state.counters["rejected"] = failures;
  state.counters["evaluations"] = evaluations;
  state.counters["E0"] = e0;
  state.counters["E10"] = e1;
  state.counters["drift"] = std::abs(e1 - e0) / std::abs(e0);
}

void integrateSinew(benchmark::State& state, double accuracy) {
  const ChainFixture& f = chainFixture();
  const System& system = *f.system;
  RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  for (auto _ : state) {
    integ.initialize(f.initial);
    const State& final = integ.stepTo(kFinalTime, kFinalTime);
    benchmark::DoNotOptimize(final.getQ().data());
  }
  const State& final = integ.getState();
  system.realize(f.initial, Stage::Velocity);
  const IntegratorStatistics& st = integ.getStatistics();
  setCounters(state, st.stepsTaken, st.stepsAttempted, st.errorTestFailures,
              st.derivativeEvaluations, system.calcEnergy(f.initial), system.calcEnergy(final));
}

#if SINEW_HAVE_SIMBODY
void integrateSimbody(benchmark::State& state, double accuracy) {
  const ChainFixture& f = chainFixture();
  static SimbodyIntegrationPeer peer(testing::toPeerModel(f.spec, *f.system), f.initial.getQ(),
                                     f.initial.getU());
  PeerIntegrationResult r;
  for (auto _ : state) {
    r = peer.runRungeKuttaMerson(accuracy, kFinalTime);
    benchmark::DoNotOptimize(&r);  // (a double through DoNotOptimize's "+r" comes back garbled)
  }
  setCounters(state, r.stepsTaken, r.stepsAttempted, r.errorTestFailures, r.realizations,
              r.energyInitial, r.energyFinal);
}
#endif

const bool registered = [] {
  for (const auto& [suffix, accuracy] : {std::pair{"1e-4", 1e-4}, std::pair{"1e-6", 1e-6}}) {
    const std::string prefix = std::string("Integrate/chain10_rkm") + suffix + "/";
    benchmark::RegisterBenchmark((prefix + "sinew").c_str(), integrateSinew, accuracy)
        ->Iterations(5)
        ->Repetitions(3)
        ->Unit(benchmark::kMillisecond);
#if SINEW_HAVE_SIMBODY
    benchmark::RegisterBenchmark((prefix + "simbody").c_str(), integrateSimbody, accuracy)
        ->Iterations(3)
        ->Repetitions(3)
        ->Unit(benchmark::kMillisecond);
#endif
  }
  return true;
}();

}  // namespace
}  // namespace sinew::bench
