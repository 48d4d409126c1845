// The Simbody peer of bench/bench_contact.cpp: Simbody 3.7's ElasticFoundationForce
// (Debian's build, debug checks on) on the same block-on-floor case as
// ElasticFoundation/block192_halfspace/sinew: the tug-of-war block mesh
// (tests/data/meshes/blockMesh.obj) on a free 20 kg body, 1 mm into the floor
// half-space, sliding at 0.1 m/s, the tug-of-war's contact parameters. Each
// iteration moves the block, then realizes Velocity and Dynamics (Simbody finds
// the contacts in its GeneralContactSubsystem and evaluates the springs).
#include <benchmark/benchmark.h>

#include <string>

#include "tests/oracle/simbody/SimbodyMeshContact.h"

namespace sinew::bench {
namespace {

std::string blockMeshPath() {
  const std::string here = __FILE__;  // .../bench/simbody/bench_simbody_contact.cpp
  return here.substr(0, here.rfind("/bench/simbody/")) + "/tests/data/meshes/blockMesh.obj";
}

void simbodyBlockOnHalfSpace(benchmark::State& state) {
  using namespace SimTK;
  oracle::SimbodyMeshContact model(blockMeshPath(), MassProperties(20, Vec3(0), UnitInertia::brick(0.05, 0.05, 0.05)),
                                   ContactGeometry::HalfSpace(), oracle::SimbodyMeshContact::floorFrame());
  model.setMaterial(1e7, 0.1, 0.2, 0.2, 0.01, 0.01);
  const MobilizedBody::Free& block = model.body();
  MultibodySystem& system = model.system();
  State s = system.realizeTopology();
  block.setUToFitLinearVelocity(s, Vec3(0.1, -0.01, 0));
  int i = 0;
  for (auto _ : state) {
    block.setQToFitTranslation(s, Vec3(0, 0.05 - 1e-3 - 1e-6 * (i++ & 15), 0));
    system.realize(s, Stage::Dynamics);
    benchmark::DoNotOptimize(&model.bodyForce(s));
  }
  // The contact force at exactly 1 mm, beside Sinew's (the same counter there).
  block.setQToFitTranslation(s, Vec3(0, 0.05 - 1e-3, 0));
  system.realize(s, Stage::Dynamics);
  state.counters["Fy"] = model.bodyForce(s)[1][1];
}

BENCHMARK(simbodyBlockOnHalfSpace)->Name("ElasticFoundation/block192_halfspace/simbody");

}  // namespace
}  // namespace sinew::bench
