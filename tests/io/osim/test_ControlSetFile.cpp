// OpenSim ControlSet files (io/osim/ControlSetFile.h): OpenSim's own files read
// as their text gives them, write -> read round trips, errors with file and
// line, and ControlSetController playback from .xml and .sto.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/Storage.h"
#include "io/osim/ControlSetFile.h"
#include "io/osim/XmlTree.h"
#include "model/Model.h"
#include "tests/io/StorageTestFiles.h"
#include "tests/io/osim/OsimTestFiles.h"

using namespace sinew::io;
using namespace sinew::test;
namespace model = sinew::model;
namespace fs = std::filesystem;

namespace {

fs::path controlsFile(const std::string& name) { return fs::path(SINEW_TEST_DATA_DIR) / "controls" / name; }

/// Every node of every control, read straight from the XML text (std::stod),
/// independently of the component reader.
struct TextNodes {
  std::string control;
  std::vector<double> t, value;
};
std::vector<TextNodes> nodesInText(const fs::path& file) {
  const XmlDocument doc = readXmlFile(file);
  const XmlElement& set = doc.root.tag == "ControlSet" ? doc.root : *doc.root.child("ControlSet");
  std::vector<TextNodes> out;
  for (const XmlElement& c : set.child("objects")->children) {
    TextNodes n{std::string(c.name()), {}, {}};
    if (const XmlElement* x = c.child("x_nodes"))
      for (const XmlElement& node : x->children) {
        n.t.push_back(std::stod(std::string(*node.childText("t"))));
        n.value.push_back(std::stod(std::string(*node.childText("value"))));
      }
    out.push_back(std::move(n));
  }
  return out;
}

std::string controlSetText(const std::string& nodes) {
  return "<?xml version=\"1.0\"?>\n"                            // 1
         "<OpenSimDocument Version=\"30000\">\n"                // 2
         "<ControlSet name=\"cs\">\n"                           // 3
         "<objects>\n"                                          // 4
         "<ControlLinear name=\"m.excitation\">\n"              // 5
         "<x_nodes>\n" +                                        // 6
         nodes +                                                // 7...
         "</x_nodes>\n"
         "</ControlLinear>\n"
         "</objects>\n"
         "</ControlSet>\n"
         "</OpenSimDocument>\n";
}

std::string node(const std::string& t, const std::string& value) {
  return "<ControlLinearNode><t>" + t + "</t><value>" + value + "</value></ControlLinearNode>\n";
}

/// A pendulum with one CoordinateActuator per name, all on its pin.
model::Model pendulumWithActuators(const std::vector<std::string>& names) {
  model::Model m("pendulum");
  m.addBody(std::make_unique<model::Body>("bob", 1.0, sinew::Vec3(0, -0.5, 0), sinew::Inertia(0.1, 0.1, 0.1)));
  auto& pin = m.addJoint(std::make_unique<model::PinJoint>("pin"));
  pin.connect("/ground", sinew::Vec3::Zero(), sinew::Vec3::Zero(), "/bodyset/bob", sinew::Vec3::Zero(),
              sinew::Vec3::Zero());
  pin.updCoordinate(0).setName("theta");
  for (const std::string& n : names) m.addForce(std::make_unique<model::CoordinateActuator>("theta")).setName(n);
  return m;
}

double controlAt(const model::Model& m, sinew::State& s, const std::string& actuator, double t) {
  s.setTime(t);
  return static_cast<const model::Actuator&>(m.getForce(actuator)).getControl(s);
}

const std::vector<std::string> kArm26 = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};

}  // namespace

TEST_CASE("readControlSetFile: pendulum_controls.xml (2.x) gives its two constant torques") {
  const ControlSetReadResult r = readControlSetFile(controlsFile("pendulum_controls.xml"));
  CHECK(r.warnings.empty());
  const model::ControlSet& set = r.controls;
  CHECK(set.getName() == "Control Set");
  REQUIRE(set.getNumControls() == 2);
  const model::ControlLinear& torq2 = set.getControl("Torq2");
  CHECK(torq2.getNumNodes() == 3);
  CHECK(torq2.getNode(1).getTime() == 0.0015969);
  CHECK(torq2.getExtrapolate());
  CHECK(!torq2.getProperty("default_min").isSet());  // not in the file: the class default
  CHECK(set.getControl("Torq1").getControlValue(1.3) == 0.75);
  CHECK(torq2.getControlValue(0.001) == 0.5);
}

TEST_CASE("readControlSetFile: arm26's static-optimization excitations, every node as the text gives it") {
  const fs::path file = controlsFile("arm26_StaticOptimization_controls.xml");
  const ControlSetReadResult r = readControlSetFile(file);
  CHECK(r.warnings.empty());
  const std::vector<TextNodes> expected = nodesInText(file);
  REQUIRE(r.controls.getNumControls() == static_cast<int>(expected.size()));
  REQUIRE(expected.size() == kArm26.size());
  int total = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const model::ControlLinear& c = r.controls.getControl(int(i));
    CAPTURE(c.getName());
    CHECK(c.getName() == expected[i].control);
    CHECK(c.getActuatorName() == kArm26[i]);
    REQUIRE(c.getNumNodes() == static_cast<int>(expected[i].t.size()));
    for (int k = 0; k < c.getNumNodes(); ++k) {
      CHECK(c.getNode(k).getTime() == expected[i].t[size_t(k)]);
      CHECK(c.getNode(k).getValue() == expected[i].value[size_t(k)]);
    }
    CHECK(c.getDefaultMin() == 0.0);
    total += c.getNumNodes();
  }
  CHECK(total == countOf(osimText(file), "<ControlLinearNode"));
}

TEST_CASE("readControlSetFile: CMC limits without a document root, an empty set in a comment") {
  const ControlSetReadResult limits = readControlSetFile(controlsFile("leg69_muscles_control_limits.xml"));
  CHECK(limits.warnings.empty());  // <defaults/> is OpenSim's, not an unknown element
  REQUIRE(limits.controls.getNumControls() == 9);
  const model::ControlLinear& soleus = limits.controls.getControl("soleus_r");
  CHECK(soleus.getUseSteps());
  CHECK(soleus.getDefaultMin() == 0.02);
  CHECK(soleus.getNumNodes() == 0);
  CHECK(soleus.getControlValueMin(0.3) == 0.02);
  CHECK_THROWS_WITH_AS(soleus.getControlValue(0.3), doctest::Contains("has no x_nodes"), std::invalid_argument);

  const ControlSetReadResult commented = readControlSetFile(controlsFile("DoublePendulum_controls.xml"));
  CHECK(commented.controls.getNumControls() == 0);
  CHECK(commented.warnings.empty());
}

TEST_CASE("ControlSet files: read -> write -> read gives the same controls, and the same text again") {
  const ControlSetReadResult first = readControlSetFile(controlsFile("arm26_StaticOptimization_controls.xml"));
  const std::string text = formatControlSet(first.controls);
  CHECK(contains(text, "<OpenSimDocument Version=\"40600\">"));
  const ControlSetReadResult second = parseControlSet(text, "written.xml");
  CHECK(second.warnings.empty());
  REQUIRE(second.controls.getNumControls() == first.controls.getNumControls());
  for (int i = 0; i < first.controls.getNumControls(); ++i) {
    const model::ControlLinear& a = first.controls.getControl(i);
    const model::ControlLinear& b = second.controls.getControl(i);
    CAPTURE(a.getName());
    CHECK(a.getName() == b.getName());
    for (int p = 0; p < a.getNumProperties(); ++p)
      if (!a.getProperty(p).isObjectKind()) CHECK(a.getProperty(p).toText() == b.getProperty(p).toText());
    REQUIRE(a.getNumNodes() == b.getNumNodes());
    for (int k = 0; k < a.getNumNodes(); ++k) {
      CHECK(a.getNode(k).getTime() == b.getNode(k).getTime());    // shortest round-trip numbers: exact
      CHECK(a.getNode(k).getValue() == b.getNode(k).getValue());
    }
  }
  CHECK(formatControlSet(second.controls) == text);

  const fs::path out = fs::temp_directory_path() / "sinew_test_written_controls.xml";
  fs::remove(out);
  writeControlSetFile(second.controls, out);
  CHECK(readControlSetFile(out).controls.getNumControls() == 6);
  const std::string refused = errorOf<std::runtime_error>([&] { writeControlSetFile(second.controls, out); });
  CHECK(contains(refused, "already exists"));
  CHECK_NOTHROW(writeControlSetFile(first.controls, out, sinew::WriteMode::Overwrite));
  fs::remove(out);
}

TEST_CASE("ControlSet files: errors name the file and the line") {
  const std::string badValue = controlSetText(node("0", "0.1") + node("abc", "0.2"));
  const std::string e1 = errorOf<OsimError>([&] { parseControlSet(badValue, "bad.xml"); });
  CHECK(contains(e1, "bad.xml, line " + std::to_string(lineOf(badValue, "<t>abc"))));
  CHECK(contains(e1, "'abc'"));

  const std::string disordered = controlSetText(node("0", "0.1") + node("0.5", "0.2") + node("0.5", "0.3"));
  const std::string e2 = errorOf<OsimError>([&] { parseControlSet(disordered, "order.xml"); });
  CHECK(contains(e2, "order.xml, line 9, ControlLinear 'm.excitation', x_nodes node 2"));
  CHECK(contains(e2, "t = 0.500000 is not after the previous node's t = 0.500000"));

  const std::string e3 = errorOf<OsimError>([&] { parseControlSet("<Model name=\"m\"/>", "model.xml"); });
  CHECK(contains(e3, "model.xml, line 1"));
  CHECK(contains(e3, "holds no <ControlSet>"));

  const std::string e4 = errorOf<OsimError>([&] { readControlSetFile("/nonexistent/controls.xml"); });
  CHECK(contains(e4, "/nonexistent/controls.xml"));

  const std::string other = "<ControlSet name=\"cs\">\n<objects>\n<ControlConstant name=\"c\"/>\n</objects>\n"
                            "<colour/>\n</ControlSet>\n";
  const ControlSetReadResult r = parseControlSet(other, "other.xml");
  CHECK(r.controls.getNumControls() == 0);
  REQUIRE(r.warnings.size() == 2);
  CHECK(r.warnings[0].line == 3);
  CHECK(contains(r.warnings[0].toString(), "only ControlLinear controls are supported"));
  CHECK(r.warnings[1].line == 5);
}

TEST_CASE("ControlSetController: controls from the .xml and from the same nodes as a .sto equal the file's nodes") {
  const fs::path xml = controlsFile("arm26_StaticOptimization_controls.xml");
  const std::vector<TextNodes> nodes = nodesInText(xml);
  // The same controls as a table: the six controls share their node times.
  std::vector<std::string> labels;
  for (const TextNodes& n : nodes) labels.push_back(n.control);
  sinew::Storage table(labels);
  for (size_t k = 0; k < nodes[0].t.size(); ++k) {
    std::vector<double> row;
    for (const TextNodes& n : nodes) {
      REQUIRE(n.t[k] == nodes[0].t[k]);
      row.push_back(n.value[k]);
    }
    table.appendRow(nodes[0].t[k], row);
  }
  const fs::path sto = fs::temp_directory_path() / "sinew_test_arm26_controls.sto";
  table.write(sto, sinew::WriteMode::Overwrite);

  model::Model fromXml = pendulumWithActuators(kArm26);
  fromXml.addController(std::make_unique<model::ControlSetController>("play"))
      .setControlSet(readControlSetFile(xml).controls);
  model::Model fromSto = pendulumWithActuators(kArm26);
  fromSto.addController(std::make_unique<model::ControlSetController>("play")).setControlsFile(sto.string());
  sinew::State a = fromXml.initSystem(), b = fromSto.initSystem();
  for (size_t i = 0; i < nodes.size(); ++i) {
    CAPTURE(kArm26[i]);
    for (size_t k : {size_t(0), size_t(7), size_t(60), nodes[i].t.size() - 1}) {
      CHECK(controlAt(fromXml, a, kArm26[i], nodes[i].t[k]) == doctest::Approx(nodes[i].value[k]).epsilon(1e-15));
      CHECK(controlAt(fromSto, b, kArm26[i], nodes[i].t[k]) == doctest::Approx(nodes[i].value[k]).epsilon(1e-15));
    }
    // Between two nodes: the linear interpolation of the text's values.
    const double t0 = nodes[i].t[30], t1 = nodes[i].t[31], v0 = nodes[i].value[30], v1 = nodes[i].value[31];
    const double t = 0.25 * t0 + 0.75 * t1, expected = v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    CHECK(controlAt(fromXml, a, kArm26[i], t) == doctest::Approx(expected).epsilon(1e-12));
    CHECK(controlAt(fromSto, b, kArm26[i], t) == doctest::Approx(expected).epsilon(1e-12));
  }
  fs::remove(sto);
}
