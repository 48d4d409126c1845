// Constrained simulations: the four-bar keeps its energy and its loop closed
// for 10 s (RK4 plus projection, and RK-Merson with its own projection); the
// guide's 2.20 block moves only along its line; a rolling wheel never slips;
// prescribed and coupled coordinates follow their functions; locks and clamps
// switched at run time.
#include <doctest/doctest.h>

#include "engine/integrators/FixedStepIntegrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/engine/constraints/ConstraintTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

// One RK4 step followed by projection onto the constraints.
void stepAndProject(const System& system, FixedStepIntegrator& rk4, State& s, double h,
                    double tolerance) {
  rk4.step(s, h);
  const ProjectionResult rq = system.projectQ(s, tolerance);
  REQUIRE(rq.converged);
  const ProjectionResult ru = system.projectU(s, tolerance);
  REQUIRE(ru.converged);
}

double maxAbsPositionError(const System& system, const State& s) {
  system.realize(s, Stage::Position);
  Vector perr;
  system.getConstraints().calcPositionErrors(s, perr);
  return perr.size() ? perr.lpNorm<Eigen::Infinity>() : 0.0;
}

double maxAbsVelocityError(const System& system, const State& s) {
  system.realize(s, Stage::Velocity);
  Vector verr;
  system.getConstraints().calcVelocityErrors(s, verr);
  return verr.size() ? verr.lpNorm<Eigen::Infinity>() : 0.0;
}

// A constant force on one body's station (the guide's tug-of-war pull).
class ConstantPull final : public ForceElement {
 public:
  ConstantPull(BodyIndex body, const Vec3& force) : ForceElement("pull"), body_(body), f_(force) {}
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& out) const override {
    tree.addInStationForce(s, body_, Vec3::Zero(), f_, out.bodyForces_G);
  }

 private:
  BodyIndex body_;
  Vec3 f_;
};

}  // namespace

TEST_CASE("a four-bar closed by a Ball keeps its energy and its loop for 10 s with RK4") {
  FourBar bar = makeFourBar(Rotation::bodyFixedXYZ(Vec3(0.2, -0.1, 0.3)));
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.6);
  s.updU() << 2.0, 0, 0;
  system.assemble(s, 1e-12);
  system.realize(s, Stage::Velocity);
  const double e0 = system.calcEnergy(s);
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  const double tolerance = 1e-8;
  double worstEnergy = 0, worstPosition = 0, worstVelocity = 0, crankTravel = 0;
  for (int step = 0; step < 10000; ++step) {
    const double before = s.getQ()[0];
    stepAndProject(system, rk4, s, 1e-3, tolerance);
    crankTravel += std::abs(s.getQ()[0] - before);
    system.realize(s, Stage::Velocity);
    worstEnergy = std::max(worstEnergy, std::abs(system.calcEnergy(s) - e0));
    worstPosition = std::max(worstPosition, maxAbsPositionError(system, s));
    worstVelocity = std::max(worstVelocity, maxAbsVelocityError(system, s));
  }
  CHECK(s.getTime() == doctest::Approx(10.0).epsilon(1e-12));
  CHECK(crankTravel > 5.0);  // it really moves
  CHECK(worstPosition <= tolerance);
  CHECK(worstVelocity <= tolerance);
  CHECK(worstEnergy <= 1e-6 * std::abs(e0));
  MESSAGE("four-bar RK4 h=1e-3 10 s: |dE|max = ", worstEnergy, " (E0 = ", e0,
          "), max |perr| = ", worstPosition, ", max |verr| = ", worstVelocity);
}

TEST_CASE("a four-bar closed by a Ball keeps its energy and its loop with RK-Merson") {
  FourBar bar = makeFourBar();
  const System& system = *bar.system;
  State s = system.makeState();
  setClosed(s, 0.6);
  s.updU() << 2.0, 0, 0;
  system.assemble(s, 1e-12);
  system.realize(s, Stage::Velocity);
  const double e0 = system.calcEnergy(s);
  RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-6);
  integrator.initialize(s);
  const double tolerance = integrator.getConstraintTolerance();
  double worstEnergy = 0, worstPosition = 0;  // RMS, as the tolerance
  for (int k = 1; k <= 100; ++k) {
    const State& r = integrator.stepTo(0.1 * k, 10.0);
    system.realize(r, Stage::Velocity);
    worstEnergy = std::max(worstEnergy, std::abs(system.calcEnergy(r) - e0));
    Vector perr;
    system.getConstraints().calcPositionErrors(r, perr);
    worstPosition = std::max(worstPosition, std::sqrt(perr.squaredNorm() / perr.size()));
  }
  CHECK(integrator.getTime() == 10.0);
  CHECK(worstPosition <= tolerance);
  CHECK(worstEnergy <= 1e-4 * std::abs(e0));
  MESSAGE("four-bar RK-Merson 1e-6 10 s: |dE|max = ", worstEnergy, ", max RMS perr = ",
          worstPosition, ", steps ", integrator.getStatistics().stepsTaken,
          ", projection failures ", integrator.getStatistics().projectionFailures);
}

TEST_CASE("a block on a PointOnLine moves only along the line (guide 2.20)") {
  // The guide's block, its point (0, -0.05, 0) on the line through (1, 0, -1)
  // along (1, 0, -1) in ground; gravity -y and a pull along x.
  System system;
  const ModelSpec spec = freeBlock();
  const BodyIndex block = system.updTree().addBody(
      "block", kGround, Transform(), FreeMobilizer{}, Transform(), spec.bodies[0].massProperties);
  const Vec3 direction(1, 0, -1), pointOnLine(1, 0, -1), follower(0, -0.05, 0);
  system.addConstraint<PointOnLineConstraint>("line", kGround, direction, pointOnLine, block,
                                              follower);
  system.addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  system.addForce<ConstantPull>(block, Vec3(30, 0, 0));
  system.buildSystem();
  State s = system.makeState();
  s.updQ().tail<3>() = Vec3(0.8, 0.2, -0.9);  // off the line: assembled onto it
  s.updU() << 0.3, -0.2, 0.5, 0.4, 0.1, 0.2;
  system.assemble(s, 1e-12);
  system.realize(s, Stage::Position);
  const Vec3 start = system.getTree().findStationLocationInGround(s, block, follower);
  const Vec3 unit = direction.normalized();
  CHECK(((start - pointOnLine) - (start - pointOnLine).dot(unit) * unit).norm() <= 1e-12);
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  double worstOffLine = 0;
  for (int step = 0; step < 2000; ++step) {
    stepAndProject(system, rk4, s, 1e-3, 1e-9);
    system.realize(s, Stage::Position);
    const Vec3 p = system.getTree().findStationLocationInGround(s, block, follower);
    const Vec3 d = p - start;
    worstOffLine = std::max(worstOffLine, (d - d.dot(unit) * unit).norm());
  }
  system.realize(s, Stage::Position);
  const Vec3 travel = system.getTree().findStationLocationInGround(s, block, follower) - start;
  CHECK(worstOffLine <= 1e-8);
  CHECK(travel.norm() > 0.1);
  CHECK(travel.normalized().cross(unit).norm() <= 1e-7);
}

TEST_CASE("a wheel rolling down an incline never slips and follows x = a t^2 / 2") {
  RollingWheel w = makeRollingWheel(0.3);
  const System& system = *w.system;
  State s = system.makeState();
  system.realize(s, Stage::Velocity);
  const double e0 = system.calcEnergy(s);
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  double worstSlip = 0;
  for (int step = 0; step < 2000; ++step) {
    stepAndProject(system, rk4, s, 1e-3, 1e-10);
    worstSlip = std::max(worstSlip, maxAbsVelocityError(system, s));
  }
  const double t = s.getTime();
  CHECK(worstSlip <= 1e-10);
  CHECK(s.getQ()[0] == doctest::Approx(0.5 * w.expectedAcceleration() * t * t).epsilon(1e-9));
  CHECK(s.getU()[1] == doctest::Approx(-s.getU()[0] / RollingWheel::kRadius).epsilon(1e-9));
  system.realize(s, Stage::Velocity);
  CHECK(system.calcEnergy(s) == doctest::Approx(e0).epsilon(1e-9));  // rolling does no work
}

TEST_CASE("a prescribed coordinate tracks f(t)") {
  // A double pendulum whose first joint is driven by q1 = 0.4 sin(2 t) + 0.1.
  auto spec = rodChain(2);
  System system;
  for (const BodySpec& b : spec.bodies)
    system.updTree().addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM,
                             b.massProperties);
  auto f = std::make_shared<Sine>(0.4, 2.0, 0.0, 0.1);
  system.addConstraint<PrescribedMotionConstraint>("drive", f, BodyIndex(1), 0);
  system.addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  system.buildSystem();
  State s = system.makeState();
  system.assemble(s, 1e-12);
  CHECK(s.getQ()[0] == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(s.getU()[0] == doctest::Approx(0.8).epsilon(1e-12));
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  for (int step = 0; step < 1500; ++step) {
    stepAndProject(system, rk4, s, 1e-3, 1e-10);
    const double t = s.getTime();
    REQUIRE(std::abs(s.getQ()[0] - (0.4 * std::sin(2 * t) + 0.1)) <= 1e-10);
    REQUIRE(std::abs(s.getU()[0] - 0.8 * std::cos(2 * t)) <= 1e-10);
  }
  system.realize(s, Stage::Acceleration);
  CHECK(s.getUDot()[0] == doctest::Approx(-1.6 * std::sin(2 * s.getTime())).epsilon(1e-10));
  CHECK(std::abs(s.getQ()[1]) > 1e-3);  // the free joint swings
}

TEST_CASE("a coupled coordinate follows its function") {
  // q2 = f(q1) = 0.5 q1 + 0.3 q1^2 on a double pendulum.
  auto spec = rodChain(2);
  System system;
  for (const BodySpec& b : spec.bodies)
    system.updTree().addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM,
                             b.massProperties);
  system.addConstraint<CoordinateCouplerConstraint>(
      "knee", std::make_shared<PolynomialFunction>(std::vector<double>{0.3, 0.5, 0.0}),
      std::vector<CoordinateId>{{BodyIndex(1), 0}}, CoordinateId{BodyIndex(2), 0});
  system.addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  system.buildSystem();
  State s = system.makeState();
  s.updQ() << 0.8, 0.0;
  system.assemble(s, 1e-12);
  auto f = [](double x) { return 0.5 * x + 0.3 * x * x; };
  CHECK(s.getQ()[1] == doctest::Approx(f(s.getQ()[0])).epsilon(1e-12));
  system.realize(s, Stage::Velocity);
  const double e0 = system.calcEnergy(s);
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  double qmin = 1;
  for (int step = 0; step < 3000; ++step) {
    stepAndProject(system, rk4, s, 1e-3, 1e-10);
    REQUIRE(std::abs(s.getQ()[1] - f(s.getQ()[0])) <= 1e-10);
    qmin = std::min(qmin, s.getQ()[0]);
  }
  CHECK(qmin < 0);  // swung through
  system.realize(s, Stage::Velocity);
  CHECK(system.calcEnergy(s) == doctest::Approx(e0).epsilon(1e-6));
}

TEST_CASE("a constant-speed constraint holds u against gravity") {
  System system;
  const BodyIndex arm = system.updTree().addBody("arm", kGround, Transform(), PinMobilizer{},
                                                 Transform(), unitRod());
  system.addConstraint<ConstantSpeedConstraint>("motor", arm, 0, 1.5);
  system.addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  system.buildSystem();
  State s = system.makeState();
  system.assemble(s, 1e-12);
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  rk4.integrateTo(s, 1.0, 1e-3);
  CHECK(s.getU()[0] == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(s.getQ()[0] == doctest::Approx(1.5).epsilon(1e-10));
  system.realize(s, Stage::Acceleration);
  // The motor torque balances gravity's: m g (L/2) sin(q) about the pin.
  const double torque = system.getConstraints().getForces(s, 0).mobilityForces[0];
  CHECK(torque == doctest::Approx(kStandardGravity * 0.5 * std::sin(1.5)).epsilon(1e-10));
}

TEST_CASE("locking a block's rotations holds them and unlocking releases them (guide 4.4.4.1)") {
  // OpenSim's FreeJoint: Euler angles then translations; lock coordinates 0-2.
  System system;
  const BodyIndex block = system.updTree().addBody(
      "block", kGround, Transform(), FreeEulerMobilizer{}, Transform(),
      boxBody(20, Vec3(0.1, 0.05, 0.2), Vec3::Zero()));
  std::vector<const CoordinateLock*> locks;
  for (int i = 0; i < 3; ++i)
    locks.push_back(&system.addConstraint<CoordinateLock>("rot" + std::to_string(i), block, i));
  // A pull off the mass center: it would twist the block.
  class OffsetPull final : public ForceElement {
   public:
    explicit OffsetPull(BodyIndex b) : ForceElement("offset pull"), b_(b) {}
    void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override {
      tree.addInStationForce(s, b_, Vec3(0.1, 0.05, 0.2), Vec3(5, 0, 3), f.bodyForces_G);
    }
   private:
    BodyIndex b_;
  };
  system.addForce<OffsetPull>(block);
  system.addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  system.buildSystem();
  State s = system.makeState();
  const ConstraintSet& cs = system.getConstraints();
  system.realize(s, Stage::Instance);
  CHECK(cs.getNumEquations(s) == 0);
  for (const CoordinateLock* lock : locks) {
    CHECK_FALSE(lock->isLocked(s));
    s.updQ()[0] = 0;  // the guide's setValue(si, 0)
    lock->lock(s);
    CHECK(lock->isLocked(s));
    CHECK(s.getStage() == Stage::Model);  // the equations changed
  }
  system.realize(s, Stage::Acceleration);
  CHECK(cs.getNumEquations(s) == 3);
  CHECK(s.getUDot().head<3>().norm() <= 1e-12);
  // Translation is free: the block falls and is pulled, with udot = F / m.
  CHECK(s.getUDot()[3] == doctest::Approx(5.0 / 20).epsilon(1e-12));
  CHECK(s.getUDot()[4] == doctest::Approx(-kStandardGravity).epsilon(1e-12));
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  for (int step = 0; step < 500; ++step) stepAndProject(system, rk4, s, 1e-3, 1e-10);
  CHECK(s.getQ().head<3>().norm() <= 1e-10);
  CHECK(s.getQ()[4] == doctest::Approx(-0.5 * kStandardGravity * 0.25).epsilon(1e-9));
  // Unlock at run time: the off-center pull now twists the block.
  for (const CoordinateLock* lock : locks) lock->unlock(s);
  for (int step = 0; step < 500; ++step) stepAndProject(system, rk4, s, 1e-3, 1e-10);
  CHECK(s.getQ().head<3>().norm() > 1e-2);
  CHECK(cs.getNumEquations(s) == 0);
  // Lock again at a given value: projection moves q there.
  locks[1]->lock(s, 0.25);
  CHECK(locks[1]->getLockedValue(s) == 0.25);
  REQUIRE(system.projectQ(s, 1e-12).converged);
  CHECK(s.getQ()[1] == doctest::Approx(0.25).epsilon(1e-12));
}

TEST_CASE("a clamped coordinate stays within its range") {
  System system;
  const BodyIndex arm = system.updTree().addBody("arm", kGround, Transform(), PinMobilizer{},
                                                 Transform(), unitRod());
  const auto& clamp = system.addConstraint<CoordinateClamp>("range", arm, 0, -0.2, 0.2);
  system.addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  system.buildSystem();
  State s = system.makeState();
  s.updU()[0] = 3.0;  // would swing far past 0.2 rad
  FixedStepIntegrator rk4(system, FixedStepMethod::RungeKutta4);
  double qmax = 0, qmin = 0;
  bool stoppedAtTop = false;
  for (int step = 0; step < 2000; ++step) {
    stepAndProject(system, rk4, s, 1e-3, 1e-10);
    qmax = std::max(qmax, s.getQ()[0]);
    qmin = std::min(qmin, s.getQ()[0]);
    if (s.getQ()[0] == 0.2 && s.getU()[0] == 0) stoppedAtTop = true;
  }
  CHECK(qmax == 0.2);
  CHECK(qmin >= -0.2);
  CHECK(stoppedAtTop);
  // Unclamped, it swings past.
  clamp.setClamped(s, false);
  CHECK_FALSE(clamp.isClamped(s));
  s.updQ()[0] = 0;
  s.updU()[0] = 3.0;
  for (int step = 0; step < 300; ++step) stepAndProject(system, rk4, s, 1e-3, 1e-10);
  CHECK(s.getQ()[0] > 0.5);
}
