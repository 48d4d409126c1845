// Every bad-input path names the component, the property (or socket) and the value.
#include <doctest/doctest.h>

#include <cmath>

#include "model/ComponentRegistry.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using namespace sinew::model::testing;

namespace {

std::unique_ptr<Body> unitBody(const std::string& name) {
  return std::make_unique<Body>(name, 1.0, Vec3::Zero(), sinew::Inertia(0.1, 0.1, 0.1));
}

}  // namespace

TEST_CASE("Validation: body mass, coordinate range, functions") {
  Model m = pendulum();
  m.updBody("bob").setName("femur_r");
  m.updJoint("pin").updProperty("frames").updListItem(1).updProperty("socket_parent").setString("/bodyset/femur_r");
  m.updBody("femur_r").setMass(-1);
  CHECK_THROWS_WITH(m.initSystem(), "Body 'femur_r': property 'mass' = -1: mass must be >= 0");
  m.updBody("femur_r").setMass(std::nan(""));
  CHECK_THROWS_WITH(m.initSystem(), "Body 'femur_r': property 'mass' = NaN: mass must be given");
  m.updBody("femur_r").setMass(1.0);
  m.updBody("femur_r").setMassCenter(Vec3(0, INFINITY, 0));
  CHECK_THROWS_WITH(m.initSystem(), "Body 'femur_r': property 'mass_center' = 0 Inf 0: must be finite");
  m.updBody("femur_r").setMassCenter(Vec3::Zero());

  m.updCoordinate("theta").setRange(1, -1);
  CHECK_THROWS_WITH(m.initSystem(), "Coordinate 'theta': property 'range' = 1 -1: min must be <= max");
  m.updCoordinate("theta").setRange(-1, 1);
  m.updCoordinate("theta").setDefaultIsPrescribed(true);
  CHECK_THROWS_WITH(m.initSystem(),
                    "Coordinate 'theta': property 'prescribed' = true: a prescribed coordinate needs a prescribed_function");
  auto spline = std::make_unique<SimmSpline>(std::vector<double>{0, 1, 2}, std::vector<double>{0, 1});
  spline->setName("f");
  m.updCoordinate("theta").setPrescribedFunction(std::move(spline));
  CHECK_THROWS_WITH(m.initSystem(), "SimmSpline 'f': property 'y' = 0 1: got 2 values, expected 3 (the size of 'x')");
  m.updCoordinate("theta").setPrescribedFunction(
      std::make_unique<PiecewiseLinearFunction>(std::vector<double>{0, 1, 1}, std::vector<double>{0, 1, 2}));
  CHECK_THROWS_WITH(m.initSystem(), doctest::Contains("PiecewiseLinearFunction (unnamed): property 'x' = 0 1 1: must be strictly increasing"));
  m.updCoordinate("theta").setPrescribedFunction(std::make_unique<GCVSpline>(3, std::vector<double>{0, 1, 2}, std::vector<double>{0, 1, 2}));
  CHECK_THROWS_WITH(m.initSystem(), doctest::Contains("GCVSpline (unnamed): property 'x' = 0 1 2: got 3 points, expected at least 6"));
  m.updCoordinate("theta").setPrescribedFunction(std::make_unique<Constant>(0.1));
  CHECK_NOTHROW(m.initSystem());
}

TEST_CASE("Validation: sockets, missing frames and the joint graph") {
  Model missing("m");
  missing.addBody(unitBody("b"));
  missing.addJoint(std::make_unique<PinJoint>("pin", "/bodyset/nope", "/bodyset/b"));
  CHECK_THROWS_WITH(missing.initSystem(),
                    "PinJoint 'pin': socket 'socket_parent_frame' = '/bodyset/nope': no such frame in the model");

  Model notFrame("m");
  notFrame.addBody(unitBody("b"));
  notFrame.addJoint(std::make_unique<PinJoint>("pin", "/jointset/pin/pin_coord_0", "/bodyset/b"));
  CHECK_THROWS_WITH(notFrame.initSystem(), doctest::Contains("names a Coordinate, not a frame"));

  Model empty("m");
  empty.addBody(unitBody("b"));
  empty.addJoint(std::make_unique<PinJoint>("pin", "", "/bodyset/b"));
  CHECK_THROWS_WITH(empty.initSystem(), "PinJoint 'pin': property 'socket_parent_frame' = '': no parent frame given");

  Model cycle("m");
  cycle.addBody(unitBody("a"));
  cycle.addBody(unitBody("b"));
  cycle.addJoint(std::make_unique<PinJoint>("ab", "/bodyset/a", "/bodyset/b"));
  cycle.addJoint(std::make_unique<PinJoint>("ba", "/bodyset/b", "/bodyset/a"));
  CHECK_THROWS_WITH(cycle.initSystem(), "PinJoint 'ab': is part of a cycle in the joint graph (ba -> ab); no joint of it leads to ground");

  Model loose("m");
  loose.addBody(unitBody("a"));
  loose.addBody(unitBody("floating"));
  loose.addJoint(std::make_unique<PinJoint>("pin", "/ground", "/bodyset/a"));
  CHECK_THROWS_WITH(loose.initSystem(),
                    "Body 'floating': has no joint connecting it to the model; add a joint (e.g. a FreeJoint to /ground)");

  Model twice("m");
  twice.addBody(unitBody("a"));
  twice.addJoint(std::make_unique<PinJoint>("first", "/ground", "/bodyset/a"));
  twice.addJoint(std::make_unique<SliderJoint>("second", "/ground", "/bodyset/a"));
  CHECK_THROWS_WITH(twice.initSystem(), doctest::Contains("SliderJoint 'second': its child Body 'a' is already the child of joint 'first'"));

  Model reversed("m");
  reversed.addBody(unitBody("a"));
  reversed.addBody(unitBody("b"));
  reversed.addJoint(std::make_unique<PinJoint>("pin", "/ground", "/bodyset/a"));
  reversed.addJoint(std::make_unique<PinJoint>("back", "/bodyset/b", "/bodyset/a"));
  CHECK_THROWS_WITH(reversed.initSystem(), doctest::Contains("PinJoint 'back': its child Body 'a' is on the ground side of the tree and its parent Body 'b' is not: reversed joints are not supported yet"));
  Model toGround("m");
  toGround.addBody(unitBody("b"));
  toGround.addJoint(std::make_unique<PinJoint>("back", "/bodyset/b", "/ground"));
  CHECK_THROWS_WITH(toGround.initSystem(), doctest::Contains("reversed joints are not supported yet"));

  Model self("m");
  self.addBody(unitBody("a"));
  self.addJoint(std::make_unique<PinJoint>("pin", "/bodyset/a", "/bodyset/a"));
  CHECK_THROWS_WITH(self.initSystem(), "PinJoint 'pin': connects Body 'a' to itself");

  Model offsetCycle("m");
  offsetCycle.addBody(unitBody("a"));
  auto& pin = offsetCycle.addJoint(std::make_unique<PinJoint>("pin", "f1", "/bodyset/a"));
  pin.addFrame(std::make_unique<PhysicalOffsetFrame>("f1", "f2", Vec3::Zero(), Vec3::Zero()));
  pin.addFrame(std::make_unique<PhysicalOffsetFrame>("f2", "f1", Vec3::Zero(), Vec3::Zero()));
  CHECK_THROWS_WITH(offsetCycle.initSystem(), doctest::Contains("the offset frames form a cycle"));

  Model blank("m");
  blank.addBody(unitBody("a"));
  auto joint = ComponentRegistry::standard().create("PinJoint");
  joint->setName("p");
  joint->updProperty("socket_parent_frame").setString("/ground");
  joint->updProperty("socket_child_frame").setString("/bodyset/a");
  blank.addJoint(std::unique_ptr<Joint>(static_cast<Joint*>(joint.release())));
  CHECK_THROWS_WITH(blank.initSystem(), "PinJoint 'p': has 0 coordinates in 'coordinates', expected 1");

  Model dup("m");
  dup.addBody(unitBody("a"));
  dup.addBody(unitBody("a"));
  CHECK_THROWS_WITH(dup.initSystem(), "Model 'm': two bodies are named 'a'; names must be unique");
  Model groundName("m");
  groundName.addBody(unitBody("ground"));
  CHECK_THROWS_WITH(groundName.initSystem(), "Model 'm': a body is named 'ground', the name of ground");

  Model ellipsoid("m");
  ellipsoid.addBody(unitBody("a"));
  ellipsoid.addJoint(std::make_unique<EllipsoidJoint>("e"));
  ellipsoid.updJoint("e").setParentFramePath("/ground");
  ellipsoid.updJoint("e").setChildFramePath("/bodyset/a");
  CHECK_THROWS_WITH(ellipsoid.initSystem(), "EllipsoidJoint 'e': property 'radii_x_y_z' = NaN NaN NaN: radii must be finite and > 0");
}

TEST_CASE("Validation: forces, actuators and constraints name their property") {
  Model m = pendulum();
  m.addForce(std::make_unique<PointToPointSpring>("spring", "/ground", Vec3::Zero(), "/bodyset/bob", Vec3::Zero(), -5, 0));
  CHECK_THROWS_WITH(m.initSystem(), "PointToPointSpring 'spring': property 'stiffness' = -5: must be >= 0");
  m.removeForce("spring");
  auto& motor = m.addForce(std::make_unique<CoordinateActuator>("nope"));
  motor.setName("motor");
  CHECK_THROWS_WITH(m.initSystem(),
                    "CoordinateActuator 'motor': property 'coordinate' = nope: no coordinate of that name in the "
                    "model; its coordinates: theta");
  m.removeForce("motor");
  auto& limit = m.addForce(std::make_unique<CoordinateLimitForce>("limit", "theta", 10, 1, 20, 1, 0.01, 1));
  (void)limit;
  CHECK_THROWS_WITH(m.initSystem(), "CoordinateLimitForce 'limit': property 'upper_limit' = 10: must be >= lower_limit");
  m.removeForce("limit");
  m.addForce(std::make_unique<ExternalForce>("grf"));
  CHECK_THROWS_WITH(m.initSystem(), "ExternalForce 'grf': property 'applied_to_body' = '': no body given");
  m.removeForce("grf");

  m.addConstraint(std::make_unique<ConstantDistanceConstraint>("rod", "/ground", Vec3::Zero(), "/bodyset/bob", Vec3::Zero(), 0.0));
  CHECK_THROWS_WITH(m.initSystem(), "ConstantDistanceConstraint 'rod': property 'constant_distance' = 0: must be > 0");
  m.removeConstraint("rod");
  m.addConstraint(std::make_unique<PointOnLineConstraint>("line", "/ground", Vec3::Zero(), Vec3::Zero(), "/bodyset/bob", Vec3::Zero()));
  CHECK_THROWS_WITH(m.initSystem(), "PointOnLineConstraint 'line': property 'line_direction_vec' = 0 0 0: must be non-zero");
  m.removeConstraint("line");
  m.addConstraint(std::make_unique<CoordinateCouplerConstraint>("couple", std::vector<std::string>{"theta"}, "nope",
                                                                std::make_unique<LinearFunction>(2.0, 0.0)));
  CHECK_THROWS_WITH(m.initSystem(), doctest::Contains("CoordinateCouplerConstraint 'couple': property 'dependent_coordinate_name' = nope: no coordinate of that name"));
  m.removeConstraint("couple");
  CHECK_NOTHROW(m.initSystem());
  CHECK_THROWS_WITH(m.removeForce("ghost"), "Model 'pendulum': has no Force named 'ghost'");
}

TEST_CASE("Validation: tolerated inertia problems become warnings, as in OpenSim") {
  Model m = pendulum();
  m.updBody("bob").setMass(0.0);
  Vec6 I;
  I << 0.1, 0.1, 0.1, 0, 0, 0;
  m.updBody("bob").setInertia(I);
  m.addBody(std::make_unique<Body>("tip", 1.0, Vec3::Zero(), sinew::Inertia(0.1, 0.1, 0.1)));
  m.addJoint(std::make_unique<WeldJoint>("weld", "/bodyset/bob", "/bodyset/tip"));
  Vec6 bad;
  bad << 1.0, 0.1, 0.1, 0, 0, 0;  // 1 > 0.1 + 0.1
  m.updBody("tip").setInertia(bad);
  CHECK_NOTHROW(m.initSystem());
  REQUIRE(m.getWarnings().size() == 2);
  CHECK(m.getWarnings()[0] == "Body 'bob': massless body with nonzero inertia; using zero inertia");
  CHECK(m.getWarnings()[1].find("Body 'tip': property 'inertia': inertia violates the triangle inequality") == 0);
  CHECK(m.getWarnings()[1].find("using a sphere of moment 0.583") != std::string::npos);
  // A clamped coordinate whose default lies outside its range is clamped with a warning.
  Model c = pendulum();
  c.updCoordinate("theta").setRange(-0.5, 0.5);
  c.updCoordinate("theta").setDefaultValue(0.8);
  c.updCoordinate("theta").setDefaultClamped(true);
  sinew::State s = c.initSystem();
  CHECK(c.getCoordinate("theta").getValue(s) == 0.5);
  CHECK(c.getWarnings().size() == 1);
}

TEST_CASE("Validation: a joint that moves only massless bodies is refused, a massless link is not") {
  Model m = pendulum();
  m.updBody("bob").setMass(0.0);
  m.updBody("bob").setInertia(sinew::Inertia(0, 0, 0));
  CHECK_THROWS_WITH(m.initSystem(), doctest::Contains("Body 'bob' and every body beyond it have zero mass and zero inertia"));

  // A massless body carrying a massive one is fine (OpenSim's models have such links).
  Model chain = pendulum();
  chain.updBody("bob").setMass(0.0);
  chain.updBody("bob").setInertia(sinew::Inertia(0, 0, 0));
  chain.addBody(unitBody("tip"));
  chain.addJoint(std::make_unique<PinJoint>("pin2", "/bodyset/bob", "/bodyset/tip"));
  sinew::State s = chain.initSystem();
  chain.getSystem().realize(s, sinew::Stage::Acceleration);
  CHECK(s.getUDot().allFinite());
}
