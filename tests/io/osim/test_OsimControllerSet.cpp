// The model's ControllerSet in .osim files (io/osim/OsimReader.h, OsimWriter.h):
// controllers read, built and written back; controllers of pending actuators
// and of unknown types pending; controls files found next to the model.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "io/osim/OsimReader.h"
#include "io/osim/OsimWriter.h"
#include "tests/io/StorageTestFiles.h"
#include "tests/io/osim/ModelCompare.h"
#include "tests/io/osim/OsimTestFiles.h"

using namespace sinew::io;
using namespace sinew::test;
namespace model = sinew::model;
namespace fs = std::filesystem;

namespace {

const model::ComponentRegistry& registry() {
  static const model::ComponentRegistry r = model::ComponentRegistry::standard();  // read-only
  return r;
}

double controlAt(const model::Model& m, sinew::State& s, const std::string& actuator, double t) {
  s.setTime(t);
  return static_cast<const model::Actuator&>(m.getForce(actuator)).getControl(s);
}

/// A pendulum with actuators Torq1 and Torq2 and one controller.
std::string pendulumWithController(const std::string& controller) {
  return "<?xml version=\"1.0\"?>\n"
         "<OpenSimDocument Version=\"40000\">\n"
         "<Model name=\"p\">\n"
         "<BodySet name=\"bodyset\"><objects>\n"
         "<Body name=\"b\"><mass>1</mass><mass_center>0 -0.5 0</mass_center>"
         "<inertia>0.1 0.1 0.1 0 0 0</inertia></Body>\n"
         "</objects></BodySet>\n"
         "<JointSet name=\"jointset\"><objects>\n"
         "<PinJoint name=\"pin\"><socket_parent_frame>/ground</socket_parent_frame>"
         "<socket_child_frame>/bodyset/b</socket_child_frame>"
         "<coordinates><Coordinate name=\"theta\"/></coordinates></PinJoint>\n"
         "</objects></JointSet>\n"
         "<ControllerSet name=\"controllerset\"><objects>\n" +
         controller +
         "</objects><groups/></ControllerSet>\n"
         "<ForceSet name=\"forceset\"><objects>\n"
         "<CoordinateActuator name=\"Torq1\"><coordinate>theta</coordinate></CoordinateActuator>\n"
         "<CoordinateActuator name=\"Torq2\"><coordinate>theta</coordinate></CoordinateActuator>\n"
         "</objects><groups/></ForceSet>\n"
         "</Model>\n</OpenSimDocument>\n";
}

}  // namespace

TEST_CASE("ControllerSet: OpenSim's PrescribedController test model builds, its control is the spline's") {
  const fs::path file = modelFile("opensim-core/OpenSim/Tools/Test/testControllers_TugOfWar.osim");
  ModelReadResult r = readOsim(file, registry());
  REQUIRE(r.model->getNumControllers() == 1);
  const auto& pc = dynamic_cast<const model::PrescribedController&>(r.model->getController("prescribedcontroller"));
  CHECK(pc.getActuatorNames() == std::vector<std::string>{"actu_slider"});  // 4.0 actuator_list, upgraded
  REQUIRE(pc.getNumFunctions() == 1);
  sinew::State s = r.model->initSystem();
  // An interpolating GCV spline: the control at each knot is the knot's value.
  const std::vector<double> x = pc.getFunction(0).getProperty("x").getDoubleList();
  const std::vector<double> y = pc.getFunction(0).getProperty("y").getDoubleList();
  REQUIRE(x.size() == 11);
  for (size_t k = 0; k < x.size(); ++k)
    CHECK(controlAt(*r.model, s, "actu_slider", x[k]) == doctest::Approx(y[k]).epsilon(1e-9));

  // Written and read back: the same components and the same controls.
  const std::string text = formatOsim(*r.model);
  CHECK(contains(text, "<ControllerSet name=\"controllerset\">"));
  CHECK(contains(text, "<socket_actuators>/forceset/actu_slider</socket_actuators>"));
  CHECK(contains(text, "<FunctionSet name=\"ControlFunctions\">"));
  ModelReadResult again = parseOsim(text, "written.osim", registry());
  CHECK(firstDifference(*r.model, *again.model) == "");
  sinew::State s2 = again.model->initSystem();
  for (double t : {0.05, 0.33, 0.71})
    CHECK(controlAt(*again.model, s2, "actu_slider", t) == controlAt(*r.model, s, "actu_slider", t));
}

TEST_CASE("ControllerSet: a controller of pending actuators is pending, kept and written back") {
  // toyLeg's PrescribedController drives a PistonActuator and a ControllableSpring:
  // plug-in types of OpenSim's CustomActuatorExample, not in the registry.
  const fs::path file = modelFile("opensim-core/OpenSim/Examples/CustomActuatorExample/OutputReference/toyLeg.osim");
  const std::string source = osimText(file);
  ModelReadResult r = readOsim(file, registry());
  CHECK(r.model->getNumControllers() == 0);
  const PendingComponent* controller = nullptr;
  for (const PendingComponent& p : r.pending)
    if (p.type == "PrescribedController") controller = &p;
  REQUIRE(controller);
  CHECK(controller->reason == "its actuator 'piston' is pending");
  CHECK(controller->line == lineOf(source, "<PrescribedController"));
  CHECK_NOTHROW(r.model->initSystem());
  const std::string text = formatOsim(*r.model);
  CHECK(countOf(text, "<PrescribedController") == 1);
  CHECK(contains(text, "<socket_actuators>/forceset/piston /forceset/spring</socket_actuators>"));
  ModelReadResult again = parseOsim(text, "written.osim", registry());
  CHECK(again.pending.size() == r.pending.size());
  CHECK(formatOsim(*again.model) == text);
}

TEST_CASE("ControllerSet: controllers of unknown types are pending (later parts quietly, plug-ins with a warning)") {
  const std::string text = pendulumWithController(
      "<ToyReflexController name=\"reflex\"><gain>2</gain></ToyReflexController>\n"
      "<MyPlugin name=\"mine\"/>\n"
      "<PrescribedController name=\"pc\"><actuator_list>Torq2</actuator_list>"
      "<FunctionSet name=\"ControlFunctions\"><objects><Constant><value>0.3</value></Constant>"
      "</objects></FunctionSet></PrescribedController>\n");
  ModelReadResult r = parseOsim(text, "p.osim", registry());
  REQUIRE(r.pending.size() == 2);
  CHECK(r.pending[0].type == "ToyReflexController");
  CHECK(r.pending[0].reason == "not implemented yet");
  CHECK(r.pending[1].reason == "not in the registry");
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].line == lineOf(text, "<MyPlugin"));
  REQUIRE(r.model->getNumControllers() == 1);
  sinew::State s = r.model->initSystem();
  CHECK(controlAt(*r.model, s, "Torq2", 0.4) == 0.3);
  CHECK(controlAt(*r.model, s, "Torq1", 0.4) == 0.0);
  const std::string written = formatOsim(*r.model);
  CHECK(contains(written, "<ToyReflexController name=\"reflex\">"));
  CHECK(contains(written, "<MyPlugin name=\"mine\""));
  CHECK(firstDifference(*r.model, *parseOsim(written, "w.osim", registry()).model) == "");
}

TEST_CASE("ControllerSet: a ControlSetController's controls_file is read next to the model file") {
  const fs::path dir = fs::temp_directory_path() / "sinew_test_controller_model";
  fs::create_directories(dir);
  fs::copy_file(fs::path(SINEW_TEST_DATA_DIR) / "controls" / "pendulum_controls.xml", dir / "pendulum_controls.xml",
                fs::copy_options::overwrite_existing);
  const std::string text = pendulumWithController(
      "<ControlSetController name=\"play\"><controls_file>pendulum_controls.xml</controls_file>"
      "</ControlSetController>\n");
  {
    std::ofstream out(dir / "pendulum.osim");
    out << text;
  }
  ModelReadResult r = readOsim(dir / "pendulum.osim", registry());
  const auto& play = dynamic_cast<const model::ControlSetController&>(r.model->getController("play"));
  REQUIRE(play.hasControlSet());
  CHECK(play.getControlSet().getNumControls() == 2);
  sinew::State s = r.model->initSystem();
  CHECK(controlAt(*r.model, s, "Torq1", 1.0) == 0.75);  // the file's constant torques
  CHECK(controlAt(*r.model, s, "Torq2", 1.0) == 0.5);
  CHECK(contains(formatOsim(*r.model), "<controls_file>pendulum_controls.xml</controls_file>"));

  // Not found: a warning with the line; initSystem() then names the file.
  fs::remove(dir / "pendulum_controls.xml");
  ModelReadResult missing = readOsim(dir / "pendulum.osim", registry());
  REQUIRE(missing.warnings.size() == 1);
  CHECK(missing.warnings[0].line == lineOf(text, "<ControlSetController"));
  CHECK(contains(missing.warnings[0].message, "controls_file 'pendulum_controls.xml' is found neither"));
  CHECK_THROWS_WITH_AS(missing.model->initSystem(), doctest::Contains("pendulum_controls.xml"),
                       std::invalid_argument);
  fs::remove_all(dir);
}

TEST_CASE("ControllerSet: a ControlSetController whose controls name a pending actuator is pending") {
  const fs::path dir = fs::temp_directory_path() / "sinew_test_pending_playback";
  fs::create_directories(dir);
  {
    std::ofstream controls(dir / "plug_controls.xml");
    controls << "<ControlSet name=\"cs\"><objects><ControlLinear name=\"plug.excitation\"><x_nodes>"
                "<ControlLinearNode><t>0</t><value>1</value></ControlLinearNode></x_nodes></ControlLinear>"
                "</objects></ControlSet>\n";
  }
  std::string text = pendulumWithController(
      "<ControlSetController name=\"play\"><controls_file>plug_controls.xml</controls_file>"
      "</ControlSetController>\n");
  const std::string torq2 = "<CoordinateActuator name=\"Torq2\">";
  text.insert(text.find(torq2), "<MyActuator name=\"plug\"/>\n");  // a plug-in type: pending
  {
    std::ofstream out(dir / "model.osim");
    out << text;
  }
  ModelReadResult r = readOsim(dir / "model.osim", registry());
  CHECK(r.model->getNumControllers() == 0);
  REQUIRE(r.pending.size() == 2);
  CHECK(r.pending[1].type == "ControlSetController");
  CHECK(r.pending[1].reason == "its actuator 'plug' is pending");
  CHECK_NOTHROW(r.model->initSystem());
  CHECK(contains(formatOsim(*r.model), "<controls_file>plug_controls.xml</controls_file>"));
  fs::remove_all(dir);
}

TEST_CASE("ControllerSet: a model built in C++ with a PrescribedController writes and reads back the same controls") {
  ModelReadResult base = parseOsim(pendulumWithController(""), "p.osim", registry());
  model::Model& m = *base.model;
  auto& pc = m.addController(std::make_unique<model::PrescribedController>("pc"));
  pc.prescribeControlForActuator("Torq1", std::make_unique<model::Sine>(0.5, 2.0, 0.0, 0.1));
  pc.prescribeControlForActuator("Torq2", std::make_unique<model::PiecewiseLinearFunction>(
                                              std::vector<double>{0, 1, 2}, std::vector<double>{0, 2, -1}));
  pc.setEnabled(true);
  sinew::State s = m.initSystem();
  const std::string text = formatOsim(m);
  CHECK(contains(text, "<socket_actuators>/forceset/Torq1 /forceset/Torq2</socket_actuators>"));
  ModelReadResult again = parseOsim(text, "written.osim", registry());
  REQUIRE(again.model->getNumControllers() == 1);
  CHECK(firstDifference(pc, again.model->getController("pc")) == "");
  sinew::State s2 = again.model->initSystem();
  for (double t : {0.0, 0.4, 1.0, 1.7}) {
    CAPTURE(t);
    CHECK(controlAt(*again.model, s2, "Torq1", t) == controlAt(m, s, "Torq1", t));
    CHECK(controlAt(*again.model, s2, "Torq2", t) == controlAt(m, s, "Torq2", t));
  }
  CHECK(controlAt(m, s, "Torq2", 1.5) == doctest::Approx(0.5));
}
