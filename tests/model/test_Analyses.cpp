// The analyses (model/analyses/) against analytic motion, the recorded trajectory,
// finite differences and energy; OpenSim's table names and labels.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "model/ComponentRegistry.h"
#include "model/Manager.h"
#include "model/analyses/Actuation.h"
#include "model/analyses/BodyKinematics.h"
#include "model/analyses/ForceReporter.h"
#include "model/analyses/Kinematics.h"
#include "model/analyses/PointKinematics.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using sinew::State;
using sinew::Storage;
using sinew::Vec3;

namespace {

constexpr double kDeg = 180.0 / M_PI;

/// A cart on a slider along ground x carrying a pendulum (coordinates "x", "phi").
Model cartPendulum() {
  Model m("cart_pendulum");
  m.addBody(std::make_unique<Body>("cart", 1.5, Vec3::Zero(), sinew::Inertia(0.01, 0.01, 0.01)));
  m.addBody(std::make_unique<Body>("bob", 0.8, Vec3::Zero(), sinew::Inertia(0.02, 0.02, 0.02)));
  auto& slide = m.addJoint(std::make_unique<SliderJoint>("slide"));
  slide.connect("/ground", Vec3::Zero(), Vec3::Zero(), "/bodyset/cart", Vec3::Zero(), Vec3::Zero());
  slide.updCoordinate(0).setName("x");
  auto& pin = m.addJoint(std::make_unique<PinJoint>("hinge"));
  pin.connect("/bodyset/cart", Vec3::Zero(), Vec3::Zero(), "/bodyset/bob", Vec3(0, 0.6, 0), Vec3::Zero());
  pin.updCoordinate(0).setName("phi");
  pin.updCoordinate(0).setDefaultValue(0.7);
  slide.updCoordinate(0).setDefaultSpeedValue(0.4);
  return m;
}

/// A block of mass 2 (mass center `com` from its origin) on a FreeJoint to ground.
Model freeBlock(const Vec3& com, const Vec3& gravity) {
  Model m("free_block");
  m.setGravity(gravity);
  m.addBody(std::make_unique<Body>("block", 2.0, com, sinew::Inertia(0.1, 0.1, 0.1)));
  auto& free = m.addJoint(std::make_unique<FreeJoint>("free"));
  free.connect("/ground", Vec3::Zero(), Vec3::Zero(), "/bodyset/block", Vec3::Zero(), Vec3::Zero());
  return m;
}

template <class A>
A& add(Model& m, std::unique_ptr<A> a) {
  return m.addAnalysis(std::move(a));
}

/// Integrates with model::Manager (RK-Merson at `accuracy`, reporting every `interval`).
State run(const Model& m, const State& s0, double tf, double interval = 0, double accuracy = 1e-10) {
  Manager manager(m);
  manager.setIntegratorAccuracy(accuracy);
  manager.setReportInterval(interval);
  return manager.integrate(s0, tf);
}

double value(const Storage& t, int row, const std::string& label) {
  return t.getValue(row, t.requireColumn(label));
}

}  // namespace

TEST_CASE("Kinematics: q, u from the trajectory, udot against finite differences, degrees and radians") {
  Model m = cartPendulum();
  auto& degrees = add(m, std::make_unique<Kinematics>());
  auto& radians = add(m, std::make_unique<Kinematics>());
  radians.setName("KinematicsRad");
  radians.setInDegrees(false);
  const State s0 = m.initSystem();
  const double h = 1e-3;
  Manager manager(m);
  manager.setIntegratorAccuracy(1e-10);
  manager.setReportInterval(h);
  manager.integrate(s0, 0.5);
  const sinew::Trajectory& tr = manager.getTrajectory();

  const Storage& q = radians.getStorage("Coordinates");
  const Storage& u = radians.getStorage("Speeds");
  const Storage& udot = radians.getStorage("Accelerations");
  REQUIRE(q.getNumRows() == tr.size());
  CHECK(q.getColumnLabels() == std::vector<std::string>{"x", "phi"});
  CHECK(&radians.getStorage("q") == &q);
  const int x = m.getCoordinate("x").getQIndex(), phi = m.getCoordinate("phi").getQIndex();
  for (int k = 0; k < tr.size(); ++k) {
    CHECK(q.getTime(k) == tr.time[size_t(k)]);
    CHECK(value(q, k, "x") == doctest::Approx(tr.getQ(k)[x]).epsilon(1e-15));
    CHECK(value(q, k, "phi") == doctest::Approx(tr.getQ(k)[phi]).epsilon(1e-15));
    CHECK(value(u, k, "phi") == doctest::Approx(tr.getU(k)[m.getCoordinate("phi").getUIndex()]).epsilon(1e-15));
  }
  // Central differences at h and 2h, Richardson-extrapolated (error O(h^4)).
  for (int k = 2; k + 2 < tr.size(); ++k)
    for (const char* c : {"x", "phi"}) {
      const double fd1 = (value(u, k + 1, c) - value(u, k - 1, c)) / (2 * h);
      const double fd2 = (value(u, k + 2, c) - value(u, k - 2, c)) / (4 * h);
      CHECK(value(udot, k, c) == doctest::Approx((4 * fd1 - fd2) / 3).epsilon(1e-6).scale(1.0));
    }
  // Degrees: the rotational coordinate scaled, the translational one not; the header says so.
  for (const char* table : {"Coordinates", "Speeds", "Accelerations"}) {
    const Storage& d = degrees.getStorage(table);
    const Storage& r = radians.getStorage(table);
    CHECK(d.isInDegrees());
    CHECK_FALSE(r.isInDegrees());
    for (int k = 0; k < d.getNumRows(); k += 50) {
      CHECK(value(d, k, "phi") == doctest::Approx(kDeg * value(r, k, "phi")).epsilon(1e-14));
      CHECK(value(d, k, "x") == doctest::Approx(value(r, k, "x")).epsilon(1e-15));
    }
  }
  CHECK(degrees.getFileSuffix(0) == "q");
  CHECK(degrees.getFileSuffix(1) == "u");
  CHECK(degrees.getFileSuffix(2) == "dudt");
}

TEST_CASE("Kinematics: a coordinate subset, step_interval and the time window") {
  Model m = cartPendulum();
  auto& every2 = add(m, std::make_unique<Kinematics>());
  every2.setCoordinates({"phi"});
  every2.setStepInterval(2);
  auto& every3 = add(m, std::make_unique<Kinematics>());
  every3.setName("Every3");
  every3.setStepInterval(3);
  auto& window = add(m, std::make_unique<Kinematics>());
  window.setName("Window");
  window.setStartTime(0.25);
  window.setEndTime(0.65);
  auto& off = add(m, std::make_unique<Kinematics>());
  off.setName("Off");
  off.setOn(false);
  run(m, m.initSystem(), 1.0, 0.1, 1e-8);
  // Recorded states 0, 0.1, ..., 1.0: begin records 0, step k records k % n == 0, end the last.
  const auto times = [](const Analysis& a) { return a.getStorage(0).getTimes(); };
  auto near = [](std::vector<double> got, std::vector<double> expected) {
    REQUIRE(got.size() == expected.size());
    for (size_t i = 0; i < got.size(); ++i) CHECK(got[i] == doctest::Approx(expected[i]).epsilon(1e-12));
  };
  CHECK(every2.getStorage(0).getColumnLabels() == std::vector<std::string>{"phi"});
  near(times(every2), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  near(times(every3), {0, 0.3, 0.6, 0.9, 1.0});
  near(times(window), {0.3, 0.4, 0.5, 0.6});
  CHECK(off.getStorage(0).getNumRows() == 0);
  Kinematics unknown;
  unknown.setCoordinates({"nope"});
  Model other = cartPendulum();
  auto& u = add(other, std::make_unique<Kinematics>(unknown));
  CHECK_THROWS_WITH_AS(u.begin(other.initSystem()), doctest::Contains("nope"), std::invalid_argument);
}

TEST_CASE("BodyKinematics: a falling free block follows the parabola, mass center included") {
  const Vec3 g(0, -9.80665, 0), com(0.1, -0.05, 0.02), p0(0.3, 2.0, -0.1), v0(1.0, 2.0, 0.5);
  Model m = freeBlock(com, g);
  for (int i = 0; i < 3; ++i) {
    m.updCoordinate(3 + i).setDefaultValue(p0[i]);
    m.updCoordinate(3 + i).setDefaultSpeedValue(v0[i]);
  }
  auto& bk = add(m, std::make_unique<BodyKinematics>());
  run(m, m.initSystem(), 0.8, 0.05);
  const Storage& pos = bk.getStorage("Positions");
  const Storage& vel = bk.getStorage("Velocities");
  const Storage& acc = bk.getStorage("Accelerations");
  CHECK(pos.getColumnLabels() == std::vector<std::string>{"block_X", "block_Y", "block_Z", "block_Ox", "block_Oy",
                                                          "block_Oz", "center_of_mass_X", "center_of_mass_Y",
                                                          "center_of_mass_Z"});
  CHECK(bk.getFileSuffix(0) == "pos_global");
  CHECK(bk.getFileSuffix(1) == "vel_global");
  CHECK(bk.getFileSuffix(2) == "acc_global");
  REQUIRE(pos.getNumRows() == 17);
  const char* axes[3] = {"X", "Y", "Z"};
  for (int k = 0; k < pos.getNumRows(); ++k) {
    const double t = pos.getTime(k);
    for (int i = 0; i < 3; ++i) {
      const double p = p0[i] + com[i] + v0[i] * t + 0.5 * g[i] * t * t;
      for (const std::string body : {"block_", "center_of_mass_"}) {
        CHECK(value(pos, k, body + axes[i]) == doctest::Approx(p).epsilon(1e-9));
        CHECK(value(vel, k, body + axes[i]) == doctest::Approx(v0[i] + g[i] * t).epsilon(1e-9));
        CHECK(value(acc, k, body + axes[i]) == doctest::Approx(g[i]).epsilon(1e-9).scale(1.0));
      }
      CHECK(value(pos, k, std::string("block_O") + char('x' + i)) == doctest::Approx(0).scale(1.0));
    }
  }
}

TEST_CASE("BodyKinematics: a spinning body's orientation, angular velocity, local frame") {
  const double w = 2.0, vx = 0.5;
  Model m = freeBlock(Vec3::Zero(), Vec3::Zero());
  m.updCoordinate(2).setDefaultSpeedValue(w);   // angular velocity about ground z
  m.updCoordinate(3).setDefaultSpeedValue(vx);  // translation along ground x
  auto& global = add(m, std::make_unique<BodyKinematics>());
  auto& local = add(m, std::make_unique<BodyKinematics>());
  local.setName("Local");
  local.setExpressResultsInLocalFrame(true);
  local.setInDegrees(false);
  local.setBodies({"block"});
  run(m, m.initSystem(), 1.4, 0.1);
  const Storage& pos = global.getStorage("Positions");
  const Storage& vel = global.getStorage("Velocities");
  const Storage& lvel = local.getStorage("Velocities");
  CHECK(local.getFileSuffix(1) == "vel_bodyLocal");
  CHECK(local.getFileSuffix(2) == "acc_bodyLocal");
  CHECK(lvel.getNumColumns() == 6);  // no center of mass without 'all' or 'center_of_mass'
  for (int k = 0; k < pos.getNumRows(); ++k) {
    const double t = pos.getTime(k);
    CHECK(value(pos, k, "block_Oz") == doctest::Approx(kDeg * w * t).epsilon(1e-9));
    CHECK(value(pos, k, "block_Ox") == doctest::Approx(0).scale(1.0));
    CHECK(value(vel, k, "block_Oz") == doctest::Approx(kDeg * w).epsilon(1e-9));
    // In the body frame: the angular velocity is still along z; the velocity turns back.
    CHECK(value(lvel, k, "block_Oz") == doctest::Approx(w).epsilon(1e-9));
    CHECK(value(lvel, k, "block_X") == doctest::Approx(vx * std::cos(w * t)).epsilon(1e-9).scale(1.0));
    CHECK(value(lvel, k, "block_Y") == doctest::Approx(-vx * std::sin(w * t)).epsilon(1e-9).scale(1.0));
  }
}

TEST_CASE("PointKinematics: the pendulum's tip at l (sin q, -cos q), in ground and in another body") {
  const double l = 0.7;
  Model m = testing::pendulum(2.0, l, 0.05);
  m.updCoordinate("theta").setDefaultValue(0.9);
  auto& tip = add(m, std::make_unique<PointKinematics>());
  tip.setBodyName("bob");
  tip.setPointName("tip");
  auto& inBob = add(m, std::make_unique<PointKinematics>());
  inBob.setName("InBob");
  inBob.setBodyName("/bodyset/bob");
  inBob.setPoint(Vec3(0.1, 0.2, 0.3));
  inBob.setRelativeToBodyName("bob");
  auto& kin = add(m, std::make_unique<Kinematics>());
  kin.setInDegrees(false);
  run(m, m.initSystem(), 1.0, 0.02);
  const Storage& p = tip.getStorage("PointPosition");
  const Storage& v = tip.getStorage("PointVelocity");
  const Storage& a = tip.getStorage("PointAcceleration");
  CHECK(p.getColumnLabels() == std::vector<std::string>{"tip_X", "tip_Y", "tip_Z"});
  CHECK(tip.getFileSuffix(0) == "tip_pos");
  CHECK(tip.getFileSuffix(2) == "tip_acc");
  const Storage& q = kin.getStorage("q");
  const Storage& u = kin.getStorage("u");
  const Storage& udot = kin.getStorage("dudt");
  for (int k = 0; k < p.getNumRows(); ++k) {
    const double th = q.getValue(k, 0), w = u.getValue(k, 0), al = udot.getValue(k, 0);
    CHECK(value(p, k, "tip_X") == doctest::Approx(l * std::sin(th)).epsilon(1e-12));
    CHECK(value(p, k, "tip_Y") == doctest::Approx(-l * std::cos(th)).epsilon(1e-12));
    CHECK(value(v, k, "tip_X") == doctest::Approx(l * w * std::cos(th)).epsilon(1e-10).scale(1.0));
    CHECK(value(v, k, "tip_Y") == doctest::Approx(l * w * std::sin(th)).epsilon(1e-10).scale(1.0));
    CHECK(value(a, k, "tip_X") ==
          doctest::Approx(l * (al * std::cos(th) - w * w * std::sin(th))).epsilon(1e-10).scale(1.0));
    CHECK(value(a, k, "tip_Y") ==
          doctest::Approx(l * (al * std::sin(th) + w * w * std::cos(th))).epsilon(1e-10).scale(1.0));
    // A point of the bob measured in the bob: fixed; its ground velocity (re-expressed
    // in the bob, as OpenSim) has the magnitude |u| r, r its distance from the pin axis.
    const Storage& pb = inBob.getStorage(0);
    const Storage& vb = inBob.getStorage(1);
    CHECK(pb.getValue(k, 0) == doctest::Approx(0.1).epsilon(1e-12));
    CHECK(pb.getValue(k, 2) == doctest::Approx(0.3).epsilon(1e-12));
    const Vec3 vInBob(vb.getValue(k, 0), vb.getValue(k, 1), vb.getValue(k, 2));
    CHECK(vInBob.norm() == doctest::Approx(std::abs(w) * std::hypot(0.1, 0.2 - l)).epsilon(1e-10).scale(1.0));
  }
}

TEST_CASE("ForceReporter: a spring's k (L - L0) and a PrescribedForce's functions, OpenSim's labels") {
  const double k = 40.0, rest = 0.3;
  Model m = testing::blockOnSlider(2.0);
  m.updCoordinate("height").setDefaultValue(1.0);
  m.addForce(std::make_unique<PointToPointSpring>("spring", "/bodyset/block", Vec3::Zero(), "/ground",
                                                   Vec3(0, 2.0, 0), k, rest));
  auto push = std::make_unique<PrescribedForce>("prescribedForce", "/bodyset/block");
  push->setForceFunctions(std::make_unique<LinearFunction>(3.0, 1.0), std::make_unique<Sine>(2.0, 3.0),
                          std::make_unique<Constant>(0.0));
  push->setPointFunctions(std::make_unique<Constant>(0.0), std::make_unique<Constant>(0.01),
                          std::make_unique<LinearFunction>(0.5, 0.0));
  m.addForce(std::move(push));
  auto& reporter = add(m, std::make_unique<ForceReporter>());
  auto& kin = add(m, std::make_unique<Kinematics>());
  run(m, m.initSystem(), 0.6, 0.05);
  const Storage& f = reporter.getForceStorage();
  CHECK(f.getName() == "ModelForces");
  CHECK(reporter.getFileSuffix(0) == "forces");
  // Labels of the 4.5 tug-of-war run (refdata tugOfWar_acc1e-6_forces.sto) for the
  // PrescribedForce; OpenSim's PointToPointSpring::getRecordLabels for the spring.
  CHECK(f.getColumnLabels() ==
        std::vector<std::string>{"spring.block.force.X",      "spring.block.force.Y",      "spring.block.force.Z",
                                 "spring.block.point.X",      "spring.block.point.Y",      "spring.block.point.Z",
                                 "spring.ground.force.X",     "spring.ground.force.Y",     "spring.ground.force.Z",
                                 "spring.ground.point.X",     "spring.ground.point.Y",     "spring.ground.point.Z",
                                 "ground_prescribedForce_fx", "ground_prescribedForce_fy", "ground_prescribedForce_fz",
                                 "ground_prescribedForce_px", "ground_prescribedForce_py", "ground_prescribedForce_pz"});
  const Storage& q = kin.getStorage("q");
  REQUIRE(f.getNumRows() == q.getNumRows());
  for (int r = 0; r < f.getNumRows(); ++r) {
    const double t = f.getTime(r), height = value(q, r, "height");
    const double tension = k * ((2.0 - height) - rest);  // the block is below the anchor
    CHECK(value(f, r, "spring.block.force.Y") == doctest::Approx(tension).epsilon(1e-12));
    CHECK(value(f, r, "spring.ground.force.Y") == doctest::Approx(-tension).epsilon(1e-12));
    CHECK(value(f, r, "spring.block.point.Y") == doctest::Approx(height).epsilon(1e-12));
    CHECK(value(f, r, "spring.ground.point.Y") == doctest::Approx(2.0).epsilon(1e-15));
    CHECK(value(f, r, "ground_prescribedForce_fx") == doctest::Approx(3 * t + 1).epsilon(1e-14));
    CHECK(value(f, r, "ground_prescribedForce_fy") == doctest::Approx(2 * std::sin(3 * t)).epsilon(1e-14).scale(1.0));
    CHECK(value(f, r, "ground_prescribedForce_py") == doctest::Approx(0.01).epsilon(1e-14));
    CHECK(value(f, r, "ground_prescribedForce_pz") == doctest::Approx(0.5 * t).epsilon(1e-14).scale(1.0));
  }
}

TEST_CASE("ForceReporter: labels and values of the other forces and the actuators") {
  Model m = testing::pendulum(1.0, 0.5, 0.01);
  m.updCoordinate("theta").setDefaultValue(0.4);
  m.updCoordinate("theta").setDefaultSpeedValue(-0.3);
  auto spring = std::make_unique<SpringGeneralizedForce>("theta");
  spring->setName("rotSpring");
  spring->setStiffness(3.0);
  spring->setRestLength(0.1);
  spring->setViscosity(0.2);
  m.addForce(std::move(spring));
  m.addForce(std::make_unique<CoordinateLimitForce>("limit", "theta", 10.0, 2.0, -10.0, 2.0, 0.01, 5.0));
  m.addForce(std::make_unique<BushingForce>("bushing", "/ground", "/bodyset/bob", Vec3(1, 2, 3), Vec3(4, 5, 6),
                                            Vec3::Zero(), Vec3::Zero()));
  auto motor = std::make_unique<CoordinateActuator>("theta");
  motor->setName("motor");
  motor->setOptimalForce(5.0);
  m.addForce(std::move(motor));
  auto& reporter = add(m, std::make_unique<ForceReporter>());
  State s = m.initSystem();
  static_cast<const Actuator&>(m.getForce("motor")).setControl(s, 0.3);
  reporter.begin(s);
  const Storage& f = reporter.getForceStorage();
  CHECK(f.getColumnLabels() ==
        std::vector<std::string>{"rotSpring_Force", "limit", "PotentialEnergy",
                                 "bushing.ground.force.X", "bushing.ground.force.Y", "bushing.ground.force.Z",
                                 "bushing.ground.torque.X", "bushing.ground.torque.Y", "bushing.ground.torque.Z",
                                 "bushing.bob.force.X", "bushing.bob.force.Y", "bushing.bob.force.Z",
                                 "bushing.bob.torque.X", "bushing.bob.torque.Y", "bushing.bob.torque.Z", "motor"});
  REQUIRE(f.getNumRows() == 1);
  CHECK(value(f, 0, "rotSpring_Force") == doctest::Approx(-3.0 * (0.4 - 0.1) - 0.2 * -0.3).epsilon(1e-14));
  CHECK(value(f, 0, "motor") == doctest::Approx(1.5).epsilon(1e-14));
  // 0.4 rad is inside [-10, 10] deg? No: 22.9 deg, past the upper limit by 12.9 deg (> the
  // 5 deg transition): tau = -2 N m/deg * 12.9 deg - damping.
  const double past = 0.4 * kDeg - 10.0;
  CHECK(value(f, 0, "limit") == doctest::Approx(-2.0 * past - 0.01 * (-0.3 * kDeg)).epsilon(1e-12));
  CHECK(value(f, 0, "PotentialEnergy") > 0);
  // The bushing's two body forces balance: equal and opposite forces; the torques about
  // ground's origin sum to zero (the bob's origin is at the mass center).
  const Vec3 F1(value(f, 0, "bushing.ground.force.X"), value(f, 0, "bushing.ground.force.Y"),
                value(f, 0, "bushing.ground.force.Z"));
  const Vec3 F2(value(f, 0, "bushing.bob.force.X"), value(f, 0, "bushing.bob.force.Y"),
                value(f, 0, "bushing.bob.force.Z"));
  const Vec3 T1(value(f, 0, "bushing.ground.torque.X"), value(f, 0, "bushing.ground.torque.Y"),
                value(f, 0, "bushing.ground.torque.Z"));
  const Vec3 T2(value(f, 0, "bushing.bob.torque.X"), value(f, 0, "bushing.bob.torque.Y"),
                value(f, 0, "bushing.bob.torque.Z"));
  const Vec3 p_bob = m.getSystem().getTree().getBodyTransform(s, m.getBodyIndex("bob")).p();
  CHECK(F2.norm() > 0.1);
  CHECK((F1 + F2).norm() == doctest::Approx(0).scale(1.0));
  CHECK((T1 + T2 + p_bob.cross(F2)).norm() == doctest::Approx(0).scale(1.0));

  // Values need a current build; the errors name the force.
  std::vector<double> out;
  m.getForce("rotSpring").getRecordValues(s, out);
  CHECK(out.size() == 1);
  m.addBody(std::make_unique<Body>("extra", 1.0, Vec3::Zero(), sinew::Inertia(1, 1, 1)));
  CHECK_THROWS_WITH_AS(m.getForce("rotSpring").getRecordValues(s, out),
                       doctest::Contains("SpringGeneralizedForce 'rotSpring': getRecordValues: model 'pendulum' "
                                         "changed structurally after initSystem()"),
                       std::logic_error);
  SpringGeneralizedForce loose("theta");
  CHECK_THROWS_WITH_AS(loose.getRecordValues(s, out), doctest::Contains("not part of a built model"), std::logic_error);

  // ExternalForce: the force in ground (OpenSim's <body>_<name>_Fx ... labels).
  Model e = testing::pendulum();
  auto grf = std::make_unique<ExternalForce>("grf");
  grf->setAppliedToBody("bob");
  grf->setForceIdentifier("f");
  grf->setData(DataTable{{0, 1}, {"fx", "fy", "fz"}, {1, 2, 3, 3, 2, 1}});
  e.addForce(std::move(grf));
  auto& er = add(e, std::make_unique<ForceReporter>());
  State es = e.initSystem();
  es.setTime(0.25);
  er.begin(es);
  CHECK(er.getForceStorage().getColumnLabels() == std::vector<std::string>{"bob_grf_Fx", "bob_grf_Fy", "bob_grf_Fz"});
  CHECK(er.getForceStorage().getValue(0, 0) == doctest::Approx(1.5).epsilon(1e-14));
  CHECK(er.getForceStorage().getValue(0, 2) == doctest::Approx(2.5).epsilon(1e-14));

  ForceReporter constraints;
  constraints.setIncludeConstraintForces(true);
  Model other = testing::pendulum();
  auto& c = add(other, std::make_unique<ForceReporter>(constraints));
  CHECK_THROWS_WITH_AS(c.begin(other.initSystem()), doctest::Contains("not reported yet"), std::invalid_argument);
}

TEST_CASE("Actuation: power = force x speed, and its integral is the change of energy") {
  for (const std::string kind : {"CoordinateActuator", "PointActuator", "TorqueActuator"}) {
    CAPTURE(kind);
    Model m = testing::pendulum(2.0, 0.7, 0.05);
    m.updCoordinate("theta").setDefaultValue(0.5);
    std::unique_ptr<Actuator> actuator;
    if (kind == "CoordinateActuator") {
      actuator = std::make_unique<CoordinateActuator>("theta");
    } else if (kind == "PointActuator") {
      auto p = std::make_unique<PointActuator>("bob");
      p->setPoint(Vec3(0.05, 0.1, 0));
      p->setDirection(Vec3(1, 0.5, 0));
      p->setForceIsGlobal(true);
      actuator = std::move(p);
    } else {
      actuator = std::make_unique<TorqueActuator>("bob", "ground", Vec3(0, 0, 1));
    }
    actuator->setName("act");
    actuator->setOptimalForce(4.0);
    const Actuator& act = m.addForce(std::move(actuator));
    auto& actuation = add(m, std::make_unique<Actuation>());
    State s0 = m.initSystem();
    act.setControl(s0, 0.6);
    const double h = 1e-3;
    const State sf = run(m, s0, 1.0, h, 1e-11);
    const Storage& force = actuation.getStorage("ActuatorForces");
    const Storage& speed = actuation.getStorage("ActuatorSpeeds");
    const Storage& power = actuation.getStorage("ActuatorPowers");
    CHECK(force.getColumnLabels() == std::vector<std::string>{"act"});
    CHECK(actuation.getFileSuffix(2) == "power");
    double work = 0;
    for (int k = 0; k < power.getNumRows(); ++k) {
      CHECK(power.getValue(k, 0) == doctest::Approx(force.getValue(k, 0) * speed.getValue(k, 0)).epsilon(1e-14));
      if (k > 0) work += 0.5 * (power.getValue(k, 0) + power.getValue(k - 1, 0)) * (power.getTime(k) - power.getTime(k - 1));
    }
    CHECK(force.getValue(0, 0) == doctest::Approx(2.4).epsilon(1e-14));  // optimal_force x control
    const sinew::System& system = m.getSystem();
    system.realize(s0, sinew::Stage::Velocity);
    system.realize(sf, sinew::Stage::Velocity);
    const double dE = system.calcEnergy(sf) - system.calcEnergy(s0);
    CHECK(std::abs(dE) > 0.05);
    CHECK(work == doctest::Approx(dE).epsilon(1e-6));
  }
}

TEST_CASE("printResults: OpenSim's file names, refuses to overwrite, resamples, reads back") {
  Model m = cartPendulum();
  auto& kin = add(m, std::make_unique<Kinematics>());
  run(m, m.initSystem(), 0.5, 0, 1e-6);
  const auto dir = sinew::model::testing::freshDirectory("analyses", "print");
  kin.printResults("cart", dir);
  for (const char* suffix : {"q", "u", "dudt"})
    CHECK(std::filesystem::exists(dir / (std::string("cart_Kinematics_") + suffix + ".sto")));
  CHECK_THROWS_WITH_AS(kin.printResults("cart", dir), doctest::Contains("already exists"), std::runtime_error);
  CHECK_NOTHROW(kin.printResults("cart", dir, -1, ".sto", sinew::WriteMode::Overwrite));

  // Read back: every value exactly, the name and the inDegrees flag.
  const Storage back = Storage::read(dir / "cart_Kinematics_q.sto");
  const Storage& q = kin.getStorage("q");
  CHECK(back.getName() == "Coordinates");
  CHECK(back.isInDegrees());
  CHECK(back.getColumnLabels() == q.getColumnLabels());
  REQUIRE(back.getNumRows() == q.getNumRows());
  CHECK(back.getData() == q.getData());
  CHECK(back.getTimes() == q.getTimes());

  // Resampled at 0.05 s by linear interpolation, in a .mot file.
  kin.printResults("cart", dir, 0.05, "mot");
  const Storage resampled = Storage::read(dir / "cart_Kinematics_u.mot");
  const Storage& u = kin.getStorage("u");
  REQUIRE(resampled.getNumRows() == 11);
  for (int r = 0; r < resampled.getNumRows(); ++r) {
    CHECK(resampled.getTime(r) == doctest::Approx(0.05 * r).epsilon(1e-14));
    for (int c = 0; c < u.getNumColumns(); ++c)
      CHECK(resampled.getValue(r, c) == doctest::Approx(u.getValueAt(c, resampled.getTime(r))).epsilon(1e-14));
  }
  std::filesystem::remove_all(dir);
}

namespace {

// Guide 3.2, option B: an analysis written in the main program, reporting the model's
// mass center position.
class ComReporter final : public ComponentBase<ComReporter, Analysis> {
 public:
  ComReporter() : ComponentBase("ComReporter") {}
  const char* typeName() const override { return "ComReporter"; }

 protected:
  void setUp(const State&) override { addStorage("Positions", {"com_X", "com_Y", "com_Z"}, "pos"); }
  void record(const State& s) override {
    appendRow(0, s.getTime(), getSystem().getTree().calcSystemMassCenterLocationInGround(s));
  }
};

}  // namespace

TEST_CASE("A user-written analysis (guide 3.2) runs with the model and prints like the others") {
  Model m = testing::doublePendulum();
  m.updCoordinate("q1").setDefaultValue(0.6);
  auto& com = m.addAnalysis(std::make_unique<ComReporter>());
  auto& bodies = m.addAnalysis(std::make_unique<BodyKinematics>());
  run(m, m.initSystem(), 0.5, 0.05);
  const Storage& mine = com.getStorage("Positions");
  const Storage& theirs = bodies.getStorage("Positions");
  REQUIRE(mine.getNumRows() == theirs.getNumRows());
  for (int r = 0; r < mine.getNumRows(); ++r)
    for (const char* axis : {"X", "Y", "Z"})
      CHECK(value(mine, r, std::string("com_") + axis) ==
            doctest::Approx(value(theirs, r, std::string("center_of_mass_") + axis)).epsilon(1e-12).scale(1.0));
  const auto dir = sinew::model::testing::freshDirectory("analyses", "user");
  com.printResults("pendulum", dir);
  CHECK(std::filesystem::exists(dir / "pendulum_ComReporter_pos.sto"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("Analyses: owned by the Model, detached by copies and moves, clear errors") {
  Model m = testing::pendulum();
  CHECK(m.getNumAnalyses() == 0);
  auto& kin = m.addAnalysis(std::make_unique<Kinematics>());
  CHECK(&kin.getModel() == &m);
  CHECK(m.getNumAnalyses() == 1);
  CHECK(&m.getAnalysis(0) == &kin);
  Model copy = m;
  CHECK(copy.getNumAnalyses() == 1);
  CHECK(&copy.getAnalysis(0) != &kin);
  CHECK_FALSE(copy.getAnalysis(0).hasModel());
  CHECK(&copy.updAnalysis(0).getModel() == &copy);
  Model moved = std::move(copy);
  CHECK_FALSE(moved.getAnalysis(0).hasModel());
  CHECK(&moved.updAnalysis(0).getModel() == &moved);
  CHECK_THROWS_WITH_AS(m.getAnalysis(3), doctest::Contains("analysis index 3 out of range"), std::out_of_range);

  Kinematics loose;
  CHECK_THROWS_WITH_AS(loose.getModel(), "Kinematics 'Kinematics': attached to no model; add it with "
                                         "Model::addAnalysis() or call setModel()",
                       std::logic_error);
  kin.setStepInterval(0);
  CHECK_THROWS_WITH_AS(kin.begin(m.initSystem()), doctest::Contains("step_interval"), std::invalid_argument);
  kin.setStepInterval(1);
  CHECK_THROWS_WITH_AS(kin.getStorage("Speeds"), doctest::Contains("no storage named 'Speeds'"),
                       std::invalid_argument);

  // The registry makes them by OpenSim's tag, as setup files name them.
  const ComponentRegistry registry = ComponentRegistry::standard();
  for (const char* type : {"Kinematics", "BodyKinematics", "PointKinematics", "Actuation", "ForceReporter"}) {
    auto a = registry.create(type);
    CHECK(std::string(a->category()) == "Analysis");
    CHECK(a->getName() == type);
    CHECK(a->findProperty("step_interval") != nullptr);
  }
}
