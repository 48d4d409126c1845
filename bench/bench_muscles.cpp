// Muscles: MuscleForces/arm26/sinew (the six Thelen muscles of Arm26_Optimize.osim
// evaluated at a new state: paths, fibers and tendons, tensions applied as body
// forces, i.e. realizing Dynamics after the q, u and z changed) and
// Simulate/arm26_1s/sinew (1 s of Arm26_Optimize.osim with every excitation 0.5,
// Runge-Kutta-Merson at accuracy 1e-5, from the equilibrated default state: the
// run OpenSim 4.5.2 made here, tests/data/references/opensim-4.5.2-runs), with the
// real-time factor as a counter. The peer, OpenSim 4.5.2 on Debian's Simbody,
// cannot run here; on this kind of machine it integrated that run in 0.211 s
// (5x real time; tests/data/references/CREDITS.md).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "io/osim/OsimReader.h"
#include "model/Muscles.h"

namespace sinew::bench {
namespace {

std::unique_ptr<model::Model> arm26() {
  const auto path = std::filesystem::path(SINEW_TEST_DATA_DIR) /
                    "models/opensim-core/OpenSim/Examples/SimpleOptimizationExample/Arm26_Optimize.osim";
  return std::move(io::readOsim(path, model::ComponentRegistry::standard()).model);
}

State excited(model::Model& m, double excitation) {
  State s = m.initSystem();
  for (const model::Actuator* a : m.getActuators()) a->setControl(s, excitation);
  model::equilibrateMuscles(m, s);
  return s;
}

void muscleForces(benchmark::State& state) {
  auto m = arm26();
  State s = excited(*m, 0.5);
  const System& system = m->getSystem();
  const Vector z0 = s.getZ();
  double shift = 0;
  for (auto _ : state) {
    shift = shift > 0.5 ? 0 : shift + 1e-3;
    Vector& q = s.updQ();
    q[0] = -1.0 + shift;
    q[1] = 0.5 + shift;
    s.updU()[1] = 1.0 + shift;
    s.updZ()[1] = z0[1] + 1e-4 * shift;
    system.realize(s, Stage::Dynamics);
    benchmark::DoNotOptimize(system.getAppliedForces(s).mobilityForces.data());
  }
}

void simulateArm26(benchmark::State& state) {
  auto m = arm26();
  const State s0 = excited(*m, 0.5);
  const System& system = m->getSystem();
  RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-5);
  Manager manager(system, integrator);
  manager.setRecordTrajectory(false);
  for (auto _ : state) {
    const State& final = manager.integrate(s0, 1.0);
    benchmark::DoNotOptimize(final.getQ().data());
  }
  state.counters["realTimeFactor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(manager.getStatistics().stepsTaken);
  state.counters["evaluations"] = static_cast<double>(manager.getStatistics().derivativeEvaluations);
}

BENCHMARK(muscleForces)->Name("MuscleForces/arm26/sinew");
BENCHMARK(simulateArm26)->Name("Simulate/arm26_1s/sinew")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sinew::bench
