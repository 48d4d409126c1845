// The tree's kernel sets (engine/tree/KernelSet.h): the wider set, where this
// processor has it, gives what the baseline set gives up to rounding, pass by
// pass, on random trees of every mobilizer kind; and the choice is checked.
#include <doctest/doctest.h>

#include <stdexcept>

#include "tests/models/RandomTree.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

std::vector<ModelSpec> kernelSetModels() {
  std::vector<ModelSpec> models = {rodChain(10), humanoid(), freeBlock()};
  for (unsigned seed = 1; seed <= 4; ++seed) models.push_back(randomMixedTree(seed, 20));
  models.push_back(weldedBaseTree(1, 20));
  models.push_back(pinsOnWeldedBase(1, 14));
  return models;
}

// Every body's pose, velocity and acceleration, end to end.
Vector bodyKinematics(const System& system, const State& s) {
  const MultibodyTree& tree = system.getTree();
  const int n = tree.getNumBodies();
  Vector out(n * 18);
  for (int b = 0; b < n; ++b) {
    const Transform& X = tree.getBodyTransform(s, BodyIndex(b));
    out.segment<9>(18 * b) = Eigen::Map<const Vector>(X.R().matrix().data(), 9);
    out.segment<3>(18 * b + 9) = X.p();
    out.segment<6>(18 * b + 12) = tree.getBodyAcceleration(s, BodyIndex(b));
  }
  return out;
}

}  // namespace

TEST_CASE("the wider kernel set gives the baseline set's kinematics and dynamics, to rounding") {
  if (!isKernelSetAvailable(KernelSet::Avx2Fma)) {
    MESSAGE("this processor or build has no AVX2 and FMA kernels; only the baseline runs");
    return;
  }
  for (const ModelSpec& spec : kernelSetModels()) {
    CAPTURE(spec.name);
    const auto wide = buildSystem(spec, KernelSet::Avx2Fma);
    const auto base = buildSystem(spec, KernelSet::Baseline);
    REQUIRE(wide->getTree().getKernelSet() == KernelSet::Avx2Fma);
    REQUIRE(base->getTree().getKernelSet() == KernelSet::Baseline);
    State sw = wide->makeState(), sb = base->makeState();
    randomizeState(*wide, sw, 7);
    sb.updQ() = sw.getQ();
    sb.updU() = sw.getU();
    wide->realize(sw, Stage::Acceleration);
    base->realize(sb, Stage::Acceleration);
    CHECK(scaledError(sw.getUDot(), sb.getUDot()) <= 1e-12);
    CHECK(scaledError(bodyKinematics(*wide, sw), bodyKinematics(*base, sb)) <= 1e-12);
    for (int b = 0; b < wide->getTree().getNumBodies(); ++b)
      CHECK(scaledError(wide->getTree().getBodyVelocity(sw, BodyIndex(b)),
                          base->getTree().getBodyVelocity(sb, BodyIndex(b))) <= 1e-12);

    // M^-1 v through the lazily cached articulated inertias (the inertia pass alone).
    State lw = wide->makeState(), lb = base->makeState();
    lw.updQ() = lb.updQ() = sw.getQ();
    wide->realize(lw, Stage::Position);
    base->realize(lb, Stage::Position);
    const Vector v = Vector::LinSpaced(sw.nu(), -1.0, 1.0);
    Vector MInvVw, MInvVb;
    wide->getTree().calcMInvV(lw, v, MInvVw);
    base->getTree().calcMInvV(lb, v, MInvVb);
    CHECK(scaledError(MInvVw, MInvVb) <= 1e-12);

#if !defined(__FMA__)
    // And the rounding does differ: the sets are not the same code (unless the
    // build's own flags have FMA, as with SINEW_NATIVE, where they may round alike).
    if (spec.name == "chain10") CHECK(sw.getUDot() != sb.getUDot());
#endif
  }
}

TEST_CASE("the kernel set is the widest available by default and fixed once the tree is built") {
  auto system = buildSystem(rodChain(2));
  CHECK(system->getTree().getKernelSet() == bestKernelSet());
  CHECK(isKernelSetAvailable(KernelSet::Baseline));
  MultibodyTree frozen;
  StateLayout layout;
  frozen.finalize(layout);
  CHECK_THROWS_WITH_AS(frozen.setKernelSet(KernelSet::Baseline),
                       doctest::Contains("setKernelSet: the tree is finalized"), std::logic_error);
  if (!isKernelSetAvailable(KernelSet::Avx2Fma)) {
    MultibodyTree tree;
    CHECK_THROWS_WITH_AS(tree.setKernelSet(KernelSet::Avx2Fma),
                         doctest::Contains("no AVX2 and FMA kernels"), std::invalid_argument);
  }
}

TEST_CASE("the Pins' sin and cos, formed before the position pass, four at a time in the AVX2 set") {
  // Nine Pins: two groups of four and one of one (the AVX2 set repeats its angle),
  // through every quadrant, the ends of the reduction's range and beyond it (2e5
  // rad goes to std::sin and std::cos, and so does the rest of its group).
  const std::vector<std::vector<double>> angleSets = {
      {0.0, 0.7853981633974483, 1.5707963267948966, 2.356194490192345, 3.141592653589793,
       -1.5707963267948966, -3.0, 7.5, 1e4},
      {-0.3, 2e5, 0.1, -1e5, 4.0, -7.0, 1.0, 100.0, -2.5}};
  for (const KernelSet set : {KernelSet::Baseline, KernelSet::Avx2Fma}) {
    if (!isKernelSetAvailable(set)) continue;
    CAPTURE(static_cast<int>(set));
    const auto system = buildSystem(rodChain(9), set);
    const MultibodyTree& tree = system->getTree();
    for (const std::vector<double>& angles : angleSets) {
      State s = system->makeState();
      for (int i = 0; i < 9; ++i) s.updQ()[i] = angles[i];
      system->realize(s, Stage::Position);
      Mat33 R_GP = Mat33::Identity();
      for (int b = 1; b <= 9; ++b) {
        CAPTURE(b);
        const double q = angles[b - 1];
        Mat33 R_PB;  // R(Z, q) from the library's sin and cos
        R_PB << std::cos(q), -std::sin(q), 0, std::sin(q), std::cos(q), 0, 0, 0, 1;
        const Mat33 expected = R_GP * R_PB;
        const Mat33& R_GB = tree.getBodyTransform(s, BodyIndex(b)).R().matrix();
        CHECK((R_GB - expected).cwiseAbs().maxCoeff() < 1e-14);
        R_GP = R_GB;
      }
    }
  }
}
