// Cross-checks between independent algorithms on random trees of every
// mobilizer kind: ABA against a mass-matrix solve, RNEA of ABA's output, the
// O(n) operators M v and M^-1 v against the CRBA matrix.
#include <doctest/doctest.h>

#include "tests/models/RandomTree.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

std::vector<ModelSpec> consistencyModels() {
  std::vector<ModelSpec> models = {rodChain(10), humanoid(), freeBlock()};
  for (unsigned seed = 1; seed <= 6; ++seed) models.push_back(randomMixedTree(seed, 20));
  for (unsigned seed = 1; seed <= 3; ++seed) models.push_back(weldedBaseTree(seed, 20));
  for (unsigned seed = 1; seed <= 2; ++seed) models.push_back(pinsOnWeldedBase(seed, 14));
  return models;
}

Vector randomVector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

}  // namespace

TEST_CASE("ABA agrees with a mass-matrix solve and RNEA inverts it, for every mobilizer kind") {
  for (const ModelSpec& spec : consistencyModels()) {
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    const MultibodyTree& tree = system->getTree();
    State s = system->makeState();
    randomizeState(*system, s, 42);
    system->realize(s, Stage::Acceleration);
    const AppliedForcesCache& applied = system->getAppliedForces(s);

    // Bias: residual at udot = 0 is c(q,u) - applied; ABA solves M udot = -bias.
    Vector bias;
    tree.calcResidualForce(s, Vector::Zero(tree.nu()), applied.mobilityForces,
                           applied.bodyForces_G, bias);
    const Matrix& M = tree.getMassMatrix(s);
    CHECK((M - M.transpose()).norm() <= 1e-12 * M.norm());
    const Vector udotFromM = M.ldlt().solve(-bias);
    CHECK(scaledError(s.getUDot(), udotFromM) <= 1e-10);

    Vector residual;
    tree.calcResidualForce(s, s.getUDot(), applied.mobilityForces, applied.bodyForces_G,
                           residual);
    CHECK(residual.norm() <= 1e-10 * std::max(1.0, bias.norm()));
  }
}

// The passes' shortcuts (Pins about Bo, parents welded to Ground) must leave
// each body's gyroscopic force b = [w x I_Bo w; m w x (w x c)] as defined,
// though a Pin on a fixed parent has h . b = 0 and its udot cannot show it.
TEST_CASE("every body's cached gyroscopic force is the one its velocity defines") {
  for (const ModelSpec& spec : consistencyModels()) {
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    const MultibodyTree& tree = system->getTree();
    State s = system->makeState();
    randomizeState(*system, s, 7);
    system->realize(s, Stage::Velocity);
    const TreeCache& c = tree.getCache(s);
    for (int b = 1; b < tree.getNumBodies(); ++b) {
      CAPTURE(b);
      const SpatialInertia& M = c.position[b].M_Bo_G;
      const Vec3 w = c.velocity[b].V_GB.head<3>();
      const Vec3 torque = w.cross(M.I_O * w), force = M.mass * w.cross(w.cross(M.c));
      const SpatialVec& gyroscopic = c.velocity[b].gyroscopic_G;
      CHECK((gyroscopic.head<3>() - torque).norm() <= 1e-12 * std::max(1.0, torque.norm()));
      CHECK((gyroscopic.tail<3>() - force).norm() <= 1e-12 * std::max(1.0, force.norm()));
    }
  }
}

TEST_CASE("bodies welded to Ground do not accelerate; the tree's first mobile bodies do") {
  const auto system = buildSystem(weldedBaseTree(4, 12));
  const MultibodyTree& tree = system->getTree();
  State s = system->makeState();
  randomizeState(*system, s, 8);
  system->realize(s, Stage::Acceleration);
  for (const int b : {1, 2}) CHECK(tree.getBodyAcceleration(s, BodyIndex(b)).norm() == 0.0);
  double mobile = 0;
  for (int b = 3; b < tree.getNumBodies(); ++b)
    mobile += tree.getBodyAcceleration(s, BodyIndex(b)).norm();
  CHECK(mobile > 0);
}

TEST_CASE("inverse dynamics of ABA's output returns the applied mobility forces") {
  const auto system = buildSystem(randomMixedTree(7, 15));
  const MultibodyTree& tree = system->getTree();
  State s = system->makeState();
  randomizeState(*system, s, 3);
  system->realize(s, Stage::Dynamics);
  const AppliedForcesCache& gravityOnly = system->getAppliedForces(s);
  const Vector tau = randomVector(tree.nu(), 11);
  // Forward dynamics with tau added, through the tree operator directly.
  Vector mobility = gravityOnly.mobilityForces + tau;
  Vector udot(tree.nu());
  tree.realizeAcceleration(s, mobility, gravityOnly.bodyForces_G, udot);
  Vector required;  // forces needed beyond gravity to produce udot
  tree.calcResidualForce(s, udot, gravityOnly.mobilityForces, gravityOnly.bodyForces_G, required);
  CHECK(scaledError(required, tau) <= 1e-10);
}

TEST_CASE("O(n) M*v and M^-1*v agree with the composite-rigid-body mass matrix") {
  for (const ModelSpec& spec : consistencyModels()) {
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    const MultibodyTree& tree = system->getTree();
    State s = system->makeState();
    randomizeState(*system, s, 5);
    system->realize(s, Stage::Position);
    const Matrix& M = tree.getMassMatrix(s);
    const Vector v = randomVector(tree.nu(), 9);
    Vector Mv, MInvV;
    tree.calcMV(s, v, Mv);
    tree.calcMInvV(s, v, MInvV);
    CHECK(scaledError(Mv, M * v) <= 1e-12);
    CHECK(scaledError(MInvV, M.ldlt().solve(v)) <= 1e-10);
    CHECK(scaledError(M * MInvV, v) <= 1e-10);
  }
}

TEST_CASE("kinetic energy equals u^T M u / 2 and momentum is consistent") {
  const auto system = buildSystem(randomMixedTree(3, 18));
  const MultibodyTree& tree = system->getTree();
  State s = system->makeState();
  randomizeState(*system, s, 8);
  system->realize(s, Stage::Velocity);
  const Vector& u = s.getU();
  const double ke = tree.calcKineticEnergy(s);
  CHECK(ke == doctest::Approx(0.5 * u.dot(tree.getMassMatrix(s) * u)).epsilon(1e-12));
  const SpatialVec h = tree.calcSystemMomentumAboutGroundOrigin(s);
  CHECK((linear(h) / tree.calcSystemMass() - tree.calcSystemMassCenterVelocityInGround(s))
            .norm() <= 1e-14);
}

TEST_CASE("generalized forces of station forces satisfy virtual power: f . v_S = tau . u") {
  const auto system = buildSystem(randomMixedTree(5, 16));
  const MultibodyTree& tree = system->getTree();
  State s = system->makeState();
  randomizeState(*system, s, 21);
  system->realize(s, Stage::Velocity);
  std::mt19937 rng(4);
  std::vector<SpatialVec> F(tree.getNumBodies(), SpatialVec::Zero());
  double power = 0;
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const Vec3 p_BS = randomVec3(rng, 0.4), f_G = randomVec3(rng, 2.0), t_G = randomVec3(rng, 1.0);
    tree.addInStationForce(s, BodyIndex(b), p_BS, f_G, F);
    tree.addInBodyTorque(s, BodyIndex(b), t_G, F);
    power += f_G.dot(tree.findStationVelocityInGround(s, BodyIndex(b), p_BS)) +
             t_G.dot(angular(tree.getBodyVelocity(s, BodyIndex(b))));
  }
  Vector tau;
  tree.multiplyBySystemJacobianTranspose(s, F, tau);
  CHECK(tau.dot(s.getU()) == doctest::Approx(power).epsilon(1e-12));
}

TEST_CASE("station kinematics: re-expression round trips and station acceleration") {
  const auto system = buildSystem(randomMixedTree(6, 10));
  const MultibodyTree& tree = system->getTree();
  State s = system->makeState();
  randomizeState(*system, s, 2);
  system->realize(s, Stage::Acceleration);
  const Vec3 p(0.1, -0.2, 0.3), v(1, 2, 3);
  const BodyIndex a(3), b(7);
  const Vec3 p_B = tree.findStationLocationInAnotherBody(s, a, p, b);
  CHECK((tree.findStationLocationInGround(s, b, p_B) - tree.findStationLocationInGround(s, a, p))
            .norm() < 1e-14);
  const Vec3 v_B = tree.expressVectorInAnotherBody(s, a, v, b);
  CHECK((tree.expressVectorInGround(s, b, v_B) - tree.expressVectorInGround(s, a, v)).norm() <
        1e-14);
  // Station acceleration equals the finite difference of station velocity along u + h udot.
  const double h = 1e-6;
  State plus = s, minus = s;
  Vector qdot(s.nq());
  tree.calcQDot(s, s.getU(), qdot);
  plus.updQ() = s.getQ() + h * qdot;
  plus.updU() = s.getU() + h * s.getUDot();
  minus.updQ() = s.getQ() - h * qdot;
  minus.updU() = s.getU() - h * s.getUDot();
  tree.normalizeQ(plus.updQ());
  tree.normalizeQ(minus.updQ());
  system->realize(plus, Stage::Velocity);
  system->realize(minus, Stage::Velocity);
  const Vec3 fd = (tree.findStationVelocityInGround(plus, b, p) -
                   tree.findStationVelocityInGround(minus, b, p)) / (2 * h);
  const Vec3 a_S = tree.findStationAccelerationInGround(s, b, p);
  CHECK((fd - a_S).norm() <= 1e-5 * (1 + a_S.norm()));
}
