// Sinew against Simbody 3.7 (Debian's libsimbody-dev) on the same models: forward
// dynamics udot, inverse dynamics (the residual M udot + c - applied, gravity
// applied), the mass matrix, and body poses, each to 1e-10 relative
// (|Sinew - Simbody| / |Simbody|). Models: rodChain(10), humanoid(), freeBlock(),
// random trees of each mobilizer kind alone, and random trees mixing every kind;
// the Ball family in both of Simbody's orientation modes (quaternions and
// body-fixed XYZ angles). The Simbody side is tests/oracle/simbody/.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/SVD>

#include "engine/math/LinearCombination.h"
#include "engine/math/LinearFunction.h"
#include "engine/math/PolynomialFunction.h"
#include "tests/models/TestModels.h"
#include "tests/models/RandomTree.h"
#include "tests/oracle/SimbodyModels.h"

namespace sinew::testing {
namespace {

constexpr double kTolerance = 1e-10;

struct OracleErrors {
  double udot = 0;      ///< forward dynamics
  double residual = 0;  ///< inverse dynamics at a random udot
  double massMatrix = 0;
  double pose = 0;      ///< max over bodies of |R_GB diff| + |p_GB diff| (absolute)
  double conditionM = 0;  ///< 2-norm condition number of M (bounds the udot error)
  int states = 0;

  void include(const OracleErrors& e) {
    udot = std::max(udot, e.udot);
    residual = std::max(residual, e.residual);
    massMatrix = std::max(massMatrix, e.massMatrix);
    pose = std::max(pose, e.pose);
    conditionM = std::max(conditionM, e.conditionM);
    states += e.states;
  }
  std::string str() const {
    std::ostringstream out;
    out.precision(2);
    out << std::scientific << "udot " << udot << ", residual " << residual << ", M " << massMatrix
        << ", pose " << pose << "; cond(M) " << conditionM << " (max over " << states
        << " states)";
    return out.str();
  }
};

/// Both engines at one random (q, u) and a random udot for inverse dynamics.
OracleErrors compareAtState(const System& system, oracle::SimbodyModel& simbody, unsigned seed) {
  const MultibodyTree& tree = system.getTree();
  State s = system.makeState();
  randomizeState(system, s, seed);
  simbody.setState(s.getQ(), s.getU());

  OracleErrors e;
  e.states = 1;
  system.realize(s, Stage::Acceleration);
  e.udot = relativeError(s.getUDot(), simbody.calcUDot());

  std::mt19937 rng(seed + 7919);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  Vector udot(tree.nu());
  for (int i = 0; i < udot.size(); ++i) udot[i] = dist(rng);
  const AppliedForcesCache& applied = system.getAppliedForces(s);
  Vector residual;
  tree.calcResidualForce(s, udot, applied.mobilityForces, applied.bodyForces_G, residual);
  e.residual = relativeError(residual, simbody.calcResidualForce(udot));

  Matrix M;
  tree.calcM(s, M);
  e.massMatrix = relativeError(M, simbody.calcM());
  if (M.size() > 0) {
    const Vector sigma = Eigen::JacobiSVD<Matrix>(M).singularValues();
    e.conditionM = sigma[0] / sigma[sigma.size() - 1];
  }

  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const Transform& X = tree.getBodyTransform(s, BodyIndex(b));
    const oracle::PeerFrame Xs = simbody.getBodyTransform(b);
    e.pose = std::max(e.pose, (X.R().matrix() - Xs.R).norm() + (X.p() - Xs.p).norm());
  }
  return e;
}

OracleErrors compareWithSimbody(const ModelSpec& spec,
                                const std::vector<FunctionBasedAxesSpec>& functionBasedAxes,
                                bool useEulerAngles, int numStates = 3) {
  const auto system = buildSystem(spec);
  oracle::SimbodyModel simbody(toPeerModel(spec, *system, functionBasedAxes, useEulerAngles));
  REQUIRE(simbody.simbodyNu() == system->getTree().nu());
  OracleErrors all;
  for (int k = 0; k < numStates; ++k) all.include(compareAtState(*system, simbody, 1000u + k));
  return all;
}

void checkErrors(const std::string& what, const OracleErrors& e) {
  MESSAGE(what << ": " << e.str());
  CHECK(e.udot < kTolerance);
  CHECK(e.residual < kTolerance);
  CHECK(e.massMatrix < kTolerance);
  CHECK(e.pose < kTolerance);
}

void checkModel(const ModelSpec& spec, bool bothModes) {
  checkErrors(spec.name + " (Simbody quaternions)", compareWithSimbody(spec, {}, false));
  if (bothModes) checkErrors(spec.name + " (Simbody Euler angles)", compareWithSimbody(spec, {}, true));
}

bool isBallFamily(const std::string& kind) {
  return kind == "Ball" || kind == "BallEuler" || kind == "Free" || kind == "FreeEuler" ||
         kind == "Ellipsoid";
}

/// Random trees of 8 bodies of one kind (Weld with Pins, else nothing moves), over
/// three tree seeds, in both of Simbody's orientation modes for the Ball family.
void checkKind(const std::string& kind) {
  const std::vector<std::string> kinds =
      kind == "Weld" ? std::vector<std::string>{"Weld", "Pin"} : std::vector<std::string>{kind};
  for (const bool euler : {false, true}) {
    if (euler && !isBallFamily(kind)) continue;
    OracleErrors all;
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::vector<FunctionBasedAxesSpec> axes;
      const ModelSpec spec = randomTree(seed, 8, kinds, &axes);
      all.include(compareWithSimbody(spec, axes, euler));
    }
    checkErrors(kind + (euler ? " (Simbody Euler angles)" : " (Simbody quaternions)"), all);
  }
}

}  // namespace

TEST_CASE("rodChain(10)") { checkModel(rodChain(10), false); }
TEST_CASE("humanoid") { checkModel(humanoid(), true); }
TEST_CASE("freeBlock") { checkModel(freeBlock(), true); }
TEST_CASE("welded base, body frames M at the body origins") {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    ModelSpec spec = weldedBaseTree(seed, 20);
    for (BodySpec& b : spec.bodies)  // the peer takes function-based axes only from randomTree
      if (std::holds_alternative<FunctionBasedMobilizer>(b.mobilizer)) b.mobilizer = PinMobilizer{};
    checkModel(spec, true);
  }
}

TEST_CASE("Pins about their body origins on Ground and on a welded base") {
  for (unsigned seed = 1; seed <= 2; ++seed) {
    ModelSpec spec = pinsOnWeldedBase(seed, 14);
    for (BodySpec& b : spec.bodies)
      if (std::holds_alternative<FunctionBasedMobilizer>(b.mobilizer)) b.mobilizer = PinMobilizer{};
    checkModel(spec, true);
  }
}

TEST_CASE("kind Weld") { checkKind("Weld"); }
TEST_CASE("kind Pin") { checkKind("Pin"); }
TEST_CASE("kind Slider") { checkKind("Slider"); }
TEST_CASE("kind Screw") { checkKind("Screw"); }
TEST_CASE("kind Universal") { checkKind("Universal"); }
TEST_CASE("kind Planar") { checkKind("Planar"); }
TEST_CASE("kind Translation") { checkKind("Translation"); }
TEST_CASE("kind Gimbal") { checkKind("Gimbal"); }
TEST_CASE("kind Ball") { checkKind("Ball"); }
TEST_CASE("kind BallEuler") { checkKind("BallEuler"); }
TEST_CASE("kind Free") { checkKind("Free"); }
TEST_CASE("kind FreeEuler") { checkKind("FreeEuler"); }
TEST_CASE("kind Ellipsoid") { checkKind("Ellipsoid"); }
TEST_CASE("kind FunctionBased") { checkKind("FunctionBased"); }

TEST_CASE("random trees mixing every kind") {
  for (const bool euler : {false, true}) {
    OracleErrors all;
    for (unsigned seed = 11; seed <= 15; ++seed) {
      std::vector<FunctionBasedAxesSpec> axes;
      const ModelSpec spec = randomTree(seed, 30, allMobilizerKinds(), &axes);
      all.include(compareWithSimbody(spec, axes, euler));
    }
    checkErrors(std::string("30-body trees, seeds 11-15") +
                    (euler ? " (Simbody Euler angles)" : " (Simbody quaternions)"),
                all);
  }
}

// ---------------------------------------------------------------------------------
// FunctionBased beyond the random trees.

namespace {

/// f(x, y) = 0.9 x + 0.3 sin(x) y + 0.2 x y^2: a translation driven by two
/// coordinates with non-zero mixed partials; df/dx >= 0.6 for |y| <= 1.
class MixedTranslation final : public Function {
 public:
  int argumentSize() const override { return 2; }
  int maxDerivativeOrder() const override { return 2; }
  double calcValue(std::span<const double> a) const override {
    const double x = a[0], y = a[1];
    return 0.9 * x + 0.3 * std::sin(x) * y + 0.2 * x * y * y;
  }
  double calcDerivative(std::span<const int> c, std::span<const double> a) const override {
    const double x = a[0], y = a[1];
    if (c.size() == 1)
      return c[0] == 0 ? 0.9 + 0.3 * std::cos(x) * y + 0.2 * y * y
                       : 0.3 * std::sin(x) + 0.4 * x * y;
    if (c.size() == 2) {
      if (c[0] == 0 && c[1] == 0) return -0.3 * std::sin(x) * y;
      if (c[0] == 1 && c[1] == 1) return 0.4 * x;
      return 0.3 * std::cos(x) + 0.4 * y;  // d2f/dx dy
    }
    throw std::invalid_argument("MixedTranslation: derivatives above order 2 are not defined");
  }
  std::unique_ptr<Function> clone() const override { return std::make_unique<MixedTranslation>(); }
};

FunctionBasedAxis axis(std::shared_ptr<const Function> f, std::vector<int> coordinates,
                       const Vec3& direction) {
  FunctionBasedAxis a;
  a.function = std::move(f);
  a.coordinates = std::move(coordinates);
  a.axis = direction;
  return a;
}

BodySpec functionBasedBody(const std::string& name, int parent, const FunctionBasedAxesSpec& fb) {
  BodySpec b;
  b.name = name;
  b.parent = parent;
  b.mobilizer = FunctionBasedMobilizer(fb.numCoordinates, fb.axes);
  b.X_PF = Transform(Rotation::aboutDirection(Vec3(1, 2, 3), 0.4), Vec3(0.1, -0.2, 0.3));
  b.X_BM = Transform(Rotation::aboutDirection(Vec3(-1, 0.5, 2), 0.7), Vec3(0.2, 0.1, -0.1));
  b.massProperties = MassProperties(1.5, Vec3(0.1, -0.3, 0.05), Inertia(0.05, 0.04, 0.03, 0.002, -0.001, 0.003));
  return b;
}

/// Two FunctionBased bodies whose translations take two coordinates each through a
/// nonlinear function (mixed second partials), rotations each of one coordinate.
ModelSpec multiArgumentModel(std::vector<FunctionBasedAxesSpec>& axes) {
  const Vec3 a1 = Vec3(1, 0.2, 0).normalized(), a2 = Vec3(0, 1, 0.3).normalized(),
             a3 = Vec3(0.1, -0.2, 1).normalized();
  FunctionBasedAxesSpec first;
  first.body = 1;
  first.numCoordinates = 3;
  first.axes = {axis(std::make_shared<LinearFunction>(0.9, 0.1), {0}, a1),
                axis(std::make_shared<PolynomialFunction>(std::vector<double>{0.05, -0.1, 1.0, 0}), {1}, a2),
                axis(std::make_shared<LinearFunction>(-1.1), {2}, a3),
                axis(std::make_shared<MixedTranslation>(), {0, 2}, Vec3::UnitX()),
                axis(std::make_shared<MixedTranslation>(), {1, 0}, Vec3(0.3, 1, 0).normalized()),
                axis(nullptr, {}, Vec3::UnitZ())};
  FunctionBasedAxesSpec second;
  second.body = 2;
  second.numCoordinates = 4;
  second.axes = {axis(std::make_shared<LinearFunction>(1.0), {0}, a3),
                 axis(std::make_shared<LinearFunction>(0.7), {1}, a1),
                 axis(nullptr, {}, a2),
                 axis(std::make_shared<MixedTranslation>(), {2, 3}, Vec3(1, 0, 1).normalized()),
                 axis(std::make_shared<MixedTranslation>(), {3, 0}, Vec3::UnitY()),
                 axis(std::make_shared<LinearCombination>(std::vector<double>{0.5, 1.0}), {1, 2},
                      Vec3(0, -0.2, 1).normalized())};
  axes = {first, second};
  ModelSpec spec;
  spec.name = "functionBasedMultiArgument";
  spec.bodies = {functionBasedBody("first", 0, first), functionBasedBody("second", 1, second)};
  return spec;
}

}  // namespace

TEST_CASE("FunctionBased with multi-argument nonlinear translations") {
  std::vector<FunctionBasedAxesSpec> axes;
  const ModelSpec spec = multiArgumentModel(axes);
  checkErrors(spec.name, compareWithSimbody(spec, axes, false, 5));
}

// Simbody 3.7's FunctionBased builds HDot (MobilizedBodyImpl.h, FunctionBasedImpl::
// CacheInfo::buildHdot) with the angular velocity of the first rotation taken as
// H * (u0, 0, ...) and that of the first two as H * u with u2 zeroed: exact only when
// rotation i depends on q_i alone (as in OpenSim's usual CustomJoints, and in the
// random trees above). With rotation 1 a function of q0 and q1 the two engines must
// agree on M, and on udot they disagree; finite differences of the body velocity
// along the motion tell which acceleration is consistent with the kinematics.
TEST_CASE("FunctionBased whose first rotation takes two coordinates") {
  FunctionBasedAxesSpec fb;
  fb.body = 1;
  fb.numCoordinates = 2;
  fb.axes = {axis(std::make_shared<LinearCombination>(std::vector<double>{1.0, 0.5}), {0, 1},
                  Vec3::UnitX()),
             axis(std::make_shared<LinearFunction>(1.0), {1}, Vec3::UnitY()),
             axis(nullptr, {}, Vec3::UnitZ()),
             axis(std::make_shared<LinearFunction>(0.5), {0}, Vec3::UnitX()),
             axis(nullptr, {}, Vec3::UnitY()),
             axis(nullptr, {}, Vec3::UnitZ())};
  ModelSpec spec;
  spec.name = "functionBasedCoupledRotation";
  spec.bodies = {functionBasedBody("body", 0, fb)};
  const std::vector<FunctionBasedAxesSpec> axes = {fb};

  const auto system = buildSystem(spec);
  const MultibodyTree& tree = system->getTree();
  oracle::SimbodyModel simbody(toPeerModel(spec, *system, axes));
  State s = system->makeState();
  randomizeState(*system, s, 5);
  simbody.setState(s.getQ(), s.getU());
  system->realize(s, Stage::Acceleration);
  const Vector udotSinew = s.getUDot();
  const Vector udotSimbody = simbody.calcUDot();
  Matrix M;
  tree.calcM(s, M);
  CHECK(relativeError(M, simbody.calcM()) < kTolerance);

  // Each engine's A_GB against central differences of its own V_GB along
  // (q, u) + t (qdot, udot) (qdot = u for this mobilizer), with its own udot.
  const SpatialVec A_sinew = tree.getBodyAcceleration(s, BodyIndex(1));
  const SpatialVec A_simbody = simbody.getBodyAcceleration(1);
  const double h = 1e-5;
  auto sinewV = [&](double t, const Vector& udot) {
    State p = system->makeState();
    p.updQ() = s.getQ() + t * s.getU();
    p.updU() = s.getU() + t * udot;
    system->realize(p, Stage::Velocity);
    return SpatialVec(tree.getBodyVelocity(p, BodyIndex(1)));
  };
  auto simbodyV = [&](double t, const Vector& udot) {
    simbody.setState(s.getQ() + t * s.getU(), s.getU() + t * udot);
    return SpatialVec(simbody.getBodyVelocity(1));
  };
  const SpatialVec fdSinew = (sinewV(h, udotSinew) - sinewV(-h, udotSinew)) / (2 * h);
  const SpatialVec fdSimbody = (simbodyV(h, udotSimbody) - simbodyV(-h, udotSimbody)) / (2 * h);
  const double sinewConsistency = (A_sinew - fdSinew).norm() / fdSinew.norm();
  const double simbodyConsistency = (A_simbody - fdSimbody).norm() / fdSimbody.norm();
  MESSAGE("coupled FunctionBased: udot Sinew vs Simbody " << relativeError(udotSinew, udotSimbody)
          << "; |A - finite difference| / |A|: Sinew " << sinewConsistency << ", Simbody "
          << simbodyConsistency);
  CHECK(sinewConsistency < 1e-7);
}

}  // namespace sinew::testing
