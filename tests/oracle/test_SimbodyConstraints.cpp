// Constrained forward dynamics against Simbody 3.7: the same models with the
// same constraints (Ball, Weld, PointInPlane, PointOnLine, Rod, NoSlip1D,
// ConstantSpeed, CoordinateCoupler, PrescribedMotion), udot compared to 1e-9
// relative. States have u on the velocity constraints (Sinew's projectU):
// Simbody writes some position errors differently (Rod: (d.d - L^2)/2, its own
// line frame), and such equations give the same accelerations only there. The
// Simbody side is tests/oracle/simbody/SimbodyConstrainedPeer.
#include <doctest/doctest.h>

#include <functional>
#include <random>
#include <string>

#include <Eigen/SVD>

#include "engine/constraints/AllConstraints.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/Sine.h"
#include "tests/models/RandomTree.h"
#include "tests/oracle/ConstrainedModels.h"
#include "tests/oracle/SimbodyModels.h"
#include "tests/oracle/simbody/SimbodyConstrainedPeer.h"

namespace sinew::testing {
namespace {

constexpr double kTolerance = 1e-9;

/// A model spec, its Sinew system (with constraints) and the Simbody peer.
struct ConstrainedPair {
  std::unique_ptr<System> sinew;
  std::unique_ptr<oracle::SimbodyConstrainedModel> simbody;
};

ConstrainedPair buildPair(const ConstraintList& constraints, const ModelSpec& spec,
                          const std::vector<FunctionBasedAxesSpec>& axes = {}) {
  ConstrainedPair pair;
  pair.sinew = constraints.buildSinew(spec);
  pair.simbody = std::make_unique<oracle::SimbodyConstrainedModel>(
      toPeerModel(spec, *pair.sinew, axes), constraints.peers());
  return pair;
}

bool plainCoordinates(const Mobilizer& m) {
  const std::string kind = mobilizerKindName(m);
  return mobilizerNq(m) > 0 && kind != "Ball" && kind != "BallEuler" && kind != "Free" &&
         kind != "FreeEuler" && kind != "Ellipsoid";
}

}  // namespace

TEST_CASE("constrained four-bar against Simbody") {
  ModelSpec spec;
  spec.name = "fourbar";
  const double lengths[3] = {1.0, 2.2, 1.8};
  for (int i = 0; i < 3; ++i) {
    BodySpec b;
    b.name = "link" + std::to_string(i + 1);
    b.parent = i;
    b.mobilizer = PinMobilizer{};
    b.X_PF = i == 0 ? Transform(Rotation::bodyFixedXYZ(Vec3(0.3, -0.2, 0.1)), Vec3::Zero())
                    : Transform(Vec3(lengths[i - 1], 0, 0));
    b.massProperties = MassProperties(1.0 + 0.3 * i, Vec3(lengths[i] / 2, 0, 0),
                                      Inertia(1e-3, lengths[i] * lengths[i] / 12,
                                              lengths[i] * lengths[i] / 12));
    spec.bodies.push_back(b);
  }
  ConstraintList constraints;
  // Closing point off the plane-normal direction: the four-bar stays planar.
  constraints.ball(3, Vec3(lengths[2], 0, 0), 0,
                   Rotation::bodyFixedXYZ(Vec3(0.3, -0.2, 0.1)) * Vec3(2.0, 0, 0));
  ConstrainedPair pair = buildPair(constraints, spec);
  // Assembled, so that the Ball's out-of-plane row is redundant as in use.
  State s = pair.sinew->makeState();
  s.updQ() << 0.9, 0.5, 1.5;
  s.updU() << 1.2, 0, 0;
  pair.sinew->assemble(s, 1e-13);
  pair.sinew->realize(s, Stage::Acceleration);
  const Vector reference = pair.simbody->calcUDot(0, s.getQ(), s.getU());
  CHECK((s.getUDot() - reference).norm() <= kTolerance * reference.norm());
}

TEST_CASE("random trees with one constraint of every kind against Simbody") {
  // Every constraint is made to hold at a random pose q0 (its stations, length,
  // height, line point, weld frame, coupler offset and prescribed phase come
  // from the bodies' poses there), so the comparison is on the constraint
  // manifold; u is random, projected onto the velocity constraints.
  int compared = 0;
  double worst = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    std::vector<FunctionBasedAxesSpec> axes;
    const ModelSpec spec = randomTree(seed, 20, allMobilizerKinds(), &axes);
    const auto free = buildSystem(spec);
    State pose = free->makeState();
    randomizeState(*free, pose, seed + 500);
    free->realize(pose, Stage::Position);
    const MultibodyTree& tree = free->getTree();
    auto X = [&](int b) { return tree.getBodyTransform(pose, BodyIndex(b)); };
    const double t0 = 0.35;

    const int n = static_cast<int>(spec.bodies.size());
    std::mt19937 rng(seed + 1000);
    std::uniform_int_distribution<int> anyBody(1, n);
    auto other = [&](int a) {
      int b = anyBody(rng);
      while (b == a) b = std::uniform_int_distribution<int>(0, n)(rng);
      return b;
    };
    auto station = [&] { return randomVec3(rng, 0.5); };
    std::vector<int> plain;
    for (int i = 0; i < n; ++i)
      if (plainCoordinates(spec.bodies[i].mobilizer)) plain.push_back(i + 1);
    REQUIRE(plain.size() >= 4);
    ConstraintList c;
    int a = anyBody(rng), b = other(a);
    Vec3 pa = station();
    c.ball(a, pa, b, X(b).inverse() * (X(a) * pa));
    a = anyBody(rng);
    b = other(a);
    pa = station();
    Vec3 pb = station();
    c.rod(a, pa, b, pb, (X(b) * pb - X(a) * pa).norm());
    a = anyBody(rng);
    b = other(a);
    const Vec3 normal = randomVec3(rng, 1.0).normalized();
    pb = station();
    c.plane(a, normal, normal.dot(X(a).inverse() * (X(b) * pb)), b, pb);
    a = anyBody(rng);
    b = other(a);
    pb = station();
    c.line(a, randomVec3(rng, 1.0), X(a).inverse() * (X(b) * pb), b, pb);
    a = anyBody(rng);
    b = other(a);
    const Transform X_AF(randomRotation(rng), station());
    c.weld(a, X_AF, b, X(b).inverse() * X(a) * X_AF);
    const double q1 = pose.getQ()[tree.getBody(BodyIndex(plain[0])).qStart];
    const double q2 = pose.getQ()[tree.getBody(BodyIndex(plain[1])).qStart];
    const double q3 = pose.getQ()[tree.getBody(BodyIndex(plain[2])).qStart];
    c.coupler(std::make_shared<PolynomialFunction>(std::vector<double>{
                  0.3, -0.2, 0.7, q2 - (0.3 * q1 * q1 * q1 - 0.2 * q1 * q1 + 0.7 * q1)}),
              plain[0], plain[1]);
    c.prescribed(std::make_shared<Sine>(0.4, 1.7, 0.3, q3 - 0.4 * std::sin(1.7 * t0 + 0.3)),
                 plain[2]);
    c.speed(plain[3], 0, 0.6);
    ConstrainedPair pair = buildPair(c, spec, axes);

    const System& system = *pair.sinew;
    State s = system.makeState();
    s.updQ() = pose.getQ();
    s.setTime(t0);
    randomizeState(system, s, seed + 900);
    s.updQ() = pose.getQ();  // keep the pose, take the random u
    system.realize(s, Stage::Position);
    Vector perr;
    system.getConstraints().calcPositionErrors(s, perr);
    REQUIRE(perr.lpNorm<Eigen::Infinity>() <= 1e-12);
    const int m = system.getConstraints().getNumEquations(s);
    const Eigen::JacobiSVD<Matrix> svd(system.getConstraints().getJacobian(s).topRows(m));
    if (svd.singularValues()[m - 1] < 1e-6 * svd.singularValues()[0]) continue;  // redundant
    REQUIRE(system.projectU(s, 1e-12).converged);
    system.realize(s, Stage::Acceleration);
    const Vector reference = pair.simbody->calcUDot(s.getTime(), s.getQ(), s.getU());
    const double error = (s.getUDot() - reference).norm() / std::max(1.0, reference.norm());
    ++compared;
    worst = std::max(worst, error);
    CHECK(error <= kTolerance);
  }
  CHECK(compared >= 6);
  MESSAGE("constrained udot vs Simbody: worst relative error ", worst, " over ", compared,
          " random trees");
}

TEST_CASE("a wheel rolling on a NoSlip1D against Simbody") {
  // Simbody differentiates the material points' velocities (NoSlip1D.h): for a
  // wheel, whose contact point moves along the rim, this equals d/dt verr.
  ModelSpec spec;
  spec.name = "wheel";
  const double slope = 0.3, radius = 0.3;
  const Rotation incline = Rotation::aboutAxis(Axis::Z, -slope);
  BodySpec axle;
  axle.name = "axle";
  axle.parent = 0;
  axle.mobilizer = SliderMobilizer{};
  axle.X_PF = Transform(incline, incline * Vec3(0, radius, 0));
  axle.massProperties = MassProperties(0.5, Vec3::Zero(), Inertia(0.01, 0.01, 0.01));
  BodySpec wheel;
  wheel.name = "wheel";
  wheel.parent = 1;
  wheel.mobilizer = PinMobilizer{};
  wheel.massProperties = MassProperties(2.0, Vec3(0.01, 0.02, 0), Inertia(0.05, 0.05, 0.09));
  spec.bodies = {axle, wheel};
  ConstraintList c;
  c.noSlip(1, Vec3(0, -radius, 0), Vec3(1, 0, 0), 0, 2);
  ConstrainedPair pair = buildPair(c, spec);
  State s = pair.sinew->makeState();
  s.updQ() << 0.4, 1.1;
  s.updU() << 0.8, 0.0;
  REQUIRE(pair.sinew->projectU(s, 1e-14).converged);
  pair.sinew->realize(s, Stage::Acceleration);
  const Vector reference = pair.simbody->calcUDot(0, s.getQ(), s.getU());
  CHECK((s.getUDot() - reference).norm() <= kTolerance * reference.norm());
}

}  // namespace sinew::testing
