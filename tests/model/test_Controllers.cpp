// Controllers through the modeling layer (model/Controllers.h, model/ControlSet.h):
// prescribed functions of time, ControlSet playback (from objects and .sto
// files), a guide-4.1 PD controller against the analytic critically damped
// response, clamping, ControlLinear's interpolation rules, lifetime and errors.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "io/Storage.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using namespace sinew::model::testing;

namespace {

/// The double pendulum with a CoordinateActuator per pin: "a1" on q1, "a2" on q2.
Model actuatedDoublePendulum(double optimalForce1 = 2.0, double optimalForce2 = 1.0) {
  Model m = doublePendulum();
  auto& a1 = m.addForce(std::make_unique<CoordinateActuator>("q1"));
  a1.setName("a1");
  a1.setOptimalForce(optimalForce1);
  auto& a2 = m.addForce(std::make_unique<CoordinateActuator>("q2"));
  a2.setName("a2");
  a2.setOptimalForce(optimalForce2);
  return m;
}

double controlAt(const Model& m, sinew::State& s, const char* actuator, double t) {
  s.setTime(t);
  return static_cast<const Actuator&>(m.getForce(actuator)).getControl(s);
}

/// Guide 4.1's PD law on one coordinate, with gravity left to the gains: the
/// force is mass * (kp (target - q) - kv u) through the controller's actuator 0.
class SliderPd final : public ComponentBase<SliderPd, CustomController> {
 public:
  SliderPd(const Coordinate& q, double mass, double kp, double kv, double target)
      : ComponentBase("pd"), q_(&q), mass_(mass), kp_(kp), kv_(kv), target_(target) {}
  const char* typeName() const override { return "SliderPd"; }
  void computeControls(const sinew::State& s, ActuatorControls& controls) const override {
    const double desiredAcceleration = kp_ * (target_ - q_->getValue(s)) - kv_ * q_->getSpeedValue(s);
    controls.add(0, mass_ * desiredAcceleration);
  }

 private:
  const Coordinate* q_;
  double mass_, kp_, kv_, target_;
};

Model blockWithPd(double mass, double kp, double kv, double target,
                  double maxControl = std::numeric_limits<double>::infinity()) {
  Model m = blockOnSlider(mass);
  auto& lift = m.addForce(std::make_unique<CoordinateActuator>("height"));
  lift.setName("lift");
  lift.setMaxControl(maxControl);
  m.addController(std::make_unique<SliderPd>(m.getCoordinate("height"), mass, kp, kv, target)).addActuator(lift);
  return m;
}

}  // namespace

TEST_CASE("PrescribedController: controls equal the functions of time and drive the CoordinateActuators") {
  Model m = actuatedDoublePendulum(2.0, 1.0);
  auto& pc = m.addController(std::make_unique<PrescribedController>("pc"));
  pc.setActuatorNames({"a1", "a2"});
  pc.prescribeControlForActuator("a1", std::make_unique<LinearFunction>(2.0, 0.1));
  pc.prescribeControlForActuator("a2", std::make_unique<Sine>(0.4, 3.0, 0.2, 0.05));
  REQUIRE(m.getNumControllers() == 1);
  CHECK(&m.getController("pc") == &pc);
  sinew::State s = m.initSystem();
  const int u1 = m.getCoordinate("q1").getUIndex(), u2 = m.getCoordinate("q2").getUIndex();
  for (double t : {0.0, 0.3, 0.7, 1.2}) {
    CAPTURE(t);
    const double c1 = 2.0 * t + 0.1, c2 = 0.4 * std::sin(3.0 * t + 0.2) + 0.05;
    CHECK(controlAt(m, s, "a1", t) == doctest::Approx(c1).epsilon(1e-14));
    CHECK(controlAt(m, s, "a2", t) == doctest::Approx(c2).epsilon(1e-14));
    m.getSystem().realize(s, sinew::Stage::Dynamics);
    const sinew::Vector& tau = m.getSystem().getAppliedForces(s).mobilityForces;
    CHECK(tau[u1] == doctest::Approx(2.0 * c1).epsilon(1e-14));  // optimal_force * control
    CHECK(tau[u2] == doctest::Approx(1.0 * c2).epsilon(1e-14));
  }
  // The actuator's own control adds to the controller's.
  const auto& a1 = static_cast<const Actuator&>(m.getForce("a1"));
  a1.setControl(s, 0.25);
  CHECK(a1.getOwnControl(s) == 0.25);
  CHECK(controlAt(m, s, "a1", 0.5) == doctest::Approx(2.0 * 0.5 + 0.1 + 0.25).epsilon(1e-14));
}

TEST_CASE("PrescribedController: controls are clamped to each actuator's [min_control, max_control]") {
  Model m = actuatedDoublePendulum();
  static_cast<Actuator&>(m.updForce(0)).setMaxControl(0.5);
  static_cast<Actuator&>(m.updForce(1)).setMinControl(-0.2);
  auto& pc = m.addController(std::make_unique<PrescribedController>("pc"));
  pc.setActuators(m.getActuators());  // guide 2.15
  pc.prescribeControlForActuator("a1", std::make_unique<LinearFunction>(1.0, 0.0));   // t
  pc.prescribeControlForActuator("a2", std::make_unique<LinearFunction>(-1.0, 0.0));  // -t
  sinew::State s = m.initSystem();
  CHECK(controlAt(m, s, "a1", 0.3) == doctest::Approx(0.3));
  CHECK(controlAt(m, s, "a1", 0.9) == 0.5);   // max_control
  CHECK(controlAt(m, s, "a2", 0.1) == doctest::Approx(-0.1));
  CHECK(controlAt(m, s, "a2", 0.9) == -0.2);  // min_control
  m.getSystem().realize(s, sinew::Stage::Dynamics);
  CHECK(m.getSystem().getAppliedForces(s).mobilityForces[m.getCoordinate("q1").getUIndex()] ==
        doctest::Approx(2.0 * 0.5));  // the clamped control reaches the actuator
}

TEST_CASE("PrescribedController: ALL, a disabled controller and a controller of a force-less actuator") {
  Model m = actuatedDoublePendulum();
  auto& all = m.addController(std::make_unique<PrescribedController>("all"));
  all.updProperty("actuator_list").setStringList({"ALL"});
  all.prescribeControlForActuator(0, std::make_unique<Constant>(0.3));
  all.prescribeControlForActuator(1, std::make_unique<Constant>(0.4));
  auto& off = m.addController(std::make_unique<PrescribedController>("off"));
  off.prescribeControlForActuator("a1", std::make_unique<Constant>(100.0));
  off.setEnabled(false);
  sinew::State s = m.initSystem();
  CHECK(m.getSystem().getNumControllers() == 1);
  CHECK(controlAt(m, s, "a1", 0.0) == 0.3);
  CHECK(controlAt(m, s, "a2", 0.0) == 0.4);

  m.updForce(1).setAppliesForce(false);  // a2 left out of the System: skipped with a warning
  off.setEnabled(true);
  s = m.initSystem();
  CHECK(controlAt(m, s, "a1", 0.0) == doctest::Approx(100.3));
  bool warned = false;
  for (const std::string& w : m.getWarnings())
    warned = warned || w.find("'a2' does not apply force") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("PrescribedController: controls_file columns become functions, interpolated") {
  Model m = actuatedDoublePendulum();
  sinew::Storage table({"a2", "/forceset/a1", "not_an_actuator"});
  const double rows[4][4] = {{0.0, 1.0, -1.0, 9.0}, {0.5, 2.0, 0.0, 9.0}, {1.0, 0.0, 3.0, 9.0}, {2.0, 1.0, 1.0, 9.0}};
  for (const auto& r : rows) table.appendRow(r[0], std::vector<double>{r[1], r[2], r[3]});
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "sinew_test_prescribed_controls.sto";
  table.write(file, sinew::WriteMode::Overwrite);
  auto& pc = m.addController(std::make_unique<PrescribedController>("pc"));
  pc.setControlsFile(file.string());
  sinew::State s = m.initSystem();
  for (double t : {0.0, 0.25, 0.5, 0.8, 1.5}) {
    CAPTURE(t);
    CHECK(controlAt(m, s, "a2", t) == doctest::Approx(table.getValueAt(0, t)).epsilon(1e-14));
    CHECK(controlAt(m, s, "a1", t) == doctest::Approx(table.getValueAt(1, t)).epsilon(1e-14));
  }
  bool warned = false;
  for (const std::string& w : m.getWarnings()) warned = warned || w.find("'not_an_actuator'") != std::string::npos;
  CHECK(warned);

  pc.setInterpolationMethod(0);  // steps: each row's value holds until the next row
  s = m.initSystem();
  CHECK(controlAt(m, s, "a2", 0.75) == 2.0);
  CHECK(controlAt(m, s, "a1", 1.99) == 3.0);
  std::filesystem::remove(file);
}

TEST_CASE("CustomController: the guide's PD law gives the critically damped response to its equilibrium") {
  // q'' = kp (target - q) - kv u - g: equilibrium q* = target - g / kp; with
  // kv = 2 sqrt(kp), e = q - q* follows e(t) = (e0 + (v0 + w e0) t) exp(-w t), w = sqrt(kp).
  const double mass = 3.0, kp = 100.0, kv = 20.0, target = 0.5;
  Model m = blockWithPd(mass, kp, kv, target);
  sinew::State s = m.initSystem();
  const Coordinate& height = m.getCoordinate("height");
  height.setValue(s, 0.1);
  height.setSpeedValue(s, -0.3);
  const double w = std::sqrt(kp), qStar = target - kG / kp, e0 = 0.1 - qStar, v0 = -0.3;
  for (double t : {0.05, 0.2, 0.5, 1.5}) {
    CAPTURE(t);
    const sinew::State later = integrate(m, s, t);
    const double e = (e0 + (v0 + w * e0) * t) * std::exp(-w * t);
    const double de = ((v0 + w * e0) - w * (e0 + (v0 + w * e0) * t)) * std::exp(-w * t);
    CHECK(height.getValue(later) == doctest::Approx(qStar + e).epsilon(1e-8));
    CHECK(height.getSpeedValue(later) == doctest::Approx(de).epsilon(1e-7));
  }
  // The control the actuator received is the PD force (optimal_force 1).
  height.setValue(s, 0.2);
  height.setSpeedValue(s, 0.1);
  const auto& lift = static_cast<const Actuator&>(m.getForce("lift"));
  CHECK(lift.getControl(s) == doctest::Approx(mass * (kp * (target - 0.2) - kv * 0.1)).epsilon(1e-14));
}

TEST_CASE("CustomController: its control is clamped to the actuator's max_control") {
  Model m = blockWithPd(3.0, 100.0, 20.0, 0.5, /*maxControl=*/10.0);
  sinew::State s = m.initSystem();  // height 0: PD asks 3 * 100 * 0.5 = 150
  CHECK(static_cast<const Actuator&>(m.getForce("lift")).getControl(s) == 10.0);
}

TEST_CASE("CustomController: a System simulated after its model was rebuilt or destroyed stops with a clear error") {
  Model m = blockWithPd(3.0, 100.0, 20.0, 0.5);
  sinew::State old = m.initSystem();
  const std::shared_ptr<const sinew::System> oldSystem = m.getSystemPtr();
  sinew::State current = m.initSystem();
  old.setTime(0.1);
  CHECK_THROWS_WITH_AS(oldSystem->realize(old, sinew::Stage::Velocity),
                       doctest::Contains("controller 'pd': its model was destroyed, rebuilt"), std::logic_error);
  current.setTime(0.1);
  CHECK_NOTHROW(m.getSystem().realize(current, sinew::Stage::Velocity));

  std::shared_ptr<const sinew::System> orphan;
  sinew::State s;
  {
    Model scoped = blockWithPd(3.0, 100.0, 20.0, 0.5);
    s = scoped.initSystem();
    orphan = scoped.getSystemPtr();
  }
  s.setTime(0.2);
  CHECK_THROWS_AS(orphan->realize(s, sinew::Stage::Velocity), std::logic_error);
}

TEST_CASE("ControlLinear: linear interpolation, extrapolation and steps at and between nodes") {
  ControlLinear c("m.excitation");
  c.setControlValue(3.0, -1.0);  // inserted out of order: kept sorted
  c.setControlValue(0.0, 1.0);
  c.setControlValue(1.0, 7.0);
  c.setControlValue(1.0, 3.0);   // replaces the node at t = 1
  REQUIRE(c.getNumNodes() == 3);
  CHECK(c.getNode(1).getValue() == 3.0);
  CHECK(c.getFirstTime() == 0.0);
  CHECK(c.getLastTime() == 3.0);
  CHECK(c.getActuatorName() == "m");
  // Linear, extrapolated (the defaults).
  CHECK(c.getControlValue(0.0) == 1.0);
  CHECK(c.getControlValue(0.5) == doctest::Approx(2.0));
  CHECK(c.getControlValue(1.0) == 3.0);
  CHECK(c.getControlValue(2.0) == doctest::Approx(1.0));
  CHECK(c.getControlValue(3.0) == doctest::Approx(-1.0));
  CHECK(c.getControlValue(-1.0) == doctest::Approx(-1.0));  // 1 + 2 * (-1)
  CHECK(c.getControlValue(4.0) == doctest::Approx(-3.0));   // -1 - 2 * 1
  c.setExtrapolate(false);
  CHECK(c.getControlValue(-1.0) == 1.0);
  CHECK(c.getControlValue(4.0) == -1.0);
  // Steps: node i+1's value on (t_i, t_i+1], the first value at t_0; no extrapolation.
  c.setExtrapolate(true);
  c.setUseSteps(true);
  CHECK(c.getControlValue(0.0) == 1.0);
  CHECK(c.getControlValue(0.5) == 3.0);
  CHECK(c.getControlValue(1.0) == 3.0);
  CHECK(c.getControlValue(1.5) == -1.0);
  CHECK(c.getControlValue(3.0) == -1.0);
  CHECK(c.getControlValue(-2.0) == 1.0);
  CHECK(c.getControlValue(9.0) == -1.0);
  // The engine curve a controller holds gives the same values.
  const auto curve = c.createCurve();
  for (double t : {-2.0, 0.0, 0.5, 1.0, 1.5, 3.0, 9.0}) {
    const double x[1] = {t};
    CHECK(curve->calcValue(x) == c.getControlValue(t));
  }
  // Bounds fall back to default_min / default_max without nodes.
  CHECK(c.getControlValueMin(0.5) == 0.02);
  CHECK(c.getControlValueMax(0.5) == 1.0);
  c.setControlValueMax(0.0, 0.5);
  CHECK(c.getControlValueMax(2.0) == 0.5);
}

TEST_CASE("ControlLinear: one node is a constant, no node and disordered nodes are errors naming the control") {
  ControlLinear one("c");
  one.setControlValue(2.0, 0.4);
  CHECK(one.getControlValue(-5.0) == 0.4);
  CHECK(one.getControlValue(7.0) == 0.4);
  ControlLinear none("empty");
  CHECK_THROWS_WITH_AS(none.getControlValue(0.0), doctest::Contains("ControlLinear 'empty': has no x_nodes"),
                       std::invalid_argument);
  ControlLinear bad("bad");
  bad.setControlValue(0.0, 1.0);
  bad.updProperty("x_nodes").appendToList(std::make_unique<ControlLinearNode>(0.0, 2.0));
  CHECK_THROWS_WITH_AS(bad.validate(), doctest::Contains("x_nodes node 1: t = 0.000000 is not after"),
                       std::invalid_argument);
}

TEST_CASE("ControlSet: names map to actuators, fromStorage makes a linear control per column") {
  sinew::Storage table({"a1", "a2.excitation"});
  table.appendRow(0.0, std::vector<double>{0.0, 1.0});
  table.appendRow(1.0, std::vector<double>{1.0, 0.5});
  table.appendRow(1.0, std::vector<double>{2.0, 0.5});  // a repeated time keeps its last row
  table.appendRow(3.0, std::vector<double>{-2.0, 0.0});
  const ControlSet set = ControlSet::fromStorage(table);
  REQUIRE(set.getNumControls() == 2);
  CHECK(set.getControl("a2").getName() == "a2.excitation");
  CHECK(set.getControl(0).getNumNodes() == 3);
  // Nodes a1: (0, 0) (1, 2) (3, -2); a2: (0, 1) (1, 0.5) (3, 0).
  const double expected[5][3] = {
      {0.0, 0.0, 1.0}, {0.5, 1.0, 0.75}, {1.0, 2.0, 0.5}, {2.2, -0.4, 0.2}, {3.0, -2.0, 0.0}};
  for (const auto& [t, a1, a2] : expected) {
    CAPTURE(t);
    CHECK(set.getControl("a1").getControlValue(t) == doctest::Approx(a1).epsilon(1e-14));
    CHECK(set.getControl("a2").getControlValue(t) == doctest::Approx(a2).epsilon(1e-14));
  }
  CHECK_THROWS_WITH_AS(set.getControl("a3"), doctest::Contains("its controls: a1, a2.excitation"),
                       std::invalid_argument);
  ControlSet edited = set;
  const double values[2] = {5.0, 6.0};
  edited.setControlValues(4.0, values);  // guide 4.2
  CHECK(edited.getControl(1).getControlValue(4.0) == 6.0);
  CHECK(set.getControl(1).getNumNodes() == 3);  // copies are deep
  CHECK_THROWS_WITH_AS(edited.setControlValues(4.0, std::span<const double>(values, 1)),
                       doctest::Contains("got 1 values, expected 2"), std::invalid_argument);
}

TEST_CASE("ControlSetController: a ControlSet object and the same controls as a .sto give the nodes' controls") {
  ControlSet set("Control Set");
  auto& c1 = set.addControl(std::make_unique<ControlLinear>("a1.excitation"));
  auto& c2 = set.addControl(std::make_unique<ControlLinear>("a2"));
  sinew::Storage table({"a1.excitation", "a2"});
  for (double t : {0.0, 0.4, 1.0, 1.6}) {
    const double v1 = std::cos(3 * t), v2 = t * t - 0.5;
    c1.setControlValue(t, v1);
    c2.setControlValue(t, v2);
    table.appendRow(t, std::vector<double>{v1, v2});
  }
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "sinew_test_controlset.sto";
  table.write(file, sinew::WriteMode::Overwrite);

  Model fromObject = actuatedDoublePendulum();
  fromObject.addController(std::make_unique<ControlSetController>("play")).setControlSet(set);
  Model fromFile = actuatedDoublePendulum();
  fromFile.addController(std::make_unique<ControlSetController>("play")).setControlsFile(file.string());
  sinew::State a = fromObject.initSystem(), b = fromFile.initSystem();
  for (double t : {0.0, 0.2, 0.4, 0.9, 1.6, 2.0}) {
    CAPTURE(t);
    const double expected1 = c1.getControlValue(t), expected2 = c2.getControlValue(t);
    CHECK(controlAt(fromObject, a, "a1", t) == doctest::Approx(expected1).epsilon(1e-14));
    CHECK(controlAt(fromObject, a, "a2", t) == doctest::Approx(expected2).epsilon(1e-14));
    CHECK(controlAt(fromFile, b, "a1", t) == doctest::Approx(expected1).epsilon(1e-14));
    CHECK(controlAt(fromFile, b, "a2", t) == doctest::Approx(expected2).epsilon(1e-14));
  }
  CHECK(controlAt(fromObject, a, "a1", 0.4) == doctest::Approx(std::cos(1.2)).epsilon(1e-14));  // a node
  std::filesystem::remove(file);
}

TEST_CASE("Controllers: errors name the controller and what is wrong") {
  Model m = actuatedDoublePendulum();
  auto& pc = m.addController(std::make_unique<PrescribedController>("pc"));
  pc.setActuatorNames({"a1", "nope"});
  CHECK_THROWS_WITH_AS(m.initSystem(),
                       doctest::Contains("PrescribedController 'pc': controls actuator 'nope', which the model "
                                         "does not have; its actuators: a1, a2"),
                       std::invalid_argument);
  pc.setActuatorNames({"a1", "a2"});
  pc.prescribeControlForActuator("a1", std::make_unique<Constant>(1.0));
  CHECK_THROWS_WITH_AS(m.initSystem(), doctest::Contains("has 2 actuators but 1 functions in ControlFunctions"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(pc.prescribeControlForActuator(3, std::make_unique<Constant>(1.0)),
                       doctest::Contains("actuator index 3 out of range"), std::invalid_argument);

  Model n = actuatedDoublePendulum();
  auto& play = n.addController(std::make_unique<ControlSetController>("play"));
  CHECK_THROWS_WITH_AS(n.initSystem(), doctest::Contains("ControlSetController 'play': has no controls"),
                       std::invalid_argument);
  play.setControlsFile("controls.xml");
  CHECK_THROWS_WITH_AS(n.initSystem(), doctest::Contains("sinew::io::readControlSetFile()"), std::invalid_argument);
  play.setControlsFile("/nonexistent/controls.sto");
  CHECK_THROWS_WITH_AS(n.initSystem(), doctest::Contains("cannot read its controls_file"), std::invalid_argument);
  ControlSet set;
  set.addControl(std::make_unique<ControlLinear>("ghost.excitation")).setControlValue(0.0, 1.0);
  play.setControlSet(set);
  CHECK_THROWS_WITH_AS(n.initSystem(),
                       doctest::Contains("control 'ghost.excitation' of ControlSet 'Control Set' names actuator "
                                         "'ghost', which the model does not have"),
                       std::invalid_argument);
  Model twice = actuatedDoublePendulum();
  twice.addController(std::make_unique<PrescribedController>("same"));
  twice.addController(std::make_unique<PrescribedController>("same"));
  CHECK_THROWS_WITH_AS(twice.initSystem(), doctest::Contains("two controllers are named 'same'"),
                       std::invalid_argument);
}
