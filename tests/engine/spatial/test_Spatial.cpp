// Tests for the spatial-vector operators in engine/spatial/Spatial.h: shifts and
// cross products, checked against explicit 6x6 matrices and by power invariance.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "engine/spatial/Spatial.h"

using namespace sinew;

namespace {

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  // From the raw mt19937 stream (fully specified by the standard, unlike the
  // distributions), so the samples are the same with every standard library.
  double uniform(double lo, double hi) { return lo + (hi - lo) * std::ldexp(engine_(), -32); }
  Vec3 vector() {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v(k) = uniform(-1, 1);
    return v;
  }
  SpatialVec spatial() {
    SpatialVec v;
    for (int k = 0; k < 6; ++k) v(k) = uniform(-1, 1);
    return v;
  }

 private:
  std::mt19937 engine_;
};

// Featherstone's motion cross-product matrix for [w; v]: [[w]x 0; [v]x [w]x].
SpatialMat crossMotionMatrix(const SpatialVec& V) {
  SpatialMat m = SpatialMat::Zero();
  m.topLeftCorner<3, 3>() = crossMatrix(angular(V));
  m.bottomRightCorner<3, 3>() = crossMatrix(angular(V));
  m.bottomLeftCorner<3, 3>() = crossMatrix(linear(V));
  return m;
}

// Jain's phi(p) = [1 [p]x; 0 1].
SpatialMat phi(const Vec3& p) {
  SpatialMat m = SpatialMat::Identity();
  m.topRightCorner<3, 3>() = crossMatrix(p);
  return m;
}

}  // namespace

TEST_CASE("Spatial: layout and crossMatrix") {
  const SpatialVec V = spatialVec(Vec3(1, 2, 3), Vec3(4, 5, 6));
  CHECK((angular(V) - Vec3(1, 2, 3)).norm() == 0);
  CHECK((linear(V) - Vec3(4, 5, 6)).norm() == 0);
  SpatialVec W = V;
  angular(W) = Vec3(7, 8, 9);
  CHECK(W(0) == 7);
  CHECK(W(3) == 4);

  Random random(41);
  for (int n = 0; n < 50; ++n) {
    const Vec3 a = random.vector(), b = random.vector();
    CHECK((crossMatrix(a) * b - a.cross(b)).norm() < 1e-15);
    CHECK((crossMatrix(a) + crossMatrix(a).transpose()).norm() == 0);
  }
}

TEST_CASE("Spatial: shifts are phi^T and phi and preserve power") {
  Random random(42);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p_PB = random.vector();
    const SpatialVec V_P = random.spatial();
    const SpatialVec F_B = random.spatial();
    const SpatialVec V_B = shiftVelocity(V_P, p_PB);
    const SpatialVec F_P = shiftForce(F_B, p_PB);
    CHECK((V_B - phi(p_PB).transpose() * V_P).norm() < 1e-15);
    CHECK((F_P - phi(p_PB) * F_B).norm() < 1e-15);
    // Power does not depend on the point: V_B . F_B == V_P . F_P.
    CHECK(std::abs(V_B.dot(F_B) - V_P.dot(F_P)) < 1e-14);
    // Shifting back undoes the shift.
    CHECK((shiftVelocity(V_B, -p_PB) - V_P).norm() < 1e-15);
    CHECK((shiftForce(F_P, -p_PB) - F_B).norm() < 1e-15);
    // Textbook: the velocity of a point rigidly attached is v_P + w x p_PB; a force
    // applied at B produces about P the moment p_PB x f.
    CHECK((linear(V_B) - (linear(V_P) + angular(V_P).cross(p_PB))).norm() < 1e-15);
    const SpatialVec pureForce = spatialVec(Vec3::Zero(), linear(F_B));
    CHECK((angular(shiftForce(pureForce, p_PB)) - p_PB.cross(linear(F_B))).norm() < 1e-15);
  }
}

TEST_CASE("Spatial: crossMotion and crossForce are dual") {
  Random random(43);
  for (int n = 0; n < 200; ++n) {
    const SpatialVec v = random.spatial(), m = random.spatial(), f = random.spatial();
    CHECK((crossMotion(v, m) - crossMotionMatrix(v) * m).norm() < 1e-15);
    // v x* = -(v x)^T.
    CHECK((crossForce(v, f) + crossMotionMatrix(v).transpose() * f).norm() < 1e-15);
    // (v x m) . f == -m . (v x* f).
    CHECK(std::abs(crossMotion(v, m).dot(f) + m.dot(crossForce(v, f))) < 1e-14);
    CHECK(crossMotion(v, v).norm() < 1e-15);
    // Antisymmetry of the motion cross product.
    CHECK((crossMotion(v, m) + crossMotion(m, v)).norm() < 1e-15);
  }
}
