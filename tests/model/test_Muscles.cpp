// Muscles in the modeling layer: equilibrium, the path's tension as generalized
// forces (J^T F = r T), power balance over a simulation, activation dynamics,
// conditional and moving path points, and the error messages.
#include <doctest/doctest.h>

#include <cmath>

#include "ModelTestModels.h"
#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "model/Muscles.h"

namespace sinew::model {
using namespace sinew::model::testing;

namespace {

/// A block on a horizontal slider pulled by two Thelen muscles from anchors at
/// x = -0.35 and x = +0.35 (the guide's tug-of-war in one dimension). Gravity
/// along -y does no work on the slider.
Model slidingTugOfWar() {
  Model m("slidingTugOfWar");
  m.addBody(std::make_unique<Body>("block", 20.0, Vec3::Zero(), Inertia(0.1, 0.1, 0.1)));
  auto& slider = m.addJoint(std::make_unique<SliderJoint>("slide"));
  slider.connect("/ground", Vec3(0, 0.05, 0), Vec3::Zero(), "/bodyset/block", Vec3::Zero(), Vec3::Zero());
  slider.updCoordinate(0).setName("x");
  slider.updCoordinate(0).setRange(-0.2, 0.2);
  for (int side : {-1, 1}) {
    auto muscle = std::make_unique<Thelen2003Muscle>(side < 0 ? "left" : "right", 1000.0, 0.25, 0.1, 0.0);
    muscle->updGeometryPath().appendNewPathPoint("origin", "/ground", Vec3(0.35 * side, 0.05, 0.0));
    muscle->updGeometryPath().appendNewPathPoint("insertion", "/bodyset/block", Vec3(0.05 * side, 0.0, 0.0));
    m.addForce(std::move(muscle));
  }
  return m;
}

const Muscle& muscle(const Model& m, const char* name) {
  return static_cast<const Muscle&>(m.getForce(name));
}

}  // namespace

TEST_CASE("muscles: equilibrium balances tendon and fiber, and the state variables carry OpenSim's paths") {
  Model m = slidingTugOfWar();
  State s = m.initSystem();
  REQUIRE(s.nz() == 4);
  CHECK(s.getZName(0) == "/forceset/left/activation");
  CHECK(s.getZName(1) == "/forceset/left/fiber_length");
  CHECK(s.getZName(3) == "/forceset/right/fiber_length");
  const Muscle& left = muscle(m, "left");
  CHECK(left.getActivation(s) == 0.05);  // default_activation
  CHECK(left.getMinControl() == 0.01);
  for (double x : {-0.1, 0.0, 0.07}) {
    m.getCoordinate("x").setValue(s, x);
    left.setActivation(s, 0.3);
    equilibrateMuscles(m, s);
    const Thelen2003Result& r = left.getEvaluation(s);
    CHECK(std::abs(r.tendonForce - r.fiberForceAlongTendon) < 1e-6);
    CHECK(std::abs(left.getFiberVelocity(s)) < 1e-8);
    CHECK(left.getLength(s) == doctest::Approx(0.3 + x).epsilon(1e-12));  // anchor to insertion
    CHECK(left.getTendonLength(s) + left.getFiberLength(s) == doctest::Approx(left.getLength(s)));
  }
}

TEST_CASE("muscles: the lazily computed speed and reporting quantities follow every change of the State") {
  Model m = slidingTugOfWar();
  State s = m.initSystem();
  const Muscle& left = muscle(m, "left");
  const Coordinate& x = m.getCoordinate("x");
  x.setValue(s, 0.03);
  left.setActivation(s, 0.3);
  equilibrateMuscles(m, s);
  for (double speed : {0.3, -0.2}) {
    CAPTURE(speed);
    x.setSpeedValue(s, speed);
    // The left path runs from x = -0.35 to the block: dL/dt = dx/dt.
    CHECK(left.getLengtheningSpeed(s) == doctest::Approx(speed).epsilon(1e-12));
    const Thelen2003Result& r = left.getEvaluation(s);
    CHECK(r.tendonVelocity + r.fiberVelocityAlongTendon == doctest::Approx(speed).epsilon(1e-12));
    CHECK(r.activation == 0.3);
  }
  // z changes without leaving Velocity: the result is recomputed, the speed kept.
  const double tendonForce = left.getTendonForce(s);
  left.setActivation(s, 0.6);
  CHECK(left.getEvaluation(s).activation == 0.6);
  CHECK(left.getTendonForce(s) == tendonForce);  // the tendon force depends on lengths only
  CHECK(left.getFiberVelocity(s) != 0);          // out of equilibrium at the new activation
  CHECK(left.getLengtheningSpeed(s) == doctest::Approx(-0.2).epsilon(1e-12));
}

TEST_CASE("muscles: the tension acts as generalized forces r T, with r = -dL/dq") {
  Model m = slidingTugOfWar();
  m.setGravity(Vec3::Zero());
  State s = m.initSystem();
  m.getCoordinate("x").setValue(s, 0.04);
  m.getCoordinate("x").setSpeedValue(s, 0.3);
  equilibrateMuscles(m, s);
  const System& system = m.getSystem();
  system.realize(s, Stage::Dynamics);
  const Coordinate& x = m.getCoordinate("x");
  // Generalized force on x from every muscle: sum r_i T_i, r about a slider = -dL/dx.
  double expected = 0;
  for (const char* name : {"left", "right"}) {
    const Muscle& mu = muscle(m, name);
    const double r = mu.computeMomentArm(s, x);
    CHECK(r == doctest::Approx(std::string(name) == "left" ? -1.0 : 1.0).epsilon(1e-12));
    expected += r * mu.getTendonForce(s);
  }
  // What the tree sees: J^T of the applied body forces, through udot = F / m.
  system.realize(s, Stage::Acceleration);
  CHECK(s.getUDot()[x.getUIndex()] == doctest::Approx(expected / 20.0).epsilon(1e-12));
}

TEST_CASE("muscles: the work the muscles do is the change of kinetic energy") {
  Model m = slidingTugOfWar();
  State s = m.initSystem();
  muscle(m, "left").setControl(s, 1.0);
  muscle(m, "right").setControl(s, 0.2);
  equilibrateMuscles(m, s);
  const System& system = m.getSystem();
  // Fixed small steps; integrate the muscles' power with Simpson's rule on the steps.
  RungeKutta4Integrator integrator(system, 1e-4);
  Manager manager(system, integrator);
  const State final = manager.integrate(s, 0.5);
  const Trajectory& trajectory = manager.getTrajectory();
  State probe = s;
  auto powerAt = [&](int k) {
    probe.setTime(trajectory.time[k]);
    probe.setQ(trajectory.getQ(k));
    probe.setU(trajectory.getU(k));
    probe.setZ(trajectory.getZ(k));
    return muscle(m, "left").getPower(probe) + muscle(m, "right").getPower(probe);
  };
  double work = 0;
  for (int k = 0; k + 2 < trajectory.size(); k += 2) {
    const double h = trajectory.time[k + 2] - trajectory.time[k];
    work += h / 6 * (powerAt(k) + 4 * powerAt(k + 1) + powerAt(k + 2));
  }
  REQUIRE(trajectory.size() % 2 == 1);
  const double deltaKinetic = system.calcKineticEnergy(final) - system.calcKineticEnergy(s);
  CHECK(std::abs(deltaKinetic) > 1e-3);  // the block moved
  CHECK(work == doctest::Approx(deltaKinetic).epsilon(1e-6));
}

TEST_CASE("muscles: activation follows the excitation with Thelen's time constants") {
  Model m = slidingTugOfWar();
  State s = m.initSystem();
  const Muscle& left = muscle(m, "left");
  left.setControl(s, 1.0);
  m.getSystem().realize(s, Stage::Acceleration);
  // da/dt = (u - a) / (tau_a (0.5 + 1.5 a)) with tau_a = 0.015 (Thelen2003Muscle's default).
  const double a = left.getActivation(s);
  CHECK(left.getActivationRate(s) == doctest::Approx((1.0 - a) / (0.015 * (0.5 + 1.5 * a))));
  CHECK(s.getZDot()[0] == doctest::Approx(left.getActivationRate(s)));
  CHECK(s.getZDot()[1] == doctest::Approx(left.getFiberVelocity(s)).epsilon(1e-14));
  // The System takes each muscle's derivatives from its Dynamics pass; the
  // elements' own calcZDot gives the same.
  const System& system = m.getSystem();
  Vector zdot = Vector::Zero(s.nz());
  for (int i = 0; i < system.getNumForces(); ++i)
    system.getForce(i).calcZDot(system.getTree(), s, zdot);
  CHECK(zdot == s.getZDot());
  // Excitations are clamped to [min_control, max_control] = [0.01, 1].
  left.setControl(s, 3.0);
  CHECK(left.getExcitation(s) == 1.0);
  left.setControl(s, -1.0);
  CHECK(left.getExcitation(s) == 0.01);
  // Integrated, activation reaches the excitation.
  left.setControl(s, 0.6);
  RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(1e-8);
  Manager manager(m.getSystem(), integrator);
  const State final = manager.integrate(s, 1.0);
  CHECK(left.getActivation(final) == doctest::Approx(0.6).epsilon(1e-6));
}

TEST_CASE("muscles: conditional and moving path points give moment arms equal to -dL/dq") {
  Model m = pendulum(2.0, 0.7, 0.05);
  auto biceps = std::make_unique<Thelen2003Muscle>("flexor", 500.0, 0.1, 0.2, 0.1);
  GeometryPath& path = biceps->updGeometryPath();
  path.appendNewPathPoint("origin", "/ground", Vec3(0.05, 0.3, 0));
  path.appendPathPoint(std::make_unique<ConditionalPathPoint>("via", "/bodyset/bob", Vec3(0.06, 0.5, 0),
                                                              "theta", -0.5, 0.8));
  auto moving = std::make_unique<MovingPathPoint>("insertion", "/bodyset/bob");
  auto xOf = std::make_unique<LinearFunction>();
  xOf->setCoefficients(0.02, 0.04);  // x = 0.04 + 0.02 theta
  moving->setLocationFunction(0, "theta", std::move(xOf));
  auto yOf = std::make_unique<Constant>(0.3);
  moving->setLocationFunction(1, "theta", std::move(yOf));
  path.appendPathPoint(std::move(moving));
  m.addForce(std::move(biceps));
  State s = m.initSystem();
  const Muscle& flexor = muscle(m, "flexor");
  const Coordinate& theta = m.getCoordinate("theta");
  for (double angle : {-0.9, -0.3, 0.2, 0.7, 1.2}) {  // the via point is active inside [-0.5, 0.8]
    CAPTURE(angle);
    theta.setValue(s, angle);
    const double h = 1e-6;
    State probe = s;
    theta.setValue(probe, angle + h);
    const double plus = flexor.getLength(probe);
    theta.setValue(probe, angle - h);
    const double minus = flexor.getLength(probe);
    CHECK(flexor.computeMomentArm(s, theta) == doctest::Approx(-(plus - minus) / (2 * h)).epsilon(1e-6));
  }
}

TEST_CASE("muscles: bad muscles are refused naming the muscle and the property") {
  SUBCASE("a path of one point") {
    Model m = slidingTugOfWar();
    auto lone = std::make_unique<Thelen2003Muscle>("lone", 100.0, 0.1, 0.1, 0.0);
    lone->updGeometryPath().appendNewPathPoint("only", "/ground", Vec3::Zero());
    m.addForce(std::move(lone));
    CHECK_THROWS_WITH_AS(m.initSystem(), doctest::Contains("'lone'"), std::invalid_argument);
  }
  SUBCASE("an unknown frame") {
    Model m = slidingTugOfWar();
    auto lost = std::make_unique<Thelen2003Muscle>("lost", 100.0, 0.1, 0.1, 0.0);
    lost->updGeometryPath().appendNewPathPoint("a", "/ground", Vec3::Zero());
    lost->updGeometryPath().appendNewPathPoint("b", "/bodyset/nowhere", Vec3::Zero());
    m.addForce(std::move(lost));
    CHECK_THROWS_WITH_AS(m.initSystem(), doctest::Contains("nowhere"), std::invalid_argument);
  }
  SUBCASE("a rigid tendon, not supported yet") {
    Model m = slidingTugOfWar();
    static_cast<Thelen2003Muscle&>(m.updForce(0)).updProperty("ignore_tendon_compliance").setBool(true);
    CHECK_THROWS_WITH_AS(m.initSystem(), doctest::Contains("ignore_tendon_compliance"), std::invalid_argument);
  }
  SUBCASE("a tendon strain that is not positive") {
    Model m = slidingTugOfWar();
    static_cast<Thelen2003Muscle&>(m.updForce(1)).setFmaxTendonStrain(-0.1);
    CHECK_THROWS_WITH_AS(m.initSystem(), doctest::Contains("FmaxTendonStrain"), std::invalid_argument);
  }
  SUBCASE("a short path equilibrates to a finite fiber length") {
    Model m = slidingTugOfWar();
    State s = m.initSystem();
    m.getCoordinate("x").setValue(s, 0.2);  // the right muscle's path is shorter than its tendon
    equilibrateMuscles(m, s);
    CHECK(std::isfinite(muscle(m, "left").getFiberLength(s)));
    CHECK(muscle(m, "right").getFiberLength(s) >= 0);  // a slack tendon: the fiber at its lower bound
    CHECK(std::isfinite(muscle(m, "right").getTendonForce(s)));
  }
}

}  // namespace sinew::model
