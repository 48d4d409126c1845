// The hot paths allocate nothing once the State exists: forward dynamics after
// new q and u (every stage up to Acceleration), the mass matrix (calcM and the
// cached one), inverse dynamics and J^T F.
#include <doctest/doctest.h>

#include "tests/engine/AllocationCounter.h"
#include "tests/models/RandomTree.h"

using namespace sinew;
using namespace sinew::testing;

TEST_CASE("forward dynamics, calcM and inverse dynamics allocate nothing after warm-up") {
  for (const ModelSpec& spec : {rodChain(10), humanoid(), randomMixedTree(3, 20)}) {
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    const MultibodyTree& tree = system->getTree();
    State s = system->makeState();
    randomizeState(*system, s, 2);
    const Vector q0 = s.getQ(), u0 = s.getU();
    Matrix M(s.nu(), s.nu());
    Vector residual(s.nu()), f(s.nu());
    const Vector udot = Vector::Ones(s.nu());
    const std::vector<SpatialVec> F_G(tree.getNumBodies(), SpatialVec::Ones());
    auto evaluate = [&] {
      system->realize(s, Stage::Acceleration);
      tree.calcM(s, M);
      tree.getMassMatrix(s);
      const AppliedForcesCache& applied = system->getAppliedForces(s);
      tree.calcResidualForce(s, udot, applied.mobilityForces, applied.bodyForces_G, residual);
      tree.multiplyBySystemJacobianTranspose(s, F_G, f);
    };
    evaluate();  // warm-up
    startCountingAllocations();
    for (int i = 0; i < 10; ++i) {
      s.updQ() = q0 * (1.0 + 1e-3 * i);
      s.updU() = u0 * (1.0 - 1e-3 * i);
      evaluate();
    }
    CHECK(stopCountingAllocations() == 0);
    CHECK(s.getUDot().allFinite());
  }
}
