// HuntCrossleyForce: Simbody's formula in closed form, the bouncing ball at
// rest (OpenSim's testForces setup), symmetry of sphere-sphere and sphere-mesh.
#include <doctest/doctest.h>

#include <cmath>

#include "contact/ContactTriangleMesh.h"
#include "contact/HuntCrossleyForce.h"
#include "engine/forces/Gravity.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/contact/ContactTestModels.h"

namespace sinew {
namespace {

constexpr double kG = 9.80665;

// OpenSim's BouncingBall_HuntCrossley.osim: 1 kg ball of radius 0.5 on the floor,
// one parameter set for both (k 1e4, c 0.75, friction 0.3), transition velocity 0.1.
struct BouncingBall {
  System system;
  BodyIndex ball;
  HuntCrossleyForce* contact = nullptr;
  static constexpr double kRadius = 0.5;
  BouncingBall() {
    ball = testing::addFreeBox(system, "ball", 1, 1);
    const ContactMaterial m{1e4, 0.75, 0.3, 0.3, 0.3};
    contact = &system.addForce<HuntCrossleyForce>("contact", 0.1);
    contact->addHalfSpace(ContactHalfSpace(kGround, testing::floorFrame(), "floor"), m);
    contact->addSphere(ContactSphere(ball, Transform(), kRadius, "sphere"), m);
    system.addForce<Gravity>(Vec3(0, -kG, 0));
    system.buildSystem();
  }
};

TEST_CASE("HuntCrossleyForce: sphere on a half-space follows the formula in closed form") {
  BouncingBall model;
  State s = model.system.makeState();
  const double depth = 1e-3, speed = -0.2;  // moving down into the floor
  testing::setFreePose(model.system, s, model.ball, Rotation(),
                       Vec3(0, BouncingBall::kRadius - depth, 0), Vec3::Zero(),
                       Vec3(0, speed, 0));
  model.system.realize(s, Stage::Dynamics);
  const ContactPairReport& r = model.contact->getPairReports(s).at(0);
  // Equal materials: k = k'/2 with k' = k^(2/3); c unchanged.
  const double k = 0.5 * std::pow(1e4, 2.0 / 3.0);
  const double fH = 4.0 / 3.0 * std::sqrt(BouncingBall::kRadius) * std::pow(k, 1.5) *
                    std::pow(depth, 1.5);
  const double xdot = -speed;  // the sphere approaches the floor
  CHECK(r.body2 == model.ball);
  CHECK(linear(r.F_G2).y() == doctest::Approx(fH * (1 + 1.5 * 0.75 * xdot)).epsilon(1e-12));
  CHECK(linear(r.F_G1).y() == doctest::Approx(-linear(r.F_G2).y()));
  CHECK(model.contact->calcPotentialEnergy(model.system.getTree(), s) ==
        doctest::Approx(0.4 * fH * depth));
}

TEST_CASE("HuntCrossleyForce: the bouncing ball comes to rest with contact force = weight") {
  BouncingBall model;
  State s = model.system.makeState();
  testing::setFreePose(model.system, s, model.ball, Rotation(), Vec3(0, 0.5, 0));
  RungeKuttaMersonIntegrator integrator(model.system);
  integrator.setAccuracy(1e-6);
  integrator.initialize(s);
  const State& end = integrator.stepTo(2.0, 2.0);
  model.system.realize(end, Stage::Dynamics);
  const ContactPairReport& r = model.contact->getPairReports(end).at(0);
  CHECK(std::abs(linear(r.F_G2).y() - 1 * kG) < 1e-3);
  CHECK(std::abs(linear(r.F_G2).x()) < 1e-4);
  CHECK(std::abs(linear(r.F_G2).z()) < 1e-4);
}

TEST_CASE("HuntCrossleyForce: sphere-sphere and sphere-mesh are equal and opposite") {
  System system;
  const BodyIndex a = testing::addFreeBox(system, "a", 1, 0.1);
  const BodyIndex b = testing::addFreeBox(system, "b", 1, 0.1);
  const BodyIndex c = testing::addFreeBox(system, "c", 1, 0.1);
  auto& contact = system.addForce<HuntCrossleyForce>("contact");
  const ContactMaterial soft{1e6, 0.5, 0.4, 0.3, 0.1}, hard{1e8, 0.1, 0.6, 0.5, 0.0};
  contact.addSphere(ContactSphere(a, Transform(), 0.05, "s1"), soft);
  contact.addSphere(ContactSphere(b, Transform(), 0.03, "s2"), hard);
  contact.addMesh(ContactMesh(c, Transform(),
                              std::make_shared<const ContactTriangleMesh>(
                                  testing::gridCube(4, 0.1), "cube"),
                              "cube"),
                  hard);
  system.buildSystem();
  State s = system.makeState();
  testing::setFreePose(system, s, a, Rotation(), Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0.1, 0, 0));
  testing::setFreePose(system, s, b, Rotation(), Vec3(0.07, 0.01, 0), Vec3::Zero(),
                       Vec3(-0.1, 0.2, 0));
  testing::setFreePose(system, s, c, Rotation(), Vec3(0, 0.099, 0), Vec3(0.3, 0, 0),
                       Vec3(0, -0.05, 0.1));
  system.realize(s, Stage::Dynamics);
  int inContact = 0;
  for (const ContactPairReport& r : contact.getPairReports(s)) {
    const Vec3 p2 = system.getTree().getBodyTransform(s, r.body2).p();
    const Vec3 p1 = system.getTree().getBodyTransform(s, r.body1).p();
    const SpatialVec F2_about1 = shiftForce(r.F_G2, p2 - p1);
    CHECK((linear(r.F_G1) + linear(r.F_G2)).norm() < 1e-9);
    CHECK((angular(r.F_G1) + angular(F2_about1)).norm() < 1e-9);
    inContact += r.activeSprings;
  }
  CHECK(inContact == 2);  // s1-s2 and cube-s1 (s2 is clear of the cube)
}

}  // namespace
}  // namespace sinew
