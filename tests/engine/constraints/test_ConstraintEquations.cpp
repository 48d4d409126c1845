// The constraint equations of every kind against finite differences and
// against each other: verr = d/dt perr, aerr = d/dt verr, G (from the
// constraints' forces and J^T) = d verr / du, aerr = G udot - b; the O(n)
// body-motion passes of ConstraintKinematics against the tree's own. The Ball
// (Simbody's form: velocities at the point C of A coincident with b) differs
// from the plain derivatives off the manifold by w_A x perr and w_A x verr.
#include <doctest/doctest.h>

#include "tests/engine/constraints/ConstraintTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

constexpr unsigned kSeeds[] = {1, 2, 3, 5};

// A random, unassembled state at time 0.4.
State randomState(const System& system, unsigned seed) {
  State s = system.makeState();
  randomizeState(system, s, seed);
  s.setTime(0.4);
  return s;
}

// The Ball's w_A x e for its rows of e (3 entries from `row`), else 0: Ball
// verr = d/dt perr - w_A x perr, aerr = d/dt verr + w_A x verr.
Vector ballCorrection(const System& system, const State& s, const Vector& e) {
  const ConstraintSet& cs = system.getConstraints();
  const int i = cs.findIndex("ball");
  const int row = cs.getHolonomicRow(s, i);
  const BodyIndex a = cs.get(i).getConstrainedBodies()[0];
  const Vec3 w_A = angular(system.getTree().getBodyVelocity(s, a));
  Vector correction = Vector::Zero(e.size());
  correction.segment<3>(row) = w_A.cross(Vec3(e.segment<3>(row)));
  return correction;
}

// Names each row of the equations for CAPTURE.
std::string rowOwner(const System& system, const State& s, int row) {
  const ConstraintSet& cs = system.getConstraints();
  for (int i = 0; i < cs.size(); ++i) {
    const Constraint& c = cs.get(i);
    const int h = cs.getHolonomicRow(s, i), n = cs.getNonholonomicRow(s, i);
    if (h >= 0 && row >= h && row < h + c.getNumHolonomicEquations()) return c.getName();
    if (n >= 0 && row >= n && row < n + c.getNumNonholonomicEquations()) return c.getName();
  }
  return "?";
}

}  // namespace

TEST_CASE("velocity errors are the time derivatives of the position errors") {
  for (unsigned seed : kSeeds) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed);
    const ConstraintSet& cs = system->getConstraints();
    State s = randomState(*system, 40 + seed);
    system->realize(s, Stage::Velocity);
    const int mp = cs.getNumHolonomicEquations(s);
    CHECK(mp == 3 + 1 + 1 + 2 + 6 + 1 + 1 + 1);
    Vector verr;
    cs.calcVelocityErrors(s, verr);
    const double h = 1e-6;
    Vector perrPlus, perrMinus;
    for (int sign : {1, -1}) {
      State t = s;
      t.setTime(s.getTime() + sign * h);
      t.updQ() = s.getQ() + sign * h * s.getQDot();
      system->realize(t, Stage::Position);
      cs.calcPositionErrors(t, sign > 0 ? perrPlus : perrMinus);
    }
    Vector perr;
    cs.calcPositionErrors(s, perr);
    const Vector fd = (perrPlus - perrMinus) / (2 * h) - ballCorrection(*system, s, perr);
    for (int r = 0; r < mp; ++r) {
      CAPTURE(rowOwner(*system, s, r));
      CHECK(std::abs(fd[r] - verr[r]) <= 1e-7 * std::max(1.0, std::abs(verr[r])));
    }
  }
}

TEST_CASE("acceleration errors are the time derivatives of the velocity errors") {
  for (unsigned seed : kSeeds) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed);
    const ConstraintSet& cs = system->getConstraints();
    const MultibodyTree& tree = system->getTree();
    State s = randomState(*system, 60 + seed);
    system->realize(s, Stage::Velocity);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    Vector udot(s.nu());
    for (int i = 0; i < udot.size(); ++i) udot[i] = d(rng);
    Vector aerr;
    cs.calcAccelerationErrors(s, udot, aerr);
    const Vector qdd = calcQDotDot(tree, s, udot);
    const double h = 1e-5;
    Vector plus, minus;
    for (int sign : {1, -1}) {
      State t = s;
      t.setTime(s.getTime() + sign * h);
      t.updQ() = s.getQ() + sign * h * s.getQDot() + 0.5 * h * h * qdd;
      t.updU() = s.getU() + sign * h * udot;
      system->realize(t, Stage::Velocity);
      cs.calcVelocityErrors(t, sign > 0 ? plus : minus);
    }
    Vector verr;
    cs.calcVelocityErrors(s, verr);
    const Vector fd = (plus - minus) / (2 * h) + ballCorrection(*system, s, verr);
    REQUIRE(fd.size() == aerr.size());
    for (int r = 0; r < aerr.size(); ++r) {
      CAPTURE(r);
      CAPTURE(rowOwner(*system, s, r));
      CHECK(std::abs(fd[r] - aerr[r]) <= 1e-6 * std::max(1.0, std::abs(aerr[r])));
    }
  }
}

TEST_CASE("the Jacobian built from constraint forces is d verr / du") {
  for (unsigned seed : kSeeds) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed);
    const ConstraintSet& cs = system->getConstraints();
    State s = randomState(*system, 80 + seed);
    system->realize(s, Stage::Velocity);
    const int m = cs.getNumEquations(s);
    const Matrix reference = jacobianFromVelocityErrors(*system, s);
    const Matrix G = cs.getJacobian(s).topRows(m);
    CHECK(reference.rows() == m);
    for (int r = 0; r < m; ++r) {
      CAPTURE(rowOwner(*system, s, r));
      CHECK((G.row(r) - reference.row(r)).norm() <= 1e-12 * std::max(1.0, reference.row(r).norm()));
    }
    // verr = G u - c: c vanishes for the scleronomic constraints.
    Vector verr;
    cs.calcVelocityErrors(s, verr);
    const Vector c = G * s.getU() - verr;
    for (const char* name : {"ball", "rod", "plane", "line", "weld", "noslip", "coupler"}) {
      const int i = cs.findIndex(name);
      const int h = cs.getHolonomicRow(s, i), n = cs.getNonholonomicRow(s, i);
      const Constraint& k = cs.get(i);
      CAPTURE(name);
      CHECK(c.segment(h, k.getNumHolonomicEquations()).norm() <= 1e-12);
      CHECK(c.segment(n, k.getNumNonholonomicEquations()).norm() <= 1e-12);
    }
  }
}

TEST_CASE("the O(n) products G v and G^T lambda match the Jacobian") {
  for (unsigned seed : kSeeds) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed);
    const ConstraintSet& cs = system->getConstraints();
    State s = randomState(*system, 120 + seed);
    system->realize(s, Stage::Position);
    const int m = cs.getNumEquations(s);
    const Matrix G = cs.getJacobian(s).topRows(m);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    Vector v(s.nu()), lambda(m), Gv, GtLambda;
    for (int i = 0; i < v.size(); ++i) v[i] = d(rng);
    for (int i = 0; i < m; ++i) lambda[i] = d(rng);
    cs.multiplyByG(s, v, Gv);
    cs.multiplyByGTranspose(s, lambda, GtLambda);
    CHECK((Gv - G * v).norm() <= 1e-12 * std::max(1.0, Gv.norm()));
    CHECK((GtLambda - G.transpose() * lambda).norm() <= 1e-12 * std::max(1.0, GtLambda.norm()));
  }
  const auto system = randomConstrainedSystem(1);
  State s = system->makeState();
  system->realize(s, Stage::Position);
  Vector out;
  CHECK_THROWS_WITH_AS(system->getConstraints().multiplyByGTranspose(s, Vector::Zero(3), out),
                       doctest::Contains("lambda has the wrong size; got 3, expected 18"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(system->getConstraints().multiplyByG(s, Vector::Zero(3), out),
                       doctest::Contains("v has the wrong size; got 3, expected"),
                       std::invalid_argument);
}

TEST_CASE("acceleration errors are G udot - b") {
  const auto system = randomConstrainedSystem(7);
  const ConstraintSet& cs = system->getConstraints();
  State s = randomState(*system, 11);
  system->realize(s, Stage::Velocity);
  const int m = cs.getNumEquations(s);
  Vector b, aerr;
  cs.calcAccelerationBias(s, b);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int trial = 0; trial < 3; ++trial) {
    Vector udot(s.nu());
    for (int i = 0; i < udot.size(); ++i) udot[i] = d(rng);
    cs.calcAccelerationErrors(s, udot, aerr);
    const Vector expected = cs.getJacobian(s).topRows(m) * udot - b;
    CHECK((aerr - expected).norm() <= 1e-11 * std::max(1.0, expected.norm()));
  }
}

TEST_CASE("body motion from speeds matches the tree's velocity and acceleration passes") {
  for (unsigned seed : kSeeds) {
    CAPTURE(seed);
    const auto system = buildSystem(randomTree(seed, 14));
    const MultibodyTree& tree = system->getTree();
    State s = system->makeState();
    randomizeState(*system, s, seed + 100);
    system->realize(s, Stage::Acceleration);
    std::vector<SpatialVec> V(tree.getNumBodies()), A(tree.getNumBodies());
    const Vector u = s.getU(), udot = s.getUDot();
    calcBodyVelocitiesFromU(tree, s, std::span<const double>(u.data(), u.size()), V);
    calcBodyAccelerationsFromUDot(tree, s, std::span<const double>(udot.data(), udot.size()), A);
    for (int b = 0; b < tree.getNumBodies(); ++b) {
      CAPTURE(b);
      CHECK((V[b] - tree.getBodyVelocity(s, BodyIndex(b))).norm() <= 1e-12);
      CHECK((A[b] - tree.getBodyAcceleration(s, BodyIndex(b))).norm() <= 1e-10);
    }
  }
}

TEST_CASE("a coordinate constraint on Euler angles uses the rows of N") {
  // A BallEuler body (u = angular velocity, qdot = N u with N != 1): lock its
  // second angle and check the lock's row of G against N from the mobilizer.
  System system;
  const BodyIndex b = system.updTree().addBody(
      "ball", kGround, Transform(), BallEulerMobilizer{}, Transform(),
      MassProperties(1, Vec3(0, -0.5, 0), Inertia(0.1, 0.2, 0.3)));
  system.addConstraint<CoordinateLock>("lock", b, 1, 0.2, true);
  system.buildSystem();
  State s = system.makeState();
  s.updQ() << 0.3, -0.4, 0.7;
  s.updU() << 0.5, -1.0, 2.0;
  system.realize(s, Stage::Velocity);
  const Matrix G = system.getConstraints().getJacobian(s).topRows(1);
  Vector qdot(3), e(3);
  for (int k = 0; k < 3; ++k) {
    e.setZero();
    e[k] = 1;
    system.getTree().calcQDot(s, e, qdot);
    CHECK(G(0, k) == doctest::Approx(qdot[1]).epsilon(1e-14));
  }
  Vector verr;
  system.getConstraints().calcVelocityErrors(s, verr);
  CHECK(verr[0] == doctest::Approx(s.getQDot()[1]).epsilon(1e-14));
}
