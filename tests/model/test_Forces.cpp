// Each force checked physically: analytic values, and for conservative ones
// the generalized force against finite differences of the potential energy.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;

namespace {

/// A body on a 6-dof CustomJoint (rotations X, Y, Z body-fixed, then translations
/// X, Y, Z), so that u = qdot and a generalized force is -dPE/dq. No gravity.
Model sixDof() {
  Model m("six_dof");
  m.setGravity(Vec3::Zero());
  m.addBody(std::make_unique<Body>("b", 2.0, Vec3(0.05, -0.1, 0.02), sinew::Inertia(0.3, 0.2, 0.25, 0.01, -0.02, 0.03)));
  const std::vector<std::string> names{"rx", "ry", "rz", "tx", "ty", "tz"};
  auto& j = m.addJoint(std::make_unique<CustomJoint>("j", "/ground", "/bodyset/b", names));
  for (int a = 0; a < 6; ++a) j.updSpatialTransform().updAxis(a).setCoordinateNames({names[a]});
  return m;
}

/// Q = M udot at u = 0 without gravity: the applied generalized forces.
sinew::Vector generalizedForces(const Model& m, const sinew::State& s) {
  const sinew::System& system = m.getSystem();
  system.realize(s, sinew::Stage::Acceleration);
  sinew::Vector Q(s.nu());
  system.getTree().calcMV(s, s.getUDot(), Q);
  return Q;
}

/// Checks Q = -dPE/dq by central differences at q.
void checkConservative(const Model& m, const sinew::Vector& q, double tolerance = 1e-6) {
  sinew::State s = m.getSystem().makeState();
  s.setQ(q);
  const sinew::Vector Q = generalizedForces(m, s);
  for (int i = 0; i < q.size(); ++i) {
    const double h = 1e-6;
    sinew::State plus = s, minus = s;
    plus.updQ()[i] += h;
    minus.updQ()[i] -= h;
    m.getSystem().realize(plus, sinew::Stage::Position);
    m.getSystem().realize(minus, sinew::Stage::Position);
    const double dPE = (m.getSystem().calcPotentialEnergy(plus) - m.getSystem().calcPotentialEnergy(minus)) / (2 * h);
    CAPTURE(i);
    CHECK(Q[i] == doctest::Approx(-dPE).epsilon(tolerance).scale(1.0));
  }
}

sinew::Vector someQ() {
  sinew::Vector q(6);
  q << 0.3, -0.4, 0.6, 0.12, -0.2, 0.07;
  return q;
}

double energyDrift(const Model& m, const sinew::Vector& q, double t) {
  sinew::State s = m.getSystem().makeState();
  s.setQ(q);
  m.getSystem().realize(s, sinew::Stage::Velocity);
  const double e0 = m.getSystem().calcEnergy(s);
  sinew::RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(1e-10);
  integrator.initialize(s);
  const sinew::State& end = integrator.stepTo(t, t);
  m.getSystem().realize(end, sinew::Stage::Velocity);
  return std::abs(m.getSystem().calcEnergy(end) - e0) / std::abs(e0);
}

}  // namespace

TEST_CASE("PointToPointSpring: tension k (L - L0), conservative") {
  Model m = sixDof();
  m.addForce(std::make_unique<PointToPointSpring>("spring", "/ground", Vec3(0.3, 0.5, -0.2), "/bodyset/b",
                                                  Vec3(0.1, 0.0, 0.05), 40.0, 0.25));
  m.initSystem();
  checkConservative(m, someQ());
  sinew::Vector q = sinew::Vector::Zero(6);
  q[4] = -0.5;  // body straight below the anchor's y by 1.0 - ...: check the pull along the line
  sinew::State s = m.getSystem().makeState();
  s.setQ(q);
  const Vec3 p2(0.1, -0.5, 0.05), p1(0.3, 0.5, -0.2);
  const Vec3 d = p1 - p2;
  const Vec3 f = 40.0 * (d.norm() - 0.25) * d.normalized();
  const sinew::Vector Q = generalizedForces(m, s);
  CHECK(Q.tail<3>().isApprox(f, 1e-10));
  CHECK(energyDrift(m, someQ(), 1.0) < 1e-7);
}

TEST_CASE("BushingForce: -K p and -K theta for small offsets, conservative, damping dissipates") {
  const Vec3 rotK(3.0, 5.0, 7.0), transK(100.0, 200.0, 300.0);
  Model m = sixDof();
  m.addForce(std::make_unique<BushingForce>("bushing", "/ground", "/bodyset/b", rotK, transK, Vec3::Zero(), Vec3::Zero()));
  m.initSystem();
  checkConservative(m, someQ());
  // Pure translation: the force on the body is -K p.
  sinew::State s = m.getSystem().makeState();
  sinew::Vector q = sinew::Vector::Zero(6);
  q.tail<3>() << 0.01, -0.02, 0.03;
  s.setQ(q);
  CHECK(generalizedForces(m, s).tail<3>().isApprox(Vec3(-1.0, 4.0, -9.0), 1e-12));
  // One rotation about X: torque -K theta about X.
  q.setZero();
  q[0] = 0.2;
  s.setQ(q);
  CHECK(generalizedForces(m, s)[0] == doctest::Approx(-0.6).epsilon(1e-12));
  CHECK(energyDrift(m, someQ(), 1.0) < 1e-7);

  Model damped = sixDof();
  damped.addForce(std::make_unique<BushingForce>("bushing", "/ground", "/bodyset/b", rotK, transK,
                                                 Vec3(0.1, 0.1, 0.1), Vec3(2, 2, 2)));
  damped.initSystem();
  sinew::State d = damped.getSystem().makeState();
  d.setQ(someQ());
  damped.getSystem().realize(d, sinew::Stage::Velocity);
  const double e0 = damped.getSystem().calcEnergy(d);
  sinew::RungeKuttaMersonIntegrator integrator(damped.getSystem());
  integrator.setAccuracy(1e-8);
  integrator.initialize(d);
  const sinew::State& end = integrator.stepTo(1.0, 1.0);
  damped.getSystem().realize(end, sinew::Stage::Velocity);
  CHECK(damped.getSystem().calcEnergy(end) < 0.9 * e0);
}

TEST_CASE("BushingForce between two offset frames of two bodies is conservative") {
  Model m = sixDof();
  m.addBody(std::make_unique<Body>("c", 1.0, Vec3(0.0, 0.1, 0.0), sinew::Inertia(0.1, 0.1, 0.1)));
  auto& pin = m.addJoint(std::make_unique<PinJoint>("pin"));
  pin.connect("/bodyset/b", Vec3(0.2, 0, 0), Vec3(0.1, 0.2, 0), "/bodyset/c", Vec3::Zero(), Vec3::Zero());
  auto bushing = std::make_unique<BushingForce>("bushing", "f1", "f2", Vec3(1, 2, 3), Vec3(10, 20, 30), Vec3::Zero(), Vec3::Zero());
  bushing->updProperty("frames").appendToList(std::make_unique<PhysicalOffsetFrame>("f1", "/bodyset/b", Vec3(0.1, 0.1, 0), Vec3(0.3, 0, 0.1)));
  bushing->updProperty("frames").appendToList(std::make_unique<PhysicalOffsetFrame>("f2", "/bodyset/c", Vec3(0, -0.1, 0.05), Vec3(0, -0.2, 0.4)));
  m.addForce(std::move(bushing));
  m.initSystem();
  sinew::Vector q(7);
  q << someQ(), 0.5;
  checkConservative(m, q);
}

TEST_CASE("CoordinateLimitForce: OpenSim's units (degrees) and ramp, conservative, damping") {
  Model m = testing::pendulum(1.0, 0.5, 0.01);
  m.setGravity(Vec3::Zero());
  // Upper limit 10 deg, 2 N m/deg; lower -20 deg, 4 N m/deg; transition 5 deg.
  m.addForce(std::make_unique<CoordinateLimitForce>("limit", "theta", 10, 2.0, -20, 4.0, 0.0, 5.0));
  sinew::State s = m.initSystem();
  const Coordinate& theta = m.getCoordinate("theta");
  const double IO = 0.01 + 0.25;
  const double deg = M_PI / 180;
  theta.setValue(s, 30 * deg);  // past the transition: -2 * (30 - 10)
  CHECK(theta.getAccelerationValue(s) * IO == doctest::Approx(-40.0).epsilon(1e-12));
  theta.setValue(s, -40 * deg);  // 4 * 20
  CHECK(theta.getAccelerationValue(s) * IO == doctest::Approx(80.0).epsilon(1e-12));
  theta.setValue(s, 0.0);
  CHECK(theta.getAccelerationValue(s) == 0.0);
  theta.setValue(s, 12.5 * deg);  // halfway in the transition: step 0.5
  CHECK(theta.getAccelerationValue(s) * IO == doctest::Approx(-2.0 * 0.5 * 2.5).epsilon(1e-12));
  for (double a : {12.0, 14.9, 16.0, 30.0, -21.0, -24.0, -30.0}) {
    sinew::Vector q(1);
    q << a * deg;
    CAPTURE(a);
    checkConservative(m, q, 1e-5);
  }
  // Damping applies only past the limits, scaled by the ramp.
  Model damped = testing::pendulum(1.0, 0.5, 0.01);
  damped.setGravity(Vec3::Zero());
  damped.addForce(std::make_unique<CoordinateLimitForce>("limit", "theta", 10, 2.0, -20, 4.0, 0.5, 5.0));
  sinew::State d = damped.initSystem();
  damped.getCoordinate("theta").setValue(d, 0.0);
  damped.getCoordinate("theta").setSpeedValue(d, 1.0);
  CHECK(damped.getCoordinate("theta").getAccelerationValue(d) == 0.0);
  damped.getCoordinate("theta").setValue(d, 40 * deg);
  // -2 (30) elastic, -0.5 / deg * 1 rad/s = -0.5 * 180/pi damping.
  CHECK(damped.getCoordinate("theta").getAccelerationValue(d) * IO == doctest::Approx(-60.0 - 0.5 * 180 / M_PI).epsilon(1e-12));
}

TEST_CASE("PrescribedForce: global point, torque, ExternalForce from a data table") {
  Model m = testing::blockOnSlider(2.0);
  m.setGravity(Vec3::Zero());
  auto force = std::make_unique<PrescribedForce>("push", "/bodyset/block");
  force->setForceFunctions(std::make_unique<Constant>(0.0), std::make_unique<LinearFunction>(3.0, 1.0),
                           std::make_unique<Constant>(0.0));
  m.addForce(std::move(force));
  sinew::State s = m.initSystem();
  s.setTime(2.0);  // f_y = 3 t + 1 = 7 along the slider (ground y)
  CHECK(m.getCoordinate("height").getAccelerationValue(s) == doctest::Approx(3.5).epsilon(1e-12));

  // A torque about z on a pendulum, expressed in ground.
  Model p = testing::pendulum(1.0, 0.5, 0.01);
  p.setGravity(Vec3::Zero());
  auto torque = std::make_unique<PrescribedForce>("twist", "/bodyset/bob");
  torque->setTorqueFunctions(std::make_unique<Constant>(0.0), std::make_unique<Constant>(0.0), std::make_unique<Sine>(2.0, 1.0));
  p.addForce(std::move(torque));
  sinew::State ps = p.initSystem();
  ps.setTime(0.5);
  CHECK(p.getCoordinate("theta").getAccelerationValue(ps) * 0.26 == doctest::Approx(2.0 * std::sin(0.5)).epsilon(1e-12));

  // ExternalForce: a force along ground x at a global point 0.5 below the pin... the
  // pendulum bob is 0.5 below the pin, so a point at (0, -1, 0) gives arm 1.
  Model e = testing::pendulum(1.0, 0.5, 0.01);
  e.setGravity(Vec3::Zero());
  auto grf = std::make_unique<ExternalForce>("grf");
  grf->setAppliedToBody("bob");
  grf->setForceIdentifier("force_v");
  grf->setPointIdentifier("force_p");
  DataTable data;
  data.labels = {"force_vx", "force_vy", "force_vz", "force_px", "force_py", "force_pz"};
  for (int r = 0; r <= 10; ++r) {
    const double t = 0.1 * r;
    data.times.push_back(t);
    for (double v : {2.0 * t, 0.0, 0.0, 0.0, -1.0, 0.0}) data.values.push_back(v);
  }
  grf->setData(data);
  e.addForce(std::move(grf));
  sinew::State es = e.initSystem();
  es.setTime(0.55);
  // Torque about z of (1.1, 0, 0) at (0, -1, 0): (0,-1,0) x (1.1,0,0) = (0, 0, 1.1).
  CHECK(e.getCoordinate("theta").getAccelerationValue(es) * 0.26 == doctest::Approx(1.1).epsilon(1e-9));
  ExternalForce bad("bad");
  CHECK_THROWS_WITH(bad.setData(DataTable{{0, 1}, {"a"}, {1.0}}), "ExternalForce 'bad': data has 1 values; expected 2 rows x 1 columns");
  Model missingColumn = testing::pendulum();
  auto nocol = std::make_unique<ExternalForce>("nocol");
  nocol->setAppliedToBody("bob");
  nocol->setForceIdentifier("f");
  nocol->setData(DataTable{{0, 1}, {"fx", "fy"}, {0, 0, 1, 1}});
  missingColumn.addForce(std::move(nocol));
  CHECK_THROWS_WITH(missingColumn.initSystem(), "ExternalForce 'nocol': property 'force_identifier' = f: the data has no column 'fz'");
}

TEST_CASE("Constraints: Weld, Point and ConstantDistance hold after assembly and integration") {
  Model m = testing::doublePendulum();
  m.addConstraint(std::make_unique<ConstantDistanceConstraint>("rod", "/ground", Vec3(1.2, -0.5, 0), "/bodyset/link2",
                                                               Vec3::Zero(), 0.6));
  sinew::State s = m.initSystem();
  const sinew::System& system = m.getSystem();
  auto distance = [&](const sinew::State& st) {
    system.realize(st, sinew::Stage::Position);
    return (system.getTree().findStationLocationInGround(st, m.getBodyIndex("link2"), Vec3::Zero()) -
            Vec3(1.2, -0.5, 0)).norm();
  };
  CHECK(distance(s) == doctest::Approx(0.6).epsilon(1e-9));
  sinew::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-8);
  integrator.initialize(s);
  CHECK(distance(integrator.stepTo(0.5, 0.5)) == doctest::Approx(0.6).epsilon(1e-6));

  Model point = testing::doublePendulum();
  point.addConstraint(std::make_unique<PointConstraint>("pt", "/ground", Vec3(0.9, -1.0, 0), "/bodyset/link2", Vec3::Zero()));
  sinew::State ps = point.initSystem();
  point.getSystem().realize(ps, sinew::Stage::Position);
  CHECK(point.getSystem().getTree().findStationLocationInGround(ps, point.getBodyIndex("link2"), Vec3::Zero())
            .isApprox(Vec3(0.9, -1.0, 0), 1e-8));

  Model weld = testing::doublePendulum();
  // link2's origin sits 0.8 below the elbow, which is link1's origin.
  weld.addConstraint(std::make_unique<WeldConstraint>("w", "/bodyset/link1", sinew::Transform(Vec3(0, -0.8, 0)),
                                                      "/bodyset/link2", sinew::Transform()));
  weld.updCoordinate("q1").setDefaultValue(0.3);
  sinew::State ws = weld.initSystem();
  CHECK(std::abs(weld.getCoordinate("q2").getValue(ws)) < 1e-8);  // link2's frame on link1's
  CHECK(std::abs(weld.getCoordinate("q2").getAccelerationValue(ws)) < 1e-8);

  // A disabled constraint (isEnforced false) does nothing.
  Model off = testing::doublePendulum();
  auto w = std::make_unique<WeldConstraint>("w", "/bodyset/link1", "/bodyset/link2");
  w->setIsEnforced(false);
  off.addConstraint(std::move(w));
  off.updCoordinate("q2").setDefaultValue(0.4);
  sinew::State os = off.initSystem();
  CHECK(off.getCoordinate("q2").getValue(os) == 0.4);
}

TEST_CASE("CoordinateCouplerConstraint: q_dep = scale f(q_indep)") {
  Model m = testing::doublePendulum();
  m.addConstraint(std::make_unique<CoordinateCouplerConstraint>("couple", std::vector<std::string>{"q1"}, "q2",
                                                                std::make_unique<LinearFunction>(2.0, 0.1), 0.5));
  m.updCoordinate("q1").setDefaultValue(0.4);
  sinew::State s = m.initSystem();
  const double q1 = m.getCoordinate("q1").getValue(s);
  CHECK(m.getCoordinate("q2").getValue(s) == doctest::Approx(0.5 * (2.0 * q1 + 0.1)).epsilon(1e-9));
  sinew::RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(1e-8);
  integrator.initialize(s);
  const sinew::State& later = integrator.stepTo(0.7, 0.7);
  const double q1l = m.getCoordinate("q1").getValue(later);
  CHECK(m.getCoordinate("q2").getValue(later) == doctest::Approx(0.5 * (2.0 * q1l + 0.1)).epsilon(1e-6));
  CHECK(std::abs(q1l - q1) > 0.01);

  // setValue enforces the constraints by default (OpenSim): q2 follows, q1 stays.
  m.getCoordinate("q1").setValue(s, -0.2);
  CHECK(m.getCoordinate("q1").getValue(s) == doctest::Approx(-0.2).epsilon(1e-12));
  CHECK(m.getCoordinate("q2").getValue(s) == doctest::Approx(0.5 * (2.0 * -0.2 + 0.1)).epsilon(1e-9));
  CHECK_FALSE(m.getCoordinate("q1").getLocked(s));
  m.getCoordinate("q1").setValue(s, 0.6, false);
  CHECK(m.getCoordinate("q2").getValue(s) == doctest::Approx(0.5 * (2.0 * -0.2 + 0.1)).epsilon(1e-9));
}
