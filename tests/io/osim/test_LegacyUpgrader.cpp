#include <doctest/doctest.h>

#include "io/osim/LegacyUpgrader.h"
#include "tests/io/osim/OsimTestFiles.h"

using namespace sinew::io;
using namespace sinew::test;

namespace {

struct Upgraded {
  XmlDocument doc;
  OsimWarnings warnings;
  XmlElement& model() { return *findModelElement(doc); }
};

Upgraded upgradeFile(const std::string& relative) {
  Upgraded u{readXmlFile(modelFile(relative)), {}};
  upgradeOsimDocument(u.doc, u.warnings);
  return u;
}

Upgraded upgradeText(const std::string& text) {
  Upgraded u{parseXml(text, "inline.osim"), {}};
  upgradeOsimDocument(u.doc, u.warnings);
  return u;
}

void checkVector(std::string_view text, std::vector<double> expected) {
  const std::vector<double> got = numbers(text);
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i] == doctest::Approx(expected[i]));
}

const XmlElement& frameNamed(const XmlElement& joint, std::string_view name) {
  const XmlElement* frames = joint.child("frames");
  REQUIRE(frames);
  const XmlElement* f = named(frames->children, name);
  REQUIRE(f);
  return *f;
}

}  // namespace

TEST_CASE("Upgrader: a 1.9 joint nested in its body becomes a JointSet joint with offset frames") {
  const std::string file = "opensim-core/OpenSim/Tools/Test/Pendulum.osim";  // Version 10905
  const std::string text = osimText(modelFile(file));
  Upgraded u = upgradeFile(file);
  CHECK(u.doc.version == kLatestOsimVersion);
  CHECK(u.doc.originalVersion == 10905);
  CHECK(u.doc.root.attribute("Version") == "40600");
  XmlElement& model = u.model();

  REQUIRE(model.child("Ground"));  // the ground Body became <Ground>
  const auto* bodies = setObjects(model, "BodySet");
  REQUIRE(bodies);
  CHECK(bodies->size() == 1);
  const XmlElement& cylinder = bodies->front();
  CHECK_FALSE(cylinder.child("Joint"));
  CHECK_FALSE(cylinder.child("inertia_xx"));
  checkVector(cylinder.childText("inertia").value_or(""), {0.25, 0.25, 0.25, 0, 0, 0});
  REQUIRE(cylinder.child("attached_geometry"));
  CHECK(cylinder.child("attached_geometry")->children.at(0).childText("mesh_file") == "cylinder.vtp");

  const auto* joints = setObjects(model, "JointSet");
  REQUIRE(joints);
  REQUIRE(joints->size() == 1);
  const XmlElement& pin = joints->front();
  CHECK(pin.tag == "PinJoint");
  CHECK(pin.name() == "pinjoint");  // unnamed below 30500: the lower-case type name
  CHECK(pin.line == lineOf(text, "<PinJoint"));  // moved, with its original line
  CHECK(pin.childText("socket_parent_frame") == "ground_offset");
  CHECK(pin.childText("socket_child_frame") == "cylinder_offset");
  const XmlElement& parentFrame = frameNamed(pin, "ground_offset");
  CHECK(parentFrame.childText("socket_parent") == "/ground");
  checkVector(parentFrame.childText("translation").value_or(""), {0, 0.05, 0});
  const XmlElement& childFrame = frameNamed(pin, "cylinder_offset");
  CHECK(childFrame.childText("socket_parent") == "/bodyset/cylinder");
  checkVector(childFrame.childText("translation").value_or(""), {0, 0.5, 0});
  for (const char* gone : {"parent_body", "location_in_parent", "location", "reverse",
                           "use_euler_angles", "CoordinateSet"})
    CHECK_FALSE(pin.child(gone));
  const XmlElement* coordinates = pin.child("coordinates");
  REQUIRE(coordinates);
  REQUIRE(coordinates->children.size() == 1);
  CHECK(coordinates->children[0].name() == "zR");
  CHECK_FALSE(coordinates->children[0].child("motion_type"));
  CHECK_FALSE(coordinates->children[0].child("initial_value"));

  const auto* markers = setObjects(model, "MarkerSet");
  REQUIRE(markers);
  CHECK(markers->front().childText("socket_parent_frame") == "/bodyset/cylinder");
  CHECK_FALSE(markers->front().child("VisibleObject"));
}

TEST_CASE("Upgrader: a 1.9 MusclePointSet becomes a GeometryPath with PathPoint sockets") {
  Upgraded u = upgradeFile("opensim-core/Applications/ID/tests/resources/arm26.osim");  // 10901
  const auto* forces = setObjects(u.model(), "ForceSet");
  REQUIRE(forces);
  const XmlElement* tri = named(*forces, "TRIlong");
  REQUIRE(tri);
  CHECK_FALSE(tri->child("MusclePointSet"));
  CHECK(tri->child("pennation_angle_at_optimal"));
  CHECK_FALSE(tri->child("pennation_angle"));
  const XmlElement* path = tri->child("GeometryPath");
  REQUIRE(path);
  CHECK(path->name() == "path");  // 40500 naming
  const XmlElement* points = path->child("PathPointSet");
  REQUIRE(points);
  const XmlElement& first = points->child("objects")->children.at(0);
  CHECK(first.tag == "PathPoint");
  CHECK(first.childText("socket_parent_frame") == "/ground");  // <body> ground </body>
  const XmlElement& second = points->child("objects")->children.at(1);
  CHECK(second.childText("socket_parent_frame") == "/bodyset/r_humerus");
  REQUIRE(path->child("PathWrapSet"));
  CHECK(path->child("PathWrapSet")->child("objects")->children.at(0).tag == "PathWrap");
}

TEST_CASE("Upgrader: 3.0 isDisabled is inverted per set; constraints and contact get sockets") {
  Upgraded u = upgradeFile("opensim-core/OpenSim/Examples/ExampleMain/OutputReference/tugOfWar_model.osim");
  XmlElement& model = u.model();
  const XmlElement& constraint = setObjects(model, "ConstraintSet")->at(0);
  CHECK(constraint.name() == "constantdistanceconstraint");
  CHECK(constraint.childText("isEnforced") == "true");  // isDisabled false
  CHECK_FALSE(constraint.child("isDisabled"));
  CHECK(constraint.childText("socket_body_1") == "/ground");
  CHECK(constraint.childText("socket_body_2") == "/bodyset/block");
  for (const XmlElement& f : *setObjects(model, "ForceSet")) {
    CHECK_FALSE(f.child("isDisabled"));
    CHECK(f.child("appliesForce"));
  }
  const XmlElement& contact = setObjects(model, "ContactGeometrySet")->at(0);
  CHECK(contact.child("socket_frame"));
  CHECK_FALSE(contact.child("body_name"));
  // 4.5's own print of the same model names the same sockets.
  Upgraded latest = upgradeFile("opensim-4.5.2-runs/tugOfWar_acc1e-6_model.osim");
  const XmlElement& c45 = setObjects(latest.model(), "ConstraintSet")->at(0);
  CHECK(c45.childText("socket_body_2") == constraint.childText("socket_body_2"));
  CHECK(numbers(c45.childText("location_body_1").value_or("")) ==
        numbers(constraint.childText("location_body_1").value_or("")));
}

TEST_CASE("Upgrader: 30501 connectors and FrameSet reach the 4.x shape") {
  Upgraded u = upgradeFile("opensim-core/OpenSim/Simulation/Test/double_pendulum.osim");
  XmlElement& model = u.model();
  CHECK_FALSE(model.child("FrameSet"));
  const XmlElement* pin2 = named(*setObjects(model, "JointSet"), "pin2");
  REQUIRE(pin2);
  CHECK_FALSE(pin2->child("connectors"));
  CHECK(pin2->childText("socket_parent_frame") == "rod1_offset");
  CHECK(frameNamed(*pin2, "rod1_offset").childText("socket_parent") == "/bodyset/rod1");
  CHECK(frameNamed(*pin2, "rod2_offset").childText("socket_parent") == "/bodyset/rod2");
  const XmlElement* pin1 = named(*setObjects(model, "JointSet"), "pin1");
  CHECK(frameNamed(*pin1, "ground_offset").childText("socket_parent") == "/ground");  // "../ground"
}

TEST_CASE("Upgrader: reverse=true swaps the joint's parent and child frames") {
  Upgraded u = upgradeFile("opensim-core/OpenSim/Simulation/SimbodyEngine/Test/double_pendulum_testReverse.osim");
  const XmlElement* pin2 = named(*setObjects(u.model(), "JointSet"), "pin2");
  REQUIRE(pin2);
  // The file declares parent rod1 and child rod2 with reverse=true.
  CHECK(pin2->childText("socket_parent_frame") == "rod2_offset");
  CHECK(pin2->childText("socket_child_frame") == "rod1_offset");
  CHECK_FALSE(pin2->child("reverse"));
  const XmlElement* pin1 = named(*setObjects(u.model(), "JointSet"), "pin1");
  CHECK(pin1->childText("socket_parent_frame") == "ground_offset");  // reverse=false: unchanged
}

TEST_CASE("Upgrader: a <defaults> block fills missing properties for that document only") {
  const std::string withDefaults =
      "<OpenSimDocument Version=\"40000\"><Model name=\"m\"><defaults>"
      "<CoordinateActuator name=\"default\"><optimal_force>300</optimal_force>"
      "<min_control>-Inf</min_control></CoordinateActuator></defaults>"
      "<ForceSet name=\"forceset\"><objects>"
      "<CoordinateActuator name=\"a\"><coordinate>q</coordinate></CoordinateActuator>"
      "<CoordinateActuator name=\"b\"><optimal_force>5</optimal_force></CoordinateActuator>"
      "</objects></ForceSet></Model></OpenSimDocument>";
  Upgraded u = upgradeText(withDefaults);
  CHECK_FALSE(u.model().child("defaults"));
  const auto& forces = *setObjects(u.model(), "ForceSet");
  CHECK(named(forces, "a")->childText("optimal_force") == "300");
  CHECK(named(forces, "a")->childText("min_control") == "-Inf");
  CHECK(named(forces, "b")->childText("optimal_force") == "5");  // given: kept
  // A second document without defaults is not affected (no process-wide prototypes).
  Upgraded other = upgradeText(
      "<OpenSimDocument Version=\"40000\"><Model><ForceSet><objects><CoordinateActuator name=\"a\"/>"
      "</objects></ForceSet></Model></OpenSimDocument>");
  CHECK_FALSE(setObjects(other.model(), "ForceSet")->at(0).child("optimal_force"));
}

TEST_CASE("Upgrader: the 3.0 arm26 upgrades to the joints and frames of the 4.0 release") {
  // The 4.0 release adds a body 'base' welded to ground at the identity; the
  // shoulder's parent is 'base' there and ground in 3.0, with the same offset.
  Upgraded old = upgradeFile("opensim-core/Applications/Analyze/tests/resources/arm26.osim");
  Upgraded released = upgradeFile("opensim-models/Models/Arm26/arm26.osim");
  const auto& oldJoints = *setObjects(old.model(), "JointSet");
  const auto& newJoints = *setObjects(released.model(), "JointSet");
  int compared = 0;
  for (const XmlElement& o : oldJoints) {
    CAPTURE(o.name());
    const XmlElement* j = named(newJoints, o.name());
    REQUIRE(j);
    ++compared;
    CHECK(o.tag == j->tag);
    for (const char* socket : {"socket_parent_frame", "socket_child_frame"}) {
      const XmlElement& a = frameNamed(o, o.childText(socket).value_or(""));
      const XmlElement& b = frameNamed(*j, j->childText(socket).value_or(""));
      if (a.childText("socket_parent") != "/ground")
        CHECK(a.childText("socket_parent") == b.childText("socket_parent"));
      checkVector(a.childText("translation").value_or(""), numbers(b.childText("translation").value_or("")));
      checkVector(a.childText("orientation").value_or(""), numbers(b.childText("orientation").value_or("")));
    }
    const XmlElement* oc = o.child("coordinates");
    const XmlElement* nc = j->child("coordinates");
    REQUIRE(oc);
    REQUIRE(nc);
    REQUIRE(oc->children.size() == nc->children.size());
    for (std::size_t i = 0; i < nc->children.size(); ++i) {
      CHECK(oc->children[i].name() == nc->children[i].name());
      checkVector(oc->children[i].childText("range").value_or(""),
                  numbers(nc->children[i].childText("range").value_or("")));
    }
  }
  CHECK(compared == 2);
  const auto& oldBodies = *setObjects(old.model(), "BodySet");
  for (const XmlElement& o : oldBodies) {
    const XmlElement* b = named(*setObjects(released.model(), "BodySet"), o.name());
    REQUIRE(b);
    checkVector(o.childText("mass").value_or(""), numbers(b->childText("mass").value_or("")));
    checkVector(o.childText("inertia").value_or(""), numbers(b->childText("inertia").value_or("")));
  }
}

TEST_CASE("Upgrader: every copied model upgrades, and its XML survives format and parse") {
  for (const auto& path : allModelFiles()) {
    CAPTURE(path.string());
    XmlDocument doc = readXmlFile(path);
    OsimWarnings warnings;
    upgradeOsimDocument(doc, warnings);
    const XmlDocument back = parseXml(formatXml(doc.root), "formatted");
    CHECK(formatXml(back.root) == formatXml(doc.root));
    const XmlElement* model = findModelElement(doc);
    REQUIRE(model);
    for (const char* gone : {"defaults", "FrameSet", "ComponentSet"}) CHECK_FALSE(model->child(gone));
    if (const auto* bodies = setObjects(*model, "BodySet"))
      for (const XmlElement& b : *bodies) {
        CHECK_FALSE(b.child("Joint"));
        CHECK_FALSE(b.child("VisibleObject"));
      }
  }
}
