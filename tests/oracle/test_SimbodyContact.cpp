// Sinew's ElasticFoundationForce against Simbody 3.7's on the same contacts: the
// tug-of-war block mesh (tests/data/meshes/blockMesh.obj, 192 faces) on a free body
// pressed into the floor half-space level and tilted, sliding fast, slowly (inside
// the friction transition) and sinking, and pressed into a sphere. The spatial
// force on the block (about its origin, in G) agrees to 1e-10 of its size.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "contact/ContactTriangleMesh.h"
#include "contact/ElasticFoundationForce.h"
#include "engine/system/System.h"
#include "engine/tree/mobilizers/FreeMobilizer.h"
#include "tests/oracle/simbody/SimbodyContactPeer.h"

using namespace sinew;

namespace {

const std::string kBlockMesh = std::string(SINEW_TEST_DATA_DIR) + "/meshes/blockMesh.obj";

/// Sinew's force on the block for the same case.
oracle::PeerSpatialForce sinewElasticFoundationForce(const oracle::PeerMeshContactCase& c) {
  System system;
  const BodyIndex block = system.updTree().addBody(
      "block", kGround, Transform(), FreeMobilizer{}, Transform(),
      MassProperties(1, Vec3::Zero(), Inertia(1, 1, 1)));
  auto& contact = system.addForce<ElasticFoundationForce>("contact", c.transitionVelocity);
  contact.addMesh(ContactMesh(block, Transform(), ContactTriangleMesh::fromFile(c.meshFile), "block"),
                  {c.stiffness, c.dissipation, c.staticFriction, c.dynamicFriction, c.viscousFriction});
  if (c.sphereRadius > 0) {
    const Vec3 center(c.sphereCenter[0], c.sphereCenter[1], c.sphereCenter[2]);
    contact.addSphere(ContactSphere(kGround, Transform(Rotation(), center), c.sphereRadius, "ball"));
  } else {
    contact.addHalfSpace(ContactHalfSpace(kGround, Transform(Rotation::aboutAxis(Axis::Z, -M_PI / 2), Vec3::Zero()),
                                          "floor"));
  }
  system.buildSystem();
  State s = system.makeState();
  const Body& body = system.getTree().getBody(block);
  for (int i = 0; i < 4; ++i) s.updQ()[body.qStart + i] = c.quaternion[size_t(i)];
  for (int i = 0; i < 3; ++i) {
    s.updQ()[body.qStart + 4 + i] = c.position[size_t(i)];
    s.updU()[body.uStart + i] = c.angularVelocity[size_t(i)];
    s.updU()[body.uStart + 3 + i] = c.linearVelocity[size_t(i)];
  }
  system.realize(s, Stage::Dynamics);
  const SpatialVec F = contact.getPairReports(s).front().F_G1;
  oracle::PeerSpatialForce result;
  for (int i = 0; i < 3; ++i) {
    result.torque[size_t(i)] = F[i];
    result.force[size_t(i)] = F[3 + i];
  }
  return result;
}

void checkAgainstSimbody(const oracle::PeerMeshContactCase& c) {
  const oracle::PeerSpatialForce simbody = oracle::simbodyElasticFoundationForce(c);
  const oracle::PeerSpatialForce sinew = sinewElasticFoundationForce(c);
  double size = 0;
  for (int i = 0; i < 3; ++i) size = std::max({size, std::abs(simbody.force[size_t(i)]), std::abs(simbody.torque[size_t(i)])});
  REQUIRE(size > 0);  // in contact
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(std::abs(sinew.force[size_t(i)] - simbody.force[size_t(i)]) <= 1e-10 * size);
    CHECK(std::abs(sinew.torque[size_t(i)] - simbody.torque[size_t(i)]) <= 1e-10 * size);
  }
}

/// The tug-of-war's contact parameters.
oracle::PeerMeshContactCase blockCase() {
  oracle::PeerMeshContactCase c;
  c.meshFile = kBlockMesh;
  c.stiffness = 1e7;
  c.dissipation = 0.1;
  c.staticFriction = 0.2;
  c.dynamicFriction = 0.2;
  c.viscousFriction = 0.01;
  return c;
}

std::array<double, 4> quaternionAbout(const Vec3& axis, double angle) {
  const Vec3 a = axis.normalized() * std::sin(angle / 2);
  return {std::cos(angle / 2), a.x(), a.y(), a.z()};
}

}  // namespace

TEST_CASE("Simbody elastic foundation: the block on the floor, level, tilted, sliding and sinking") {
  SUBCASE("level, 1 mm deep, at rest") {
    oracle::PeerMeshContactCase c = blockCase();
    c.position = {0.2, 0.05 - 1e-3, -0.1};
    checkAgainstSimbody(c);
  }
  SUBCASE("tilted on an edge, sliding at 0.3 m/s and spinning") {
    oracle::PeerMeshContactCase c = blockCase();
    c.quaternion = quaternionAbout(Vec3(1, 0.3, 0.5), 0.2);
    c.position = {0.1, 0.05, 0.05};
    c.angularVelocity = {0.5, -1.0, 2.0};
    c.linearVelocity = {0.3, -0.02, 0.1};
    checkAgainstSimbody(c);
  }
  SUBCASE("slipping inside the friction transition, sinking") {
    oracle::PeerMeshContactCase c = blockCase();
    c.quaternion = quaternionAbout(Vec3(0, 0, 1), 0.05);
    c.position = {0, 0.05 - 2e-3, 0};
    c.linearVelocity = {0.004, -0.05, -0.003};
    c.dissipation = 2.0;
    checkAgainstSimbody(c);
  }
}

TEST_CASE("Simbody elastic foundation: the block's corner pressed into a sphere") {
  oracle::PeerMeshContactCase c = blockCase();
  c.sphereRadius = 0.3;
  c.sphereCenter = {0.2, -0.25, 0.1};
  c.quaternion = quaternionAbout(Vec3(1, 1, 0), 0.6);
  c.position = {0.2, 0.06, 0.1};
  c.angularVelocity = {0.2, 0.1, -0.3};
  c.linearVelocity = {0.05, -0.1, 0.02};
  checkAgainstSimbody(c);
}
