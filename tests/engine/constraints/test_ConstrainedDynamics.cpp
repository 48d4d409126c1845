// Constrained forward dynamics: the O(n) multiplier solve against a dense KKT
// solve, aerr = 0, per-constraint forces that balance the equations of motion
// and do no work, redundant constraints, the rolling wheel's textbook
// acceleration, cache hits and no allocation.
#include <doctest/doctest.h>

#include "tests/engine/AllocationCounter.h"
#include "tests/engine/constraints/ConstraintTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

// Smallest over largest singular value of the state's G.
double jacobianConditionInverse(const System& system, const State& s) {
  const int m = system.getConstraints().getNumEquations(s);
  const Eigen::JacobiSVD<Matrix> svd(system.getConstraints().getJacobian(s).topRows(m));
  return svd.singularValues()[m - 1] / svd.singularValues()[0];
}

}  // namespace

TEST_CASE("constrained accelerations match a dense KKT solve on random trees") {
  // Seeds whose random constraints are independent (others over-constrain a loop;
  // seed 8 puts a Ball across a Planar joint, whose out-of-plane row is redundant).
  for (unsigned seed : {1u, 2u, 4u, 6u, 10u, 14u}) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed);
    State s = system->makeState();
    randomizeState(*system, s, 300 + seed);
    s.setTime(0.7);
    system->realize(s, Stage::Acceleration);
    REQUIRE(jacobianConditionInverse(*system, s) > 1e-4);
    Vector udot, lambda;
    solveKkt(*system, s, udot, lambda);
    const double scale = std::max(1.0, udot.norm());
    CHECK((s.getUDot() - udot).norm() <= 1e-9 * scale);
    const Vector& multipliers = system->getConstraints().getMultipliers(s);
    const int m = system->getConstraints().getNumEquations(s);
    CHECK((multipliers.head(m) - lambda).norm() <= 1e-8 * std::max(1.0, lambda.norm()));
    // The acceleration errors vanish, measured from the tree's own accelerations.
    Vector aerr;
    system->getConstraints().calcAccelerationErrors(s, aerr);
    CHECK(aerr.lpNorm<Eigen::Infinity>() <= 1e-10 * scale);
  }
}

TEST_CASE("the four-bar's loop point does not accelerate by the tree's station kinematics") {
  FourBar bar = makeFourBar(Rotation::bodyFixedXYZ(Vec3(0.1, 0.2, 0.3)));
  State s = bar.system->makeState();
  setClosed(s, 2.0);
  s.updU() << 1.5, 0, 0;
  REQUIRE(bar.system->projectU(s, 1e-14).converged);
  bar.system->realize(s, Stage::Acceleration);
  const Vec3 a = bar.system->getTree().findStationAccelerationInGround(
      s, bar.rocker, Vec3(FourBar::kRocker, 0, 0));
  CHECK(a.norm() <= 1e-10);
  CHECK(std::abs(s.getUDot()[0]) > 1e-3);  // it does move
  // The loop's force pair is equal and opposite: +lambda on the rocker (body
  // A: perr = p_b - p_a, so -G^T lambda pushes A by +lambda), -lambda on ground.
  const ConstraintForces& F = bar.system->getConstraints().getForces(s, 0);
  CHECK((linear(F.bodyForces_G[0]) + linear(F.bodyForces_G[1])).norm() <= 1e-12);
  CHECK((linear(F.bodyForces_G[0]) - F.multipliers).norm() <= 1e-12);
}

TEST_CASE("constraint forces balance the equations of motion") {
  for (unsigned seed : {2u, 4u}) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed);
    const MultibodyTree& tree = system->getTree();
    const ConstraintSet& cs = system->getConstraints();
    State s = system->makeState();
    randomizeState(*system, s, seed);
    system->realize(s, Stage::Acceleration);
    // M udot + c = applied + sum over constraints of their reported forces.
    const AppliedForcesCache& applied = system->getAppliedForces(s);
    std::vector<SpatialVec> F = applied.bodyForces_G;
    Vector f = applied.mobilityForces;
    for (int i = 0; i < cs.size(); ++i) {
      const Constraint& c = cs.get(i);
      const ConstraintForces& forces = cs.getForces(s, i);
      for (size_t j = 0; j < c.getConstrainedBodies().size(); ++j)
        F[c.getConstrainedBodies()[j]] += forces.bodyForces_G[j];
      for (size_t j = 0; j < c.getConstrainedMobilities().size(); ++j)
        f[c.getConstrainedMobilities()[j]] += forces.mobilityForces[j];
    }
    Vector residual;
    tree.calcResidualForce(s, s.getUDot(), f, F, residual);
    CHECK(residual.norm() <= 1e-9 * std::max(1.0, f.norm()));
  }
}

TEST_CASE("holonomic and scleronomic constraint forces do no work") {
  for (unsigned seed : {1u, 3u, 8u}) {
    CAPTURE(seed);
    const auto system = randomConstrainedSystem(seed, 14, /*rheonomic=*/false);
    const MultibodyTree& tree = system->getTree();
    const ConstraintSet& cs = system->getConstraints();
    State s = system->makeState();
    randomizeState(*system, s, seed + 20);
    // Velocities on the constraints (positions need not be: the power is -lambda^T G u).
    const ProjectionResult r = system->projectU(s, 1e-13);
    REQUIRE(r.converged);
    system->realize(s, Stage::Acceleration);
    for (int i = 0; i < cs.size(); ++i) {
      const Constraint& c = cs.get(i);
      CAPTURE(c.getName());
      const ConstraintForces& forces = cs.getForces(s, i);
      double power = 0, scale = 0;
      for (size_t j = 0; j < c.getConstrainedBodies().size(); ++j) {
        const SpatialVec& V = tree.getBodyVelocity(s, c.getConstrainedBodies()[j]);
        power += forces.bodyForces_G[j].dot(V);
        scale += forces.bodyForces_G[j].norm() * V.norm();
      }
      for (size_t j = 0; j < c.getConstrainedMobilities().size(); ++j) {
        const double u = s.getU()[c.getConstrainedMobilities()[j]];
        power += forces.mobilityForces[j] * u;
        scale += std::abs(forces.mobilityForces[j] * u);
      }
      CHECK(std::abs(power) <= 1e-10 * std::max(1.0, scale));
    }
  }
}

TEST_CASE("a planar four-bar closed by a Ball: the redundant row is handled") {
  for (const Rotation& tilt : {Rotation(), Rotation::bodyFixedXYZ(Vec3(0.4, -0.3, 0.2))}) {
    FourBar bar = makeFourBar(tilt);
    State s = bar.system->makeState();
    setClosed(s, 1.0);
    s.updU() << 0.7, -0.2, 0.4;  // not on the velocity constraint: the loop still closes at a
    bar.system->realize(s, Stage::Acceleration);
    // The out-of-plane direction (tilt * z) is dependent: solve the KKT system
    // without the Ball row most aligned with it and compare udot (unique).
    Vector udot, lambda;
    Eigen::Index row = 0;
    (tilt.matrix().col(2)).cwiseAbs().maxCoeff(&row);
    solveKkt(*bar.system, s, udot, lambda, {static_cast<int>(row)});
    CHECK((s.getUDot() - udot).norm() <= 1e-9 * std::max(1.0, udot.norm()));
    Vector aerr;
    bar.system->getConstraints().calcAccelerationErrors(s, aerr);
    CHECK(aerr.lpNorm<Eigen::Infinity>() <= 1e-10 * std::max(1.0, udot.norm()));
    const Vector& multipliers = bar.system->getConstraints().getMultipliers(s);
    CHECK(multipliers.allFinite());
    CHECK(multipliers.norm() < 1e3);
    // Untilted, the out-of-plane row is exactly zero and its multiplier stays 0.
    if (tilt.matrix().isIdentity(0)) CHECK(multipliers[2] == 0);
  }
}

TEST_CASE("a wheel rolling down an incline has the textbook acceleration") {
  for (double slope : {0.0, 0.2, 0.5}) {
    CAPTURE(slope);
    RollingWheel w = makeRollingWheel(slope);
    State s = w.system->makeState();
    w.system->realize(s, Stage::Acceleration);
    const double a = s.getUDot()[0];
    CHECK(a == doctest::Approx(w.expectedAcceleration()).epsilon(1e-12));
    // Rolling: the spin rate follows the axle, omega = -v / R.
    CHECK(s.getUDot()[1] == doctest::Approx(-a / RollingWheel::kRadius).epsilon(1e-12));
    // The friction force along the incline, on the wheel at the contact point.
    const ConstraintForces& F = w.system->getConstraints().getForces(s, 0);
    const double friction = RollingWheel::wheelInertia() * a /
                            (RollingWheel::kRadius * RollingWheel::kRadius);
    CHECK(linear(F.bodyForces_G[1]).norm() == doctest::Approx(friction).epsilon(1e-10));
    CHECK(F.multipliers.size() == 1);
  }
}

TEST_CASE("constraint Jacobian and G M^-1 G^T are cached per q and realize allocates nothing") {
  FourBar bar = makeFourBar();
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.8);
  s.updU() << 1, 0, 0;
  system.projectU(s, 1e-12);
  system.realize(s, Stage::Acceleration);
  const ConstraintSet& cs = system.getConstraints();
  const long jacobians = cs.getJacobianEvaluationCount(s);
  const long factorizations = cs.getDynamicsEvaluationCount(s);
  // A new u reuses G and the factorization; a new q recomputes them once.
  s.updU()[0] += 0.1;
  system.realize(s, Stage::Acceleration);
  CHECK(cs.getJacobianEvaluationCount(s) == jacobians);
  CHECK(cs.getDynamicsEvaluationCount(s) == factorizations);
  s.updQ()[0] += 1e-3;
  system.realize(s, Stage::Acceleration);
  Vector aerr;
  cs.calcAccelerationErrors(s, aerr);
  CHECK(cs.getJacobianEvaluationCount(s) == jacobians + 1);
  CHECK(cs.getDynamicsEvaluationCount(s) == factorizations + 1);

  // Every kind at once: realizing allocates nothing once the State exists,
  // also when a lock is switched (the active equations change).
  const auto model = randomConstrainedSystem(5);
  const Constraint& lock = model->getConstraints().get(model->getConstraints().findIndex("lock"));
  State t = model->makeState();
  randomizeState(*model, t, 5);
  model->realize(t, Stage::Report);
  startCountingAllocations();
  for (int i = 0; i < 10; ++i) {
    t.updQ()[0] += 1e-3;
    t.setTime(t.getTime() + 1e-3);
    lock.setEnabled(t, i % 2 == 0);
    model->realize(t, Stage::Report);
  }
  CHECK(stopCountingAllocations() == 0);
}
