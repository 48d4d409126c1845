#include <doctest/doctest.h>

#include "io/osim/OsimReader.h"
#include "io/osim/OsimWriter.h"
#include "tests/io/StorageTestFiles.h"
#include "tests/io/osim/ModelCompare.h"
#include "tests/io/osim/OsimTestFiles.h"

using namespace sinew::io;
using namespace sinew::test;
namespace model = sinew::model;

namespace {

const model::ComponentRegistry& registry() {
  static const model::ComponentRegistry r = model::ComponentRegistry::standard();  // read-only
  return r;
}

// A two-body pendulum in the 4.x shape, with places to break it.
std::string pendulum(const std::string& massB = "1", const std::string& inertiaB = "1 1 1 0 0 0",
                     const std::string& childOfJ2 = "/bodyset/b",
                     const std::string& actuatorCoordinate = "q1",
                     const std::string& extraInBodyA = "", const std::string& extraJoint = "") {
  return "<?xml version=\"1.0\"?>\n"                                         // 1
         "<OpenSimDocument Version=\"40000\">\n"                             // 2
         "<Model name=\"p\">\n"                                              // 3
         "<BodySet name=\"bodyset\"><objects>\n"                             // 4
         "<Body name=\"a\">\n"                                               // 5
         "<mass>2</mass>\n"                                                  // 6
         "<inertia>1 1 1 0 0 0</inertia>" + extraInBodyA + "\n"              // 7
         "</Body>\n"                                                         // 8
         "<Body name=\"b\">\n"                                               // 9
         "<mass>" + massB + "</mass>\n"                                      // 10
         "<inertia>" + inertiaB + "</inertia>\n"                             // 11
         "</Body>\n"                                                         // 12
         "</objects></BodySet>\n"                                            // 13
         "<JointSet name=\"jointset\"><objects>\n"                           // 14
         "<PinJoint name=\"j1\">\n"                                          // 15
         "<socket_parent_frame>/ground</socket_parent_frame>\n"              // 16
         "<socket_child_frame>/bodyset/a</socket_child_frame>\n"             // 17
         "<coordinates><Coordinate name=\"q1\"/></coordinates>\n"            // 18
         "</PinJoint>\n"                                                     // 19
         "<PinJoint name=\"j2\">\n"                                          // 20
         "<socket_parent_frame>/bodyset/a</socket_parent_frame>\n"           // 21
         "<socket_child_frame>" + childOfJ2 + "</socket_child_frame>\n"      // 22
         "</PinJoint>\n" + extraJoint +                                      // 23
         "</objects></JointSet>\n"
         "<ForceSet name=\"forceset\"><objects>\n"
         "<CoordinateActuator name=\"act\"><coordinate>" + actuatorCoordinate +
         "</coordinate></CoordinateActuator>\n"
         "<Millard2012EquilibriumMuscle name=\"m1\"><max_isometric_force>100</max_isometric_force>"
         "</Millard2012EquilibriumMuscle>\n"
         "</objects><groups/></ForceSet>\n"
         "</Model>\n</OpenSimDocument>\n";
}

std::string errorOf(const std::string& text) {
  try {
    parseOsim(text, "bad.osim", registry());
  } catch (const OsimError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("readOsim: a 4.x model fills the components through their properties") {
  const ModelReadResult r = parseOsim(pendulum(), "p.osim", registry());
  REQUIRE(r.model);
  CHECK(r.fileVersion == 40000);
  const model::Property& bodies = r.model->getSet("bodyset");
  REQUIRE(bodies.getListSize() == 2);
  CHECK(bodies.getListItem(1).getName() == "b");
  CHECK(bodies.getListItem(0).getProperty("mass").getDouble() == 2);
  const model::Property& joints = r.model->getSet("jointset");
  REQUIRE(joints.getListSize() == 2);
  CHECK(joints.getListItem(0).getProperty("socket_child_frame").getString() == "/bodyset/a");
  CHECK(joints.getListItem(0).getProperty("coordinates").getListSize() == 1);
  CHECK(r.warnings.empty());
}

TEST_CASE("readOsim: a component of a later part is pending, listed, and kept for the round trip") {
  const std::string text = pendulum();
  const ModelReadResult r = parseOsim(text, "p.osim", registry());
  REQUIRE(r.pending.size() == 1);
  CHECK(r.pending[0].type == "Millard2012EquilibriumMuscle");
  CHECK(r.pending[0].name == "m1");
  CHECK(r.pending[0].line == lineOf(text, "<Millard2012EquilibriumMuscle"));
  CHECK(r.pending[0].file == "p.osim");
  const model::Property& forces = r.model->getSet("forceset");
  CHECK(forces.getListSize() == 1);  // the actuator; the muscle is left out
  const std::string written = formatOsim(*r.model);
  CHECK(written.find("<Millard2012EquilibriumMuscle name=\"m1\">") != std::string::npos);
  CHECK(written.find("<max_isometric_force>100</max_isometric_force>") != std::string::npos);
}

TEST_CASE("readOsim: an unknown element is a warning with file and line, left out") {
  const std::string text = pendulum("1", "1 1 1 0 0 0", "/bodyset/b", "q1", "<colour>red</colour>");
  const ModelReadResult r = parseOsim(text, "p.osim", registry());
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].line == 7);
  CHECK(r.warnings[0].toString().find("p.osim, line 7, Body 'a': unknown element <colour>") == 0);
  CHECK(formatOsim(*r.model).find("colour") == std::string::npos);
}

TEST_CASE("readOsim: error paths name the file, the line, the component and what to do") {
  SUBCASE("malformed XML") {
    const std::string m = errorOf("<OpenSimDocument Version=\"40000\">\n<Model>\n</Modl>\n");
    CHECK(m.find("bad.osim, line 2") == 0);  // the <Model> that </Modl> fails to close
    CHECK(m.find("malformed XML") != std::string::npos);
  }
  SUBCASE("missing body or frame") {
    const std::string m = errorOf(pendulum("1", "1 1 1 0 0 0", "/bodyset/nope"));
    CHECK(m.find("bad.osim, line 22, PinJoint 'j2'") == 0);
    CHECK(m.find("'/bodyset/nope' names no body or frame") != std::string::npos);
    CHECK(m.find("the bodies are: a, b") != std::string::npos);
  }
  SUBCASE("a cycle in the joint graph") {
    const std::string extra =
        "<WeldJoint name=\"j3\"><socket_parent_frame>/ground</socket_parent_frame>"
        "<socket_child_frame>/bodyset/b</socket_child_frame></WeldJoint>\n";
    const std::string m = errorOf(pendulum("1", "1 1 1 0 0 0", "/bodyset/b", "q1", "", extra));
    CHECK(m.find("bad.osim, line 24, WeldJoint 'j3'") == 0);
    CHECK(m.find("closes a cycle") != std::string::npos);
    CHECK(m.find("constraint") != std::string::npos);
  }
  SUBCASE("a joint between a body and itself") {
    const std::string m = errorOf(pendulum("1", "1 1 1 0 0 0", "/bodyset/a"));
    CHECK(m.find("line 20, PinJoint 'j2'") != std::string::npos);
    CHECK(m.find("to itself") != std::string::npos);
  }
  SUBCASE("negative mass") {
    const std::string m = errorOf(pendulum("-1"));
    CHECK(m.find("bad.osim, line 10, Body 'b': mass is -1") == 0);
    CHECK(m.find("set <mass>") != std::string::npos);
  }
  SUBCASE("a mass that is not a number") {
    const std::string m = errorOf(pendulum("abc"));
    CHECK(m.find("bad.osim, line 10, Body 'b', <mass>: got 'abc'") == 0);
  }
  SUBCASE("invalid inertia: negative moment, wrong count") {
    std::string m = errorOf(pendulum("1", "1 -1 1 0 0 0"));
    CHECK(m.find("bad.osim, line 11, Body 'b': inertia element 2 is -1") == 0);
    m = errorOf(pendulum("1", "1 1 1 0 0"));
    CHECK(m.find("line 11") != std::string::npos);
    CHECK(m.find("got 5 numbers, expected 6") != std::string::npos);
  }
  SUBCASE("an unknown coordinate referenced") {
    const std::string text = pendulum("1", "1 1 1 0 0 0", "/bodyset/b", "q9");
    const std::string m = errorOf(text);
    CHECK(m.find("bad.osim, line " + std::to_string(lineOf(text, "<CoordinateActuator")) +
                 ", CoordinateActuator 'act'") == 0);
    CHECK(m.find("coordinate 'q9', which no joint has; use one of: q1") != std::string::npos);
  }
  SUBCASE("NaN in a numeric property") {
    std::string text = pendulum();
    text.replace(text.find("<coordinate>q1</coordinate>"), 27,
                 "<coordinate>q1</coordinate><optimal_force>nan</optimal_force>");
    const std::string m = errorOf(text);
    CHECK(m.find("bad.osim, line " + std::to_string(lineOf(text, "<optimal_force>")) +
                 ", CoordinateActuator 'act', <optimal_force>: the value 'nan' holds NaN") == 0);
  }
  SUBCASE("no model in the file") {
    const std::string m = errorOf("<OpenSimDocument Version=\"40000\"><AnalyzeTool/></OpenSimDocument>");
    CHECK(m.find("holds no <Model>") != std::string::npos);
  }
  SUBCASE("an unreadable file") {
    CHECK_THROWS_WITH_AS(readOsim(modelsDir() / "no_such.osim", registry()),
                         doctest::Contains("cannot open the file"), OsimError);
  }
}

TEST_CASE("readOsim: a warning, not an error, for an inertia that breaks the triangle inequality") {
  const ModelReadResult r = parseOsim(pendulum("1", "0 0 1 0 0 0"), "p.osim", registry());
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].line == 11);
  CHECK(r.warnings[0].message.find("triangle inequality") != std::string::npos);
}

TEST_CASE("readOsim: every copied model loads; sets match the file") {
  const auto files = allModelFiles();
  CHECK(files.size() == 67);
  for (const auto& path : files) {
    CAPTURE(path.string());
    const ModelReadResult r = readOsim(path, registry());
    REQUIRE(r.model);
    const std::string text = osimText(path);
    if (r.fileVersion >= 30503) {  // bodies are <Body> elements in BodySet (no ground body)
      const int bodies = countOf(text, "<Body name=") - countOf(text, "<Body name=\"default\"");
      const model::Property& components = r.model->getProperty("components");
      int inComponents = 0;
      for (int i = 0; i < components.getListSize(); ++i)
        inComponents += std::string(components.getListItem(i).typeName()) == "Body";
      CHECK(r.model->getSet("bodyset").getListSize() + inComponents == bodies);
    }
  }
}

TEST_CASE("readOsim: Rajagopal2016 loads with its muscles and wrap objects pending") {
  const ModelReadResult r =
      readOsim(modelFile("opensim-models/Models/Rajagopal/Rajagopal2016.osim"), registry());
  const std::string text = osimText(modelFile("opensim-models/Models/Rajagopal/Rajagopal2016.osim"));
  int muscles = 0, wraps = 0;
  for (const PendingComponent& p : r.pending) {
    muscles += p.type == "Millard2012EquilibriumMuscle";
    wraps += p.type == "WrapCylinder";
  }
  CHECK(muscles == countOf(text, "<Millard2012EquilibriumMuscle name=") - 1);  // minus the default
  CHECK(wraps == countOf(text, "<WrapCylinder name="));
  CHECK(r.warnings.empty());
  // The file's <defaults> give CoordinateActuator optimal_force 300; check each actuator.
  const model::Property& forces = r.model->getSet("forceset");
  int actuators = 0;
  for (int i = 0; i < forces.getListSize(); ++i)
    if (std::string(forces.getListItem(i).typeName()) == "CoordinateActuator") {
      ++actuators;
      CHECK(forces.getListItem(i).getProperty("optimal_force").isSet());
    }
  CHECK(actuators > 0);
}

TEST_CASE("readOsim then writeOsim then readOsim gives the same model, for every copied model") {
  for (const auto& path : allModelFiles()) {
    CAPTURE(path.string());
    const ModelReadResult first = readOsim(path, registry());
    const ModelReadResult second = parseOsim(formatOsim(*first.model), "written", registry());
    CHECK(firstDifference(*first.model, *second.model) == "");
    CHECK(second.pending.size() == first.pending.size());
  }
}

TEST_CASE("writeOsim: refuses an existing file unless asked, then overwrites") {
  const TempDir dir;
  const auto path = dir.path() / "out.osim";
  const ModelReadResult r = parseOsim(pendulum(), "p.osim", registry());
  writeOsim(*r.model, path);
  CHECK_THROWS_WITH_AS(writeOsim(*r.model, path), doctest::Contains("already exists"),
                       std::runtime_error);
  writeOsim(*r.model, path, sinew::WriteMode::Overwrite);
  const ModelReadResult back = readOsim(path, registry());
  CHECK(firstDifference(*r.model, *back.model) == "");
  CHECK(back.fileVersion == 40600);
}

TEST_CASE("readOsim: a legacy model file without an OpenSimDocument root is read as 1.x") {
  std::string text = osimText(modelFile("opensim-core/OpenSim/Tools/Test/Pendulum.osim"));
  const std::size_t begin = text.find("<Model");
  const std::size_t end = text.find("</Model>") + 8;
  text = text.substr(begin, end - begin);
  const ModelReadResult r = parseOsim(text, "rootless.osim", registry());
  CHECK(r.fileVersion == XmlDocument::kNoVersion);
  CHECK(r.model->getSet("bodyset").getListSize() == 1);
  REQUIRE(r.model->getSet("jointset").getListSize() == 1);
  CHECK(r.model->getSet("jointset").getListItem(0).getProperty("frames").getListSize() == 2);
}
