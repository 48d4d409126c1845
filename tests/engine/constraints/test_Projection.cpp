// Projection onto the constraint manifold and assembly: convergence, the
// minimum-norm (q) and least relative (u) corrections against dense
// pseudo-inverses, the error estimates (trimmed only when projecting), the
// projection limit, quaternions, failure with q restored, assembly from a
// perturbed guess and its failure message; no allocation while projecting.
#include <doctest/doctest.h>

#include "tests/engine/AllocationCounter.h"
#include "tests/engine/constraints/ConstraintTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

double rmsPositionError(const System& system, State& s) {
  system.realize(s, Stage::Position);
  Vector perr;
  system.getConstraints().calcPositionErrors(s, perr);
  return perr.size() ? std::sqrt(perr.squaredNorm() / perr.size()) : 0.0;
}

double rmsVelocityError(const System& system, State& s) {
  system.realize(s, Stage::Velocity);
  Vector verr;
  system.getConstraints().calcVelocityErrors(s, verr);
  return verr.size() ? std::sqrt(verr.squaredNorm() / verr.size()) : 0.0;
}

// P = d perr / dq by central differences (independent of G).
Matrix positionJacobian(const System& system, const State& s) {
  State t = s;
  Vector plus, minus;
  system.realize(t, Stage::Position);
  system.getConstraints().calcPositionErrors(t, plus);
  Matrix P(plus.size(), s.nq());
  const double h = 1e-7;
  for (int k = 0; k < s.nq(); ++k) {
    t.updQ() = s.getQ();
    t.updQ()[k] += h;
    system.realize(t, Stage::Position);
    system.getConstraints().calcPositionErrors(t, plus);
    t.updQ()[k] -= 2 * h;
    system.realize(t, Stage::Position);
    system.getConstraints().calcPositionErrors(t, minus);
    P.col(k) = (plus - minus) / (2 * h);
  }
  return P;
}

}  // namespace

TEST_CASE("projectQ brings a perturbed four-bar back onto the loop in a few iterations") {
  FourBar bar = makeFourBar(Rotation::bodyFixedXYZ(Vec3(0.3, 0.1, -0.2)));
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.9);
  CHECK(rmsPositionError(system, s) <= 1e-14);
  s.updQ() += Vec3(1e-3, -2e-3, 1.5e-3);
  const double tolerance = 1e-8;
  const ProjectionResult r = system.projectQ(s, tolerance);
  CHECK(r.converged);
  CHECK(r.changed);
  CHECK(r.iterations >= 1);
  CHECK(r.iterations <= 4);
  CHECK(r.finalError <= 0.1 * tolerance);
  CHECK(rmsPositionError(system, s) == doctest::Approx(r.finalError).epsilon(1e-6));
  // Already on the manifold: nothing to do.
  const Vector q = s.getQ();
  const ProjectionResult again = system.projectQ(s, tolerance);
  CHECK(again.converged);
  CHECK_FALSE(again.changed);
  CHECK(again.iterations == 0);
  CHECK(s.getQ() == q);
}

TEST_CASE("projectQ's correction is the minimum-norm one (dense pseudo-inverse)") {
  SUBCASE("a linear coupler: one Newton step is exact") {
    // q3 = 0.5 q1 - 2 q2 + 0.1 on a chain of pins: perr is linear in q.
    auto spec = rodChain(3);
    System system;
    for (const BodySpec& b : spec.bodies)
      system.updTree().addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM,
                               b.massProperties);
    system.addConstraint<CoordinateCouplerConstraint>(
        "couple", std::make_shared<LinearCombination>(std::vector<double>{0.5, -2.0}, 0.1),
        std::vector<CoordinateId>{{BodyIndex(1), 0}, {BodyIndex(2), 0}},
        CoordinateId{BodyIndex(3), 0});
    system.buildSystem();
    State s = system.makeState();
    s.updQ() << 0.3, -0.2, 0.9;
    const Vector q0 = s.getQ();
    Matrix P(1, 3);
    P << -0.5, 2.0, 1.0;
    const double perr0 = q0[2] - (0.5 * q0[0] - 2.0 * q0[1] + 0.1);
    const Vector expected = q0 - P.completeOrthogonalDecomposition().pseudoInverse() * Vector::Constant(1, perr0);
    const ProjectionResult r = system.projectQ(s, 1e-12);
    CHECK(r.converged);
    CHECK(r.iterations == 1);
    CHECK((s.getQ() - expected).norm() <= 1e-14);
  }
  SUBCASE("the four-bar: to second order in the perturbation") {
    FourBar bar = makeFourBar();
    const System& system = *bar.system;
    State s = system.makeState();
    setClosed(s, 1.3);
    const double delta = 1e-4;
    s.updQ() += delta * Vec3(1, -0.5, 2);
    const Vector q0 = s.getQ();
    system.realize(s, Stage::Position);
    Vector perr0;
    system.getConstraints().calcPositionErrors(s, perr0);
    const Matrix P = positionJacobian(system, s);  // N = 1 for pins
    const Vector expected = q0 - P.completeOrthogonalDecomposition().pseudoInverse() * perr0;
    const ProjectionResult r = system.projectQ(s, 1e-13);
    CHECK(r.converged);
    CHECK((s.getQ() - expected).norm() <= 50 * delta * delta);
    CHECK((s.getQ() - q0).norm() > 0.1 * delta);
  }
}

TEST_CASE("projectQ on a free body normalizes its quaternion and corrects with N") {
  // A free block hung by a Ball at a corner: perr 3 rows, q has a quaternion.
  System system;
  const BodyIndex block = system.updTree().addBody(
      "block", kGround, Transform(), FreeMobilizer{}, Transform(),
      boxBody(20, Vec3(0.1, 0.05, 0.2), Vec3::Zero()));
  system.addConstraint<BallConstraint>("hook", kGround, Vec3(0, 1, 0), block, Vec3(0.1, 0.05, 0.2));
  system.buildSystem();
  State s = system.makeState();
  Vector& q = s.updQ();
  q << 0.9, 0.1, -0.2, 0.3, 0.2, 0.4, -0.1;  // not unit, far from the hook
  const ProjectionResult r = system.projectQ(s, 1e-10);
  CHECK(r.converged);
  CHECK(s.getQ().head<4>().norm() == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(rmsPositionError(system, s) <= 1e-11);
}

TEST_CASE("projectQ and projectU remove the constraint-normal part of error estimates") {
  FourBar bar = makeFourBar();
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.5);
  s.updQ()[1] += 1e-3;  // needs projecting
  Vector eq(3), eu(3);
  eq << 1e-4, -2e-4, 3e-4;
  eu << -1e-4, 5e-5, 2e-4;
  const Vector eq0 = eq, eu0 = eu;
  REQUIRE(system.projectQ(s, 1e-10, &eq).converged);
  s.updU() << 0.3, 0.1, -0.2;
  REQUIRE(system.projectU(s, 1e-10, &eu).converged);
  const int m = 3;
  const Matrix G = system.getConstraints().getJacobian(s).topRows(m);
  // What is left is tangent (G e = 0), and what was removed is normal (in range G^T).
  CHECK((G * eq).norm() <= 1e-14);
  CHECK((G * eu).norm() <= 1e-14);
  const Eigen::CompleteOrthogonalDecomposition<Matrix> cod(G.transpose());
  const Vector removed = eu0 - eu;
  CHECK((G.transpose() * (cod.solve(removed)) - removed).norm() <= 1e-14);
  CHECK((eq0 - eq).norm() > 1e-6);
  // A wrong-sized estimate is refused.
  Vector wrong(2);
  CHECK_THROWS_WITH_AS(system.projectQ(s, 1e-10, &wrong),
                       doctest::Contains("error estimate has the wrong size; got 2, expected 3"),
                       std::invalid_argument);
}

TEST_CASE("projectU is the least relative velocity correction (Simbody's weights)") {
  // du minimizes |D^-1 du| with D = diag(max(|u_i|, 1)): du = D (G D)^+ verr.
  const auto system = randomConstrainedSystem(4);
  State s = system->makeState();
  randomizeState(*system, s, 44);
  s.updU() *= 3.0;  // some |u_i| > 1, so that the weights matter
  s.setTime(0.3);
  system->realize(s, Stage::Velocity);
  Vector verr;
  system->getConstraints().calcVelocityErrors(s, verr);
  const Matrix G = jacobianFromVelocityErrors(*system, s);
  const Vector d = s.getU().cwiseAbs().cwiseMax(1.0);
  REQUIRE(d.maxCoeff() > 2.0);
  const Matrix GD = G * d.asDiagonal();
  const Vector expected =
      s.getU() - d.asDiagonal() * (GD.completeOrthogonalDecomposition().pseudoInverse() * verr);
  const Vector unweighted = s.getU() - G.completeOrthogonalDecomposition().pseudoInverse() * verr;
  const ProjectionResult r = system->projectU(s, 1e-12);
  CHECK(r.converged);
  CHECK(r.changed);
  CHECK((s.getU() - expected).norm() <= 1e-10 * expected.norm());
  CHECK((unweighted - expected).norm() > 1e-6 * expected.norm());  // the weights did matter
  CHECK(rmsVelocityError(*system, s) <= 1e-12);
}

TEST_CASE("error estimates are left alone when the state needs no projection") {
  FourBar bar = makeFourBar();
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.5);
  s.updU() << 0.3, 0.1, -0.2;
  REQUIRE(system.projectU(s, 1e-13).converged);
  Vector eq(3), eu(3);
  eq << 1e-4, -2e-4, 3e-4;
  eu << -1e-4, 5e-5, 2e-4;
  const Vector eq0 = eq, eu0 = eu;
  const ProjectionResult rq = system.projectQ(s, 1e-10, &eq);
  const ProjectionResult ru = system.projectU(s, 1e-10, &eu);
  CHECK((rq.converged && ru.converged));
  CHECK_FALSE(rq.changed);
  CHECK_FALSE(ru.changed);
  CHECK(eq == eq0);
  CHECK(eu == eu0);
}

TEST_CASE("a state beyond the projection limit is not projected") {
  FourBar bar = makeFourBar();
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.5);
  s.updQ()[1] += 1e-2;  // RMS error ~5e-3
  const Vector q0 = s.getQ();
  const double error = rmsPositionError(system, s);
  const ProjectionResult refused = system.projectQ(s, 1e-6, nullptr, 0.5 * error);
  CHECK_FALSE(refused.converged);
  CHECK_FALSE(refused.changed);
  CHECK(s.getQ() == q0);
  CHECK(refused.finalError == doctest::Approx(error));
  const ProjectionResult accepted = system.projectQ(s, 1e-6, nullptr, 2 * error);
  CHECK(accepted.converged);
  CHECK(rmsPositionError(system, s) <= 1e-6);
  s.updU() << 1.0, 0.5, 0.2;  // off the velocity constraints
  system.realize(s, Stage::Velocity);
  const Vector u0 = s.getU();
  const ProjectionResult velocities = system.projectU(s, 1e-6, nullptr, 1e-9);
  CHECK_FALSE(velocities.converged);
  CHECK(s.getU() == u0);
}

TEST_CASE("a projection that cannot converge restores the state and says so") {
  // A pendulum whose tip is held at a point it cannot reach.
  auto spec = rodChain(1);
  System system;
  system.updTree().addBody("rod", kGround, Transform(), PinMobilizer{}, Transform(), unitRod());
  system.addConstraint<BallConstraint>("tip", BodyIndex(1), Vec3(0, -1, 0), kGround,
                                       Vec3(0, -3, 0));
  system.buildSystem();
  State s = system.makeState();
  s.updQ()[0] = 0.2;
  const Vector q0 = s.getQ();
  const ProjectionResult r = system.projectQ(s, 1e-8);
  CHECK_FALSE(r.converged);
  CHECK_FALSE(r.changed);
  CHECK(s.getQ() == q0);
  CHECK(r.finalError == doctest::Approx(rmsPositionError(system, s)));
  CHECK_THROWS_WITH_AS(system.projectQ(s, 0.0),
                       doctest::Contains("tolerance must be positive and finite; got 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(system.projectU(s, -1.0),
                       doctest::Contains("tolerance must be positive and finite; got -1"),
                       std::invalid_argument);
}

TEST_CASE("assemble brings a rough guess onto the constraints or says which one fails") {
  FourBar bar = makeFourBar();
  const System& system = *bar.system;
  State s = system.makeState();
  const Vec3 closed = FourBar::closedAngles(0.7);
  s.updQ() = closed + Vec3(0.25, -0.3, 0.2);  // a rough guess
  s.updU() << 1, 0, 0;
  system.assemble(s, 1e-10);
  CHECK(rmsPositionError(system, s) <= 1e-10);
  CHECK(rmsVelocityError(system, s) <= 1e-10);
  // The nearby branch (elbow up), not a far one.
  CHECK((s.getQ() - closed).norm() < 0.5);
  // The nearest assembled configuration: q - guess is normal to the loop's
  // manifold (N = 1 for pins), i.e. in the range of P^T.
  {
    const Vec3 guess = closed + Vec3(0.25, -0.3, 0.2);
    system.realize(s, Stage::Position);
    const Matrix P = positionJacobian(system, s);
    const Vector d = s.getQ() - guess;
    const Vector normalPart = P.transpose() * P.transpose().completeOrthogonalDecomposition().solve(d);
    CHECK((d - normalPart).norm() <= 1e-8);
    // and no other assembled q nearby is closer: perturb along the manifold.
    State t = s;
    const Vector tangent = (Matrix::Identity(3, 3) -
                            P.completeOrthogonalDecomposition().pseudoInverse() * P) * Vector::Ones(3);
    for (double eps : {-1e-3, 1e-3}) {
      t.updQ() = s.getQ() + eps * tangent.normalized();
      REQUIRE(system.projectQ(t, 1e-12).converged);
      CHECK((t.getQ() - guess).norm() > (s.getQ() - guess).norm());
    }
  }

  SUBCASE("an unreachable loop") {
    System far;
    far.updTree().addBody("rod", kGround, Transform(), PinMobilizer{}, Transform(), unitRod());
    far.addConstraint<BallConstraint>("loop", BodyIndex(1), Vec3(0, -1, 0), kGround,
                                      Vec3(0, -1.31, 0));
    far.buildSystem();
    State t = far.makeState();
    t.updQ()[0] = 0.4;
    const Vector q0 = t.getQ();
    CHECK_THROWS_WITH_AS(far.assemble(t, 1e-10),
                         doctest::Contains("assembly failed: constraint 'loop' error 0.31 m after"),
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(far.assemble(t, 1e-10),
                         doctest::Contains("iterations; the guess may be too far or the "
                                           "constraints inconsistent"),
                         std::runtime_error);
    CHECK(t.getQ() == q0);
  }
  SUBCASE("inconsistent velocity constraints") {
    System spin;
    const BodyIndex wheel = spin.updTree().addBody("wheel", kGround, Transform(), PinMobilizer{},
                                                   Transform(), unitRod());
    spin.addConstraint<ConstantSpeedConstraint>("fast", wheel, 0, 2.0);
    spin.addConstraint<ConstantSpeedConstraint>("slow", wheel, 0, 1.0);
    spin.buildSystem();
    State t = spin.makeState();
    CHECK_THROWS_WITH_AS(spin.assemble(t, 1e-10),
                         doctest::Contains("constraint 'fast' has velocity error 2 (u left unchanged)"),
                         std::runtime_error);
  }
}

TEST_CASE("projection allocates nothing once the State exists") {
  FourBar bar = makeFourBar(Rotation::bodyFixedXYZ(Vec3(0.2, 0.1, 0)));
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 1.1);
  Vector eq = Vector::Constant(3, 1e-5), eu = Vector::Constant(3, 1e-5);
  system.projectQ(s, 1e-10, &eq);
  system.projectU(s, 1e-10, &eu);
  startCountingAllocations();
  for (int i = 0; i < 5; ++i) {
    s.updQ()[0] += 1e-4;
    s.updU()[1] += 1e-3;
    system.projectQ(s, 1e-10, &eq);
    system.projectU(s, 1e-10, &eu);
  }
  CHECK(stopCountingAllocations() == 0);
}
