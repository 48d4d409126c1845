// Simulate/tugOfWar_complete/sinew: the guide's complete tug-of-war
// (examples/tug_of_war, exercise 8: two Thelen muscles, the elastic foundation
// between the 192-triangle block mesh and the floor, the prescribed push and the
// constant-distance constraint) over the reference's 3 s, Runge-Kutta-Merson at
// accuracy 1e-6, from the equilibrated default state: the run OpenSim 4.5.2 made
// here in 1.196 s (2936 steps; tests/data/references/CREDITS.md). The peer cannot
// run in this binary; its figure is that measured run's.
#include <benchmark/benchmark.h>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "examples/tug_of_war/TugOfWarModel.h"

namespace sinew::bench {
namespace {

namespace tow = sinew::examples::tug_of_war;

void simulateTugOfWar(benchmark::State& state) {
  model::Model m = tow::buildExerciseModel(8);
  State s0 = m.initSystem();
  model::equilibrateMuscles(m, s0);
  const System& system = m.getSystem();
  RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(tow::kCompleteAccuracy);
  Manager manager(system, integrator);
  manager.setRecordTrajectory(false);
  for (auto _ : state) {
    const State& final = manager.integrate(s0, tow::kFinalTime);
    benchmark::DoNotOptimize(final.getQ().data());
  }
  state.counters["steps"] = static_cast<double>(manager.getStatistics().stepsTaken);
  state.counters["evaluations"] = static_cast<double>(manager.getStatistics().derivativeEvaluations);
  // OpenSim 4.5.2 here: 1.196 s for the same run.
  state.counters["speedupOverOpenSim"] =
      benchmark::Counter(1.196 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(simulateTugOfWar)->Name("Simulate/tugOfWar_complete/sinew")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sinew::bench
