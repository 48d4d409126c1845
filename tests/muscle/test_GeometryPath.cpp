// Muscle paths: length, lengthening speed, tension and moment arms, checked
// against the distance formula, finite differences and power balance.
#include "muscle/GeometryPath.h"

#include <doctest/doctest.h>

#include <cmath>

#include "engine/math/LinearFunction.h"
#include "engine/math/SimmSpline.h"
#include "engine/math/Sine.h"
#include "tests/models/TestModels.h"

namespace sinew {
namespace {

std::unique_ptr<System> pinChain(int n) {
  testing::ModelSpec spec = testing::rodChain(n);
  spec.gravity = Vec3::Zero();
  return testing::buildSystem(spec);
}

State stateAt(const System& system, const Vector& q, const Vector& u) {
  State s = system.makeState();
  s.setQ(q);
  s.setU(u);
  system.realize(s, Stage::Velocity);
  return s;
}

/// Ground -> rod1 -> rod2, off the joints' plane so every component matters.
std::vector<PathPoint> threeFixedPoints() {
  return {PathPoint::fixed("origin", kGround, Vec3(0.3, 0.2, 0.05)),
          PathPoint::fixed("via", BodyIndex(1), Vec3(0.1, -0.6, -0.02)),
          PathPoint::fixed("insertion", BodyIndex(2), Vec3(-0.05, -0.5, 0.03))};
}

double lengthAt(const System& system, const GeometryPath& path, const Vector& q) {
  const State s = stateAt(system, q, Vector::Zero(q.size()));
  PathWorkspace ws = path.makeWorkspace(system.getTree());
  return path.calcLength(system.getTree(), s, ws);
}

/// Central difference of the length along a q direction.
double lengthSlope(const System& system, const GeometryPath& path, const Vector& q,
                   const Vector& direction, double h = 1e-6) {
  return (lengthAt(system, path, q + h * direction) - lengthAt(system, path, q - h * direction)) /
         (2 * h);
}

/// Checks r = -dL/dq for every coordinate; returns the largest difference.
double momentArmError(const System& system, const GeometryPath& path, const Vector& q) {
  const MultibodyTree& tree = system.getTree();
  const State s = stateAt(system, q, Vector::Zero(q.size()));
  PathWorkspace ws = path.makeWorkspace(tree);
  const Vector r = path.calcMomentArms(tree, s, ws);
  double worst = 0;
  for (int i = 0; i < q.size(); ++i) {
    const Vector e = Vector::Unit(q.size(), i);
    const double fd = -lengthSlope(system, path, q, e);
    CHECK(r[i] == doctest::Approx(fd).epsilon(1e-7));
    worst = std::max(worst, std::abs(r[i] - fd));
  }
  return worst;
}

/// A point on rod2 whose x follows q1 (rod1's pin: a coupled coordinate) and
/// whose y follows q2 (rod2's own pin).
PathPoint movingPoint(const MultibodyTree& tree) {
  std::array<std::unique_ptr<Function>, 3> functions;
  functions[0] = std::make_unique<Sine>(0.1, 2.0, 0.3);
  functions[1] = std::make_unique<LinearFunction>(-0.2, -0.5);
  const PathCoordinate q1 = PathCoordinate::of(tree, BodyIndex(1), 0);
  const PathCoordinate q2 = PathCoordinate::of(tree, BodyIndex(2), 0);
  return PathPoint::moving("moving", BodyIndex(2), Vec3(0, 0, 0.04), std::move(functions),
                           {q1, q2, PathCoordinate{}});
}

}  // namespace

TEST_CASE("GeometryPath: a straight two-point path has the distance formula's length") {
  const auto system = pinChain(1);
  const Vec3 p_GO(0.3, 0.2, 0.05), p_BI(0.1, -0.6, -0.02);
  const GeometryPath path(system->getTree(), {PathPoint::fixed("origin", kGround, p_GO),
                                              PathPoint::fixed("insertion", BodyIndex(1), p_BI)});
  for (double angle : {-1.2, 0.0, 0.4, 2.5}) {
    // Rod1 turns about Z by the pin angle from a joint at Go.
    const Vec3 p_GI(std::cos(angle) * p_BI.x() - std::sin(angle) * p_BI.y(),
                    std::sin(angle) * p_BI.x() + std::cos(angle) * p_BI.y(), p_BI.z());
    CHECK(lengthAt(*system, path, Vector::Constant(1, angle)) ==
          doctest::Approx((p_GI - p_GO).norm()).epsilon(1e-14));
  }
}

TEST_CASE("GeometryPath: lengthening speed is the time derivative of the length") {
  const auto system = pinChain(2);
  const MultibodyTree& tree = system->getTree();
  std::vector<PathPoint> points = threeFixedPoints();
  points.push_back(movingPoint(tree));
  const GeometryPath path(tree, std::move(points));
  const Vector q = (Vector(2) << 0.4, -0.9).finished();
  const Vector u = (Vector(2) << 1.3, 0.7).finished();
  PathWorkspace ws = path.makeWorkspace(tree);
  const double speed = path.calcLengtheningSpeed(tree, stateAt(*system, q, u), ws);
  // Along q(t) = q + u t, dL/dt at t = 0 by central differences.
  CHECK(speed == doctest::Approx(lengthSlope(*system, path, q, u)).epsilon(1e-7));
  CHECK(std::abs(speed) > 0.1);  // the motion does change the length
}

TEST_CASE("GeometryPath: moment arms from unit tension equal -dL/dq on a pin chain") {
  const auto system = pinChain(2);
  const GeometryPath path(system->getTree(), threeFixedPoints());
  for (const Vector& q : {Vector((Vector(2) << 0.4, -0.9).finished()),
                          Vector((Vector(2) << -1.1, 1.7).finished())})
    CHECK(momentArmError(*system, path, q) < 1e-8);
}

TEST_CASE("GeometryPath: moving path point moment arms include the coordinate's own term") {
  const auto system = pinChain(2);
  const MultibodyTree& tree = system->getTree();
  std::vector<PathPoint> points = threeFixedPoints();
  points.back() = movingPoint(tree);
  const GeometryPath path(tree, std::move(points));
  CHECK(momentArmError(*system, path, (Vector(2) << 0.4, -0.9).finished()) < 1e-8);
  // Without the mobility-force term rod1's moment arm would miss dx/dq1.
  const State s = stateAt(*system, (Vector(2) << 0.4, -0.9).finished(), Vector::Zero(2));
  PathWorkspace ws = path.makeWorkspace(tree);
  path.calcMomentArms(tree, s, ws);
  CHECK(ws.mobilityForces.norm() > 1e-3);
}

TEST_CASE("GeometryPath: a SimmSpline moving point (OpenSim's knee patella form) matches -dL/dq") {
  const auto system = pinChain(2);
  const MultibodyTree& tree = system->getTree();
  const PathCoordinate q2 = PathCoordinate::of(tree, BodyIndex(2), 0);
  std::array<std::unique_ptr<Function>, 3> functions;
  functions[0] = std::make_unique<SimmSpline>(std::vector<double>{-2.0, -1.0, 0.0, 1.0, 2.0},
                                              std::vector<double>{0.05, 0.02, 0.0, 0.03, 0.08});
  functions[1] = std::make_unique<SimmSpline>(std::vector<double>{-2.0, -0.5, 0.5, 2.0},
                                              std::vector<double>{-0.3, -0.45, -0.5, -0.42});
  std::vector<PathPoint> points = threeFixedPoints();
  points.back() = PathPoint::moving("patella", BodyIndex(2), Vec3(0, 0, 0.01),
                                    std::move(functions), {q2, q2, PathCoordinate{}});
  const GeometryPath path(tree, std::move(points));
  for (const Vector& q : {Vector((Vector(2) << 0.4, -0.9).finished()),
                          Vector((Vector(2) << -0.2, 1.3).finished())})
    CHECK(momentArmError(*system, path, q) < 1e-7);
}

TEST_CASE("GeometryPath: a conditional path point joins the path only within its range") {
  const auto system = pinChain(2);
  const MultibodyTree& tree = system->getTree();
  std::vector<PathPoint> points = threeFixedPoints();
  const PathCoordinate q2 = PathCoordinate::of(tree, BodyIndex(2), 0);
  points.insert(points.begin() + 2, PathPoint::conditional("wrap", BodyIndex(1),
                                                           Vec3(0.2, -1.0, 0), q2, -0.5, 0.5));
  const GeometryPath withCondition(tree, points);
  const GeometryPath without(tree, threeFixedPoints());
  std::vector<PathPoint> alwaysPoints = threeFixedPoints();
  alwaysPoints.insert(alwaysPoints.begin() + 2,
                      PathPoint::fixed("wrap", BodyIndex(1), Vec3(0.2, -1.0, 0)));
  const GeometryPath always(tree, std::move(alwaysPoints));
  for (double q2Value : {-0.8, -0.49, 0.0, 0.49, 0.8}) {
    const Vector q = (Vector(2) << 0.3, q2Value).finished();
    const bool inRange = std::abs(q2Value) <= 0.5;
    const double expected = lengthAt(*system, inRange ? always : without, q);
    CHECK(lengthAt(*system, withCondition, q) == doctest::Approx(expected).epsilon(1e-14));
    const State s = stateAt(*system, q, Vector::Zero(2));
    PathWorkspace ws = withCondition.makeWorkspace(tree);
    withCondition.findActivePoints(tree, s, ws);
    CHECK(ws.numActive == (inRange ? 4 : 3));
  }
  // The via point changes the length: the switch is visible.
  const Vector q = (Vector(2) << 0.3, 0.0).finished();
  CHECK(std::abs(lengthAt(*system, always, q) - lengthAt(*system, without, q)) > 1e-3);
}

TEST_CASE("GeometryPath: power of the tension equals -T times the lengthening speed") {
  const auto system = pinChain(2);
  const MultibodyTree& tree = system->getTree();
  std::vector<PathPoint> points = threeFixedPoints();
  points.push_back(movingPoint(tree));
  const GeometryPath path(tree, std::move(points));
  const Vector u = (Vector(2) << -0.6, 2.1).finished();
  const State s = stateAt(*system, (Vector(2) << 0.7, 0.2).finished(), u);
  PathWorkspace ws = path.makeWorkspace(tree);
  std::vector<SpatialVec> bodyForces(tree.getNumBodies(), SpatialVec::Zero());
  Vector mobilityForces = Vector::Zero(tree.nu());
  ForceAccumulator forces{bodyForces, mobilityForces};
  const double tension = 37.5;
  path.addInTension(tree, s, tension, ws, forces);
  Vector f;
  tree.multiplyBySystemJacobianTranspose(s, bodyForces, f);
  f += mobilityForces;
  const double speed = path.calcLengtheningSpeed(tree, s, ws);
  CHECK(f.dot(u) == doctest::Approx(-tension * speed).epsilon(1e-12));
  // Equal and opposite segment forces: no net force on the whole system, so the
  // moving bodies' net force balances the pull T e on the origin, on ground (which
  // the path leaves out of the body forces: ground takes none).
  CHECK(bodyForces[kGround].norm() == 0);
  SpatialVec total = SpatialVec::Zero();
  for (const SpatialVec& F : bodyForces) total += F;
  const Vec3 p_GV = tree.getBodyTransform(s, BodyIndex(1)) * Vec3(0.1, -0.6, -0.02);
  const Vec3 e = (p_GV - Vec3(0.3, 0.2, 0.05)).normalized();  // origin to via, in G
  CHECK((total.tail<3>() + tension * e).norm() < 1e-12);
  CHECK(total.tail<3>().norm() > 1);
}

TEST_CASE("GeometryPath: runs of points on one body (rigid segments) keep length, moment arms and power") {
  const auto system = pinChain(2);
  const MultibodyTree& tree = system->getTree();
  std::vector<PathPoint> points = {
      PathPoint::fixed("origin", kGround, Vec3(0.3, 0.2, 0.05)),
      PathPoint::fixed("via1", BodyIndex(1), Vec3(0.1, -0.6, -0.02)),
      PathPoint::fixed("via2", BodyIndex(1), Vec3(0.15, -0.8, 0.01)),
      PathPoint::fixed("via3", BodyIndex(1), Vec3(0.05, -1.0, 0.0)),
      PathPoint::fixed("insertion", BodyIndex(2), Vec3(-0.05, -0.5, 0.03))};
  const GeometryPath path(tree, points);
  for (const Vector& q : {Vector((Vector(2) << 0.4, -0.9).finished()),
                          Vector((Vector(2) << -1.1, 1.7).finished())}) {
    // Length: the polyline through every point located in G.
    const State s = stateAt(*system, q, Vector::Zero(2));
    double expected = 0;
    for (size_t i = 1; i < points.size(); ++i) {
      const auto p_G = [&](const PathPoint& point) {
        const Transform& X_GB = tree.getBodyTransform(s, point.getBody());
        return Vec3(X_GB.p() + X_GB.rotate(point.getFixedLocationInBody()));
      };
      expected += (p_G(points[i]) - p_G(points[i - 1])).norm();
    }
    CHECK(lengthAt(*system, path, q) == doctest::Approx(expected).epsilon(1e-14));
    CHECK(momentArmError(*system, path, q) < 1e-8);
  }
  // A moving point on the same body makes its segments non-rigid: power still balances.
  std::array<std::unique_ptr<Function>, 3> functions;
  functions[0] = std::make_unique<Sine>(0.1, 2.0, 0.3);
  const PathCoordinate q2 = PathCoordinate::of(tree, BodyIndex(2), 0);
  points.insert(points.begin() + 3, PathPoint::moving("slider", BodyIndex(1), Vec3(0, -0.9, 0.02),
                                                      std::move(functions), {q2, {}, {}}));
  const GeometryPath withMoving(tree, std::move(points));
  const Vector u = (Vector(2) << -0.6, 2.1).finished();
  const State s = stateAt(*system, (Vector(2) << 0.7, 0.2).finished(), u);
  PathWorkspace ws = withMoving.makeWorkspace(tree);
  std::vector<SpatialVec> bodyForces(tree.getNumBodies(), SpatialVec::Zero());
  Vector mobilityForces = Vector::Zero(tree.nu());
  ForceAccumulator forces{bodyForces, mobilityForces};
  withMoving.addInTension(tree, s, 2.0, ws, forces);
  Vector f;
  tree.multiplyBySystemJacobianTranspose(s, bodyForces, f);
  f += mobilityForces;
  const double speed = withMoving.calcLengtheningSpeed(tree, s, ws);
  CHECK(f.dot(u) == doctest::Approx(-2.0 * speed).epsilon(1e-12));
  CHECK(speed == doctest::Approx(lengthSlope(*system, withMoving, (Vector(2) << 0.7, 0.2).finished(), u))
                     .epsilon(1e-7));
  CHECK(momentArmError(*system, withMoving, (Vector(2) << 0.7, 0.2).finished()) < 1e-7);
}

TEST_CASE("GeometryPath: bad input is reported with the path and point names") {
  const auto system = pinChain(1);
  const MultibodyTree& tree = system->getTree();
  const PathCoordinate q1 = PathCoordinate::of(tree, BodyIndex(1), 0);
  CHECK_THROWS_WITH_AS(PathPoint::conditional("c", BodyIndex(1), Vec3::Zero(), q1, 1.0, -1.0),
                       doctest::Contains("ConditionalPathPoint 'c': range must satisfy"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PathCoordinate::of(tree, BodyIndex(1), 1),
                       doctest::Contains("body 'rod1' has no scalar coordinate 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GeometryPath(tree, {PathPoint::fixed("far", BodyIndex(5), Vec3::Zero())},
                                    "biceps"),
                       doctest::Contains("GeometryPath 'biceps': path point 'far': body 5 of 2 is not in"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GeometryPath(tree, {PathPoint::conditional("c", BodyIndex(1), Vec3::Zero(),
                                                                   PathCoordinate{BodyIndex(1), 3, 3, 3}, 0, 1)}),
                       doctest::Contains("path point 'c': coordinate 3 of body 1 is not in the tree"),
                       std::invalid_argument);
  std::array<std::unique_ptr<Function>, 3> functions;
  functions[2] = std::make_unique<LinearFunction>();
  CHECK_THROWS_WITH_AS(PathPoint::moving("m", BodyIndex(1), Vec3::Zero(), std::move(functions), {}),
                       doctest::Contains("MovingPathPoint 'm': location function z has no"),
                       std::invalid_argument);
  const GeometryPath path(tree, {PathPoint::fixed("o", kGround, Vec3::Zero()),
                                 PathPoint::conditional("c", BodyIndex(1), Vec3(1, 0, 0), q1,
                                                        0.0, 1.0)}, "biceps");
  PathWorkspace ws = path.makeWorkspace(tree);
  const State s = stateAt(*system, Vector::Constant(1, 2.0), Vector::Zero(1));
  PathWorkspace otherWs = GeometryPath(tree, {}).makeWorkspace(tree);  // sized for no points
  CHECK_THROWS_WITH_AS(path.calcLength(tree, s, otherWs),
                       doctest::Contains("workspace has the wrong size; got 0, expected 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(path.calcLength(tree, s, ws),
                       doctest::Contains("at least two active points; got 1 of 2"),
                       std::runtime_error);
}

}  // namespace sinew
