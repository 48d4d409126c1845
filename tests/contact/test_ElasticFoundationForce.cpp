// ElasticFoundationForce: exact spring sums, statics, friction, and the
// symmetries of mesh-mesh and mesh-sphere contact.
#include "tests/engine/AllocationCounter.cpp"  // NOLINT(bugprone-suspicious-include)

#include <doctest/doctest.h>

#include "contact/ContactTriangleMesh.h"
#include "contact/ElasticFoundationForce.h"
#include "contact/HuntCrossleyForce.h"
#include "engine/forces/Gravity.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/contact/ContactTestModels.h"
#include "tests/engine/AllocationCounter.h"

namespace sinew {
namespace {

constexpr double kSide = 0.1, kArea = kSide * kSide, kG = 9.80665;

std::shared_ptr<const ContactTriangleMesh> blockMesh() {
  return ContactTriangleMesh::fromFile(std::string(SINEW_TEST_DATA_DIR) + "/meshes/blockMesh.obj");
}

// A free block with its contact mesh over the floor half-space.
struct BlockOnFloor {
  System system;
  BodyIndex block;
  ElasticFoundationForce* contact = nullptr;
  BlockOnFloor(std::shared_ptr<const ContactTriangleMesh> mesh, double mass,
               const ContactMaterial& material, bool gravity) {
    block = testing::addFreeBox(system, "block", mass, kSide);
    contact = &system.addForce<ElasticFoundationForce>("contact", 0.01);
    contact->addMesh(ContactMesh(block, Transform(), std::move(mesh), "cube"), material);
    contact->addHalfSpace(ContactHalfSpace(kGround, testing::floorFrame(), "floor"));
    if (gravity) system.addForce<Gravity>(Vec3(0, -kG, 0));
    system.buildSystem();
  }
  // The block level, its bottom `depth` below the floor.
  State at(double depth, const Vec3& v = Vec3::Zero()) const {
    State s = system.makeState();
    testing::setFreePose(system, s, block, Rotation(), Vec3(0, kSide / 2 - depth, 0),
                         Vec3::Zero(), v);
    system.realize(s, Stage::Dynamics);
    return s;
  }
};

TEST_CASE("ElasticFoundationForce: a flat face pressed to depth d gives k A d exactly") {
  const ContactMaterial material{1e8, 0, 0, 0, 0};
  for (int n : {4, 16}) {
    BlockOnFloor model(std::make_shared<const ContactTriangleMesh>(testing::gridCube(n, kSide),
                                                                   "grid"),
                       20, material, false);
    const double d = 1e-3;
    const State s = model.at(d);
    const ContactPairReport& r = model.contact->getPairReports(s).at(0);
    CHECK(r.body1 == model.block);
    CHECK(r.activeSprings == 2 * n * n);
    CHECK(linear(r.F_G1).y() == doctest::Approx(material.stiffness * kArea * d).epsilon(1e-12));
    CHECK(std::abs(linear(r.F_G1).x()) + std::abs(linear(r.F_G1).z()) < 1e-9);
    CHECK(angular(r.F_G1).norm() < 1e-9);  // the pressure's centre is under the origin
    CHECK(linear(r.F_G2).y() == doctest::Approx(-linear(r.F_G1).y()));
    CHECK(r.potentialEnergy == doctest::Approx(0.5 * material.stiffness * kArea * d * d));
    CHECK(model.system.calcPotentialEnergy(s) == doctest::Approx(r.potentialEnergy));
    CHECK(model.system.getAppliedForces(s).bodyForces_G[model.block].isApprox(r.F_G1));
    // Above the floor: nothing.
    const State above = model.at(-1e-4);
    CHECK(model.contact->getPairReports(above).at(0).activeSprings == 0);
  }
}

TEST_CASE("ElasticFoundationForce: the block settles at depth m g / (k A)") {
  const double mass = 20, k = 1e7;
  BlockOnFloor model(blockMesh(), mass, ContactMaterial{k, 5, 0, 0, 0}, true);
  State s = model.at(0);
  RungeKuttaMersonIntegrator integrator(model.system);
  integrator.setAccuracy(1e-7);
  integrator.initialize(s);
  const State& end = integrator.stepTo(1.5, 1.5);
  const double y = end.getQ()[model.system.getTree().getBody(model.block).qStart + 5];
  const double depth = kSide / 2 - y;
  CHECK(depth == doctest::Approx(mass * kG / (k * kArea)).epsilon(1e-4));
}

TEST_CASE("ElasticFoundationForce: a block sliding with friction decelerates at mu g") {
  const double mass = 20, k = 1e7, mu = 0.4;
  BlockOnFloor model(blockMesh(), mass, ContactMaterial{k, 0, mu, mu, 0}, true);
  // Resting exactly at the static depth, sliding at 0.5 m/s along x.
  const State s = model.at(mass * kG / (k * kArea), Vec3(0.5, 0, 0));
  model.system.realize(s, Stage::Acceleration);
  const int u0 = model.system.getTree().getBody(model.block).uStart;
  CHECK(s.getUDot()[u0 + 3] == doctest::Approx(-mu * kG).epsilon(1e-9));
  CHECK(std::abs(s.getUDot()[u0 + 4]) < 1e-9);
  // Friction keeps its sign while it slides: with c = 0 the linear momentum lost is mu m g t.
  const ContactPairReport& r = model.contact->getPairReports(s).at(0);
  CHECK(linear(r.F_G1).x() == doctest::Approx(-mu * mass * kG).epsilon(1e-9));
}

TEST_CASE("ElasticFoundationForce: mesh-mesh forces are equal and opposite and exact") {
  const double k = 1e8, d = 1e-3;
  System system;
  const BodyIndex a = testing::addFreeBox(system, "a", 1, kSide);
  const BodyIndex b = testing::addFreeBox(system, "b", 1, kSide);
  auto& contact = system.addForce<ElasticFoundationForce>("contact");
  const auto mesh = std::make_shared<const ContactTriangleMesh>(testing::gridCube(4, kSide), "g");
  contact.addMesh(ContactMesh(a, Transform(), mesh, "A"), ContactMaterial{k, 0.2, 0.3, 0.3, 0});
  contact.addMesh(ContactMesh(b, Transform(), mesh, "B"), ContactMaterial{k, 0.2, 0.3, 0.3, 0});
  system.buildSystem();
  State s = system.makeState();
  // B on A, overlapping A's top by d over half the footprint.
  testing::setFreePose(system, s, a, Rotation(), Vec3::Zero());
  testing::setFreePose(system, s, b, Rotation(), Vec3(kSide / 2, kSide - d, 0));
  system.realize(s, Stage::Dynamics);
  const ContactPairReport& r = contact.getPairReports(s).at(0);
  // Half of A's top and half of B's bottom overlap, each spring at half area.
  CHECK(linear(r.F_G2).y() == doctest::Approx(k * d * kArea / 2).epsilon(1e-12));
  CHECK(r.activeSprings == 32);
  // Equal and opposite: the forces cancel, and so do their moments about one point.
  const Vec3 p_GBo2 = system.getTree().getBodyTransform(s, b).p();
  CHECK((linear(r.F_G1) + linear(r.F_G2)).norm() < 1e-9);
  CHECK((angular(r.F_G1) + angular(shiftForce(r.F_G2, p_GBo2))).norm() < 1e-9);

  // A deep, yawed, moving pose: still equal and opposite.
  testing::setFreePose(system, s, b, Rotation::aboutAxis(Axis::Y, 0.3) *
                                         Rotation::aboutAxis(Axis::X, 0.1),
                       Vec3(0.02, 0.06, 0.01), Vec3(0.3, -0.2, 0.5), Vec3(0.2, -0.1, 0.05));
  system.realize(s, Stage::Dynamics);
  const ContactPairReport& deep = contact.getPairReports(s).at(0);
  CHECK(deep.activeSprings > 32);
  const Vec3 p = system.getTree().getBodyTransform(s, b).p();
  CHECK((linear(deep.F_G1) + linear(deep.F_G2)).norm() < 1e-9 * linear(deep.F_G1).norm());
  CHECK((angular(deep.F_G1) + angular(shiftForce(deep.F_G2, p))).norm() <
        1e-9 * linear(deep.F_G1).norm());
}

TEST_CASE("ElasticFoundationForce: mesh-sphere equals sphere-mesh and the spring sum") {
  const double k = 1e7, radius = 0.05;
  const auto mesh = blockMesh();
  ContactPairReport reports[2];
  for (int order = 0; order < 2; ++order) {
    System system;
    const BodyIndex first = testing::addFreeBox(system, "first", 1, kSide);
    const BodyIndex second = testing::addFreeBox(system, "second", 1, kSide);
    const BodyIndex meshBody = order == 0 ? first : second;
    const BodyIndex sphereBody = order == 0 ? second : first;
    auto& contact = system.addForce<ElasticFoundationForce>("contact");
    if (order == 0) {
      contact.addMesh(ContactMesh(meshBody, Transform(), mesh, "cube"), {k, 0.1, 0.5, 0.3, 0.1});
      contact.addSphere(ContactSphere(sphereBody, Transform(), radius, "ball"));
    } else {
      contact.addSphere(ContactSphere(sphereBody, Transform(), radius, "ball"));
      contact.addMesh(ContactMesh(meshBody, Transform(), mesh, "cube"), {k, 0.1, 0.5, 0.3, 0.1});
    }
    system.buildSystem();
    State s = system.makeState();
    testing::setFreePose(system, s, meshBody, Rotation::aboutAxis(Axis::Z, 0.2), Vec3::Zero(),
                         Vec3(0.1, 0, 0), Vec3(0, 0.1, 0));
    testing::setFreePose(system, s, sphereBody, Rotation(), Vec3(0.01, 0.09, 0.005),
                         Vec3::Zero(), Vec3(0.05, -0.1, 0));
    system.realize(s, Stage::Dynamics);
    reports[order] = contact.getPairReports(s).at(0);
    const auto& forces = system.getAppliedForces(s).bodyForces_G;
    CHECK(forces[meshBody].isApprox(reports[order].F_G1));
    CHECK(forces[sphereBody].isApprox(reports[order].F_G2));

    // The normal part against an independent sum over the faces (static pose).
    State still = system.makeState();
    testing::setFreePose(system, still, meshBody, Rotation(), Vec3::Zero());
    testing::setFreePose(system, still, sphereBody, Rotation(), Vec3(0.01, 0.09, 0.005));
    system.realize(still, Stage::Dynamics);
    Vec3 expected = Vec3::Zero();
    for (int f = 0; f < mesh->getNumFaces(); ++f) {
      const Vec3 c = mesh->getFaceCentroid(f) - Vec3(0.01, 0.09, 0.005);
      if (c.norm() < radius) expected += k * mesh->getFaceArea(f) * (radius - c.norm()) * c.normalized();
    }
    CHECK(expected.norm() > 1);
    // On the mesh (body 1): pushed away from the sphere's centre.
    CHECK((linear(contact.getPairReports(still).at(0).F_G1) - expected).norm() <
          1e-9 * expected.norm());
  }
  CHECK(reports[0].activeSprings > 0);
  CHECK(reports[0].F_G1.isApprox(reports[1].F_G1, 1e-14));
  CHECK(reports[0].F_G2.isApprox(reports[1].F_G2, 1e-14));
}

TEST_CASE("ElasticFoundationForce: evaluations allocate nothing") {
  System system;
  const BodyIndex a = testing::addFreeBox(system, "a", 1, kSide);
  const BodyIndex b = testing::addFreeBox(system, "b", 1, kSide);
  auto& contact = system.addForce<ElasticFoundationForce>("contact");
  const auto mesh = blockMesh();
  contact.addMesh(ContactMesh(a, Transform(), mesh, "A"), {1e7, 0.1, 0.2, 0.2, 0.01});
  contact.addMesh(ContactMesh(b, Transform(), mesh, "B"), {1e7, 0.1, 0.2, 0.2, 0.01});
  contact.addHalfSpace(ContactHalfSpace(kGround, testing::floorFrame(), "floor"));
  contact.addSphere(ContactSphere(kGround, Transform(Vec3(0.3, 0, 0)), 0.05, "bump"));
  system.buildSystem();
  State s = system.makeState();
  auto pose = [&](double t) {
    testing::setFreePose(system, s, a, Rotation::aboutAxis(Axis::Z, 0.1 * t),
                         Vec3(0.01 * t, 0.045, 0), Vec3(0, 1, 0), Vec3(0.1, 0, 0));
    testing::setFreePose(system, s, b, Rotation::aboutAxis(Axis::Y, 0.2 * t),
                         Vec3(0.03, 0.135, 0.01 * t), Vec3(1, 0, 0), Vec3(0, -0.1, 0));
  };
  pose(0);
  system.realize(s, Stage::Dynamics);  // warms FCL's result storage
  double sum = 0;
  long allocations = 0;
  for (int i = 1; i <= 5; ++i) {
    pose(0.1 * i);
    testing::startCountingAllocations();
    system.realize(s, Stage::Dynamics);
    allocations += testing::stopCountingAllocations();
    for (const auto& r : contact.getPairReports(s)) sum += r.F_G1.norm() + r.activeSprings;
  }
  CHECK(sum > 0);
  CHECK(allocations == 0);
}

TEST_CASE("HuntCrossleyForce: evaluations allocate nothing") {
  System system;
  const BodyIndex a = testing::addFreeBox(system, "a", 1, kSide);
  auto& contact = system.addForce<HuntCrossleyForce>("contact");
  const ContactMaterial m{1e6, 0.5, 0.3, 0.3, 0.1};
  contact.addSphere(ContactSphere(a, Transform(), 0.05, "ball"), m);
  contact.addHalfSpace(ContactHalfSpace(kGround, testing::floorFrame(), "floor"), m);
  contact.addSphere(ContactSphere(kGround, Transform(Vec3(0.08, 0, 0)), 0.05, "bump"), m);
  contact.addMesh(ContactMesh(kGround, Transform(Vec3(-0.1, 0, 0)), blockMesh(), "cube"), m);
  system.buildSystem();
  State s = system.makeState();
  double sum = 0;
  long allocations = 0;
  for (int i = 0; i < 5; ++i) {
    testing::setFreePose(system, s, a, Rotation(), Vec3(-0.01 * i, 0.045, 0), Vec3(0, 1, 0),
                         Vec3(0.1, -0.1, 0));
    testing::startCountingAllocations();
    system.realize(s, Stage::Dynamics);
    allocations += testing::stopCountingAllocations();
    for (const auto& r : contact.getPairReports(s)) sum += r.activeSprings;
  }
  CHECK(sum >= 10);  // ball on the floor, on the bump and on the cube
  CHECK(allocations == 0);
}

}  // namespace
}  // namespace sinew
