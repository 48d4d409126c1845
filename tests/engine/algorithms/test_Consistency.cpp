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
  return models;
}

double relativeError(const Vector& a, const Vector& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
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
    CHECK(relativeError(s.getUDot(), udotFromM) <= 1e-10);

    Vector residual;
    tree.calcResidualForce(s, s.getUDot(), applied.mobilityForces, applied.bodyForces_G,
                           residual);
    CHECK(residual.norm() <= 1e-10 * std::max(1.0, bias.norm()));
  }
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
  CHECK(relativeError(required, tau) <= 1e-10);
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
    CHECK(relativeError(Mv, M * v) <= 1e-12);
    CHECK(relativeError(MInvV, M.ldlt().solve(v)) <= 1e-10);
    CHECK(relativeError(M * MInvV, v) <= 1e-10);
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
