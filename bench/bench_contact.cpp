// Contact: one full force evaluation (ForceElement::calcForces on a State realized
// to Velocity; springs, friction and the body forces) per iteration.
//   ElasticFoundation/block192_halfspace/sinew    tests/data/meshes/blockMesh.obj 1 mm into the floor
//   ElasticFoundation/block3072_halfspace/sinew   a 0.1 m grid cube of 3072 triangles, the same
//   ElasticFoundation/mesh_mesh_192/sinew         two 192-triangle cubes, 1 mm overlap on half
//   ElasticFoundation/mesh_mesh_3072/sinew        the footprint, 5 degrees of yaw (FCL pairs,
//                                                 flood fill, signed distances)
//   HuntCrossley/sphere_halfspace/sinew           OpenSim's bouncing ball 1 mm into the floor
// Every evaluation moves the pose slightly (q written: the cache is invalidated).
#include <benchmark/benchmark.h>

#include "contact/ContactTriangleMesh.h"
#include "contact/ElasticFoundationForce.h"
#include "contact/HuntCrossleyForce.h"
#include "tests/contact/ContactTestModels.h"

namespace sinew::bench {
namespace {

constexpr double kSide = 0.1;
const ContactMaterial kBlockMaterial{1e7, 0.1, 0.2, 0.2, 0.01};  // the tug-of-war's

std::shared_ptr<const ContactTriangleMesh> meshWithFaces(int faces) {
  if (faces == 192) {
    return ContactTriangleMesh::fromFile(std::string(SINEW_TEST_DATA_DIR) +
                                         "/meshes/blockMesh.obj");
  }
  return std::make_shared<const ContactTriangleMesh>(testing::gridCube(16, kSide), "grid16");
}

// Times calcForces of `element` while `pose(s, i)` moves the bodies.
template <class Pose>
void timeForces(benchmark::State& state, const System& system, const ForceElement& element,
                Pose&& pose) {
  State s = system.makeState();
  std::vector<SpatialVec> bodyForces(system.getTree().getNumBodies(), SpatialVec::Zero());
  Vector mobilityForces = Vector::Zero(s.nu());
  ForceAccumulator forces{bodyForces, mobilityForces};
  int i = 0;
  for (auto _ : state) {
    pose(s, i++ & 15);
    system.realize(s, Stage::Velocity);
    element.calcForces(system.getTree(), s, forces);
    benchmark::DoNotOptimize(bodyForces.data());
    benchmark::ClobberMemory();
  }
}

void blockOnHalfSpace(benchmark::State& state, int faces) {
  System system;
  const BodyIndex block = testing::addFreeBox(system, "block", 20, kSide);
  auto& contact = system.addForce<ElasticFoundationForce>("contact");
  contact.addMesh(ContactMesh(block, Transform(), meshWithFaces(faces), "cube"), kBlockMaterial);
  contact.addHalfSpace(ContactHalfSpace(kGround, testing::floorFrame(), "floor"));
  system.buildSystem();
  auto pose = [&](State& s, int i) {
    testing::setFreePose(system, s, block, Rotation(), Vec3(0, kSide / 2 - 1e-3 - 1e-6 * i, 0),
                         Vec3::Zero(), Vec3(0.1, -0.01, 0));
  };
  timeForces(state, system, contact, pose);
  // The contact force at exactly 1 mm (the Simbody peer reports the same counter).
  State s = system.makeState();
  pose(s, 0);
  system.realize(s, Stage::Dynamics);
  state.counters["Fy"] = linear(contact.getPairReports(s).at(0).F_G1).y();
}

void meshMesh(benchmark::State& state, int faces) {
  System system;
  const BodyIndex a = testing::addFreeBox(system, "a", 1, kSide);
  const BodyIndex b = testing::addFreeBox(system, "b", 1, kSide);
  auto& contact = system.addForce<ElasticFoundationForce>("contact");
  const auto mesh = meshWithFaces(faces);
  contact.addMesh(ContactMesh(a, Transform(), mesh, "A"), kBlockMaterial);
  contact.addMesh(ContactMesh(b, Transform(), mesh, "B"), kBlockMaterial);
  system.buildSystem();
  timeForces(state, system, contact, [&](State& s, int i) {
    testing::setFreePose(system, s, a, Rotation(), Vec3::Zero());
    testing::setFreePose(system, s, b, Rotation::aboutAxis(Axis::Y, 5 * kPi / 180),
                         Vec3(kSide / 2, kSide - 1e-3 - 1e-6 * i, 0), Vec3::Zero(),
                         Vec3(0.1, -0.01, 0));
  });
}

void sphereOnHalfSpace(benchmark::State& state) {
  System system;
  const BodyIndex ball = testing::addFreeBox(system, "ball", 1, 1);
  auto& contact = system.addForce<HuntCrossleyForce>("contact", 0.1);
  const ContactMaterial m{1e4, 0.75, 0.3, 0.3, 0.3};
  contact.addHalfSpace(ContactHalfSpace(kGround, testing::floorFrame(), "floor"), m);
  contact.addSphere(ContactSphere(ball, Transform(), 0.5, "sphere"), m);
  system.buildSystem();
  timeForces(state, system, contact, [&](State& s, int i) {
    testing::setFreePose(system, s, ball, Rotation(), Vec3(0, 0.499 - 1e-6 * i, 0),
                         Vec3::Zero(), Vec3(0.1, -0.01, 0));
  });
}

BENCHMARK_CAPTURE(blockOnHalfSpace, 192, 192)->Name("ElasticFoundation/block192_halfspace/sinew");
BENCHMARK_CAPTURE(blockOnHalfSpace, 3072, 3072)
    ->Name("ElasticFoundation/block3072_halfspace/sinew");
BENCHMARK_CAPTURE(meshMesh, 192, 192)->Name("ElasticFoundation/mesh_mesh_192/sinew");
BENCHMARK_CAPTURE(meshMesh, 3072, 3072)->Name("ElasticFoundation/mesh_mesh_3072/sinew");
BENCHMARK(sphereOnHalfSpace)->Name("HuntCrossley/sphere_halfspace/sinew");

}  // namespace
}  // namespace sinew::bench
