// Every joint kind's coordinate conventions against explicit formulas, and
// CustomJoint against the same motion built directly in the engine.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>

#include "engine/forces/Gravity.h"
#include "engine/math/LinearFunction.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/SimmSpline.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using sinew::Axis;
using sinew::Rotation;
using sinew::Transform;

namespace {

Rotation Rx(double a) { return Rotation::aboutAxis(Axis::X, a); }
Rotation Ry(double a) { return Rotation::aboutAxis(Axis::Y, a); }
Rotation Rz(double a) { return Rotation::aboutAxis(Axis::Z, a); }

const Vec3 kParentLocation(0.1, -0.2, 0.3), kParentOrientation(0.3, -0.2, 0.5);
const Vec3 kChildLocation(-0.05, 0.4, 0.02), kChildOrientation(-0.4, 0.1, 0.2);

Transform offset(const Vec3& location, const Vec3& orientation) {
  return Transform(Rx(orientation[0]) * Ry(orientation[1]) * Rz(orientation[2]), location);
}

/// A model: ground -> (offset) joint -> (offset) body.
Model oneJoint(std::unique_ptr<Joint> joint) {
  Model m("one_joint");
  m.addBody(std::make_unique<Body>("b", 1.5, Vec3(0.01, 0.02, -0.03), sinew::Inertia(0.1, 0.2, 0.15, 0.01, 0.0, -0.02)));
  joint->connect("/ground", kParentLocation, kParentOrientation, "/bodyset/b", kChildLocation, kChildOrientation);
  m.addJoint(std::move(joint));
  return m;
}

struct Case {
  std::function<std::unique_ptr<Joint>()> make;
  std::function<Transform(const std::vector<double>&)> X_FM;
};

void checkPose(const Case& c, unsigned seed) {
  Model m = oneJoint(c.make());
  sinew::State s = m.initSystem();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  std::vector<double> q(m.getNumCoordinates());
  for (int i = 0; i < m.getNumCoordinates(); ++i) m.getCoordinate(i).setValue(s, q[i] = dist(rng));
  const sinew::System& system = m.getSystem();
  system.realize(s, sinew::Stage::Position);
  const Transform X_GB = system.getTree().getBodyTransform(s, m.getBodyIndex("b"));
  const Transform expected = offset(kParentLocation, kParentOrientation) * c.X_FM(q) *
                             offset(kChildLocation, kChildOrientation).inverse();
  CHECK(X_GB.p().isApprox(expected.p(), 1e-12));
  CHECK(X_GB.R().matrix().isApprox(expected.R().matrix(), 1e-12));
}

}  // namespace

TEST_CASE("Joints: q of every kind is the q of the equivalent mobilizer (pose formulas)") {
  const Vec3 radii(0.3, 0.5, 0.7);
  std::vector<std::pair<const char*, Case>> cases = {
      {"WeldJoint", {[] { return std::make_unique<WeldJoint>("j"); }, [](auto&) { return Transform(); }}},
      {"PinJoint", {[] { return std::make_unique<PinJoint>("j"); }, [](auto& q) { return Transform(Rz(q[0]), Vec3::Zero()); }}},
      {"SliderJoint", {[] { return std::make_unique<SliderJoint>("j"); }, [](auto& q) { return Transform(Vec3(q[0], 0, 0)); }}},
      {"UniversalJoint", {[] { return std::make_unique<UniversalJoint>("j"); },
                          [](auto& q) { return Transform(Rx(q[0]) * Ry(q[1]), Vec3::Zero()); }}},
      {"PlanarJoint", {[] { return std::make_unique<PlanarJoint>("j"); },
                       [](auto& q) { return Transform(Rz(q[0]), Vec3(q[1], q[2], 0)); }}},
      {"GimbalJoint", {[] { return std::make_unique<GimbalJoint>("j"); },
                       [](auto& q) { return Transform(Rx(q[0]) * Ry(q[1]) * Rz(q[2]), Vec3::Zero()); }}},
      {"BallJoint", {[] { return std::make_unique<BallJoint>("j"); },
                     [](auto& q) { return Transform(Rx(q[0]) * Ry(q[1]) * Rz(q[2]), Vec3::Zero()); }}},
      {"FreeJoint", {[] { return std::make_unique<FreeJoint>("j"); },
                     [](auto& q) { return Transform(Rx(q[0]) * Ry(q[1]) * Rz(q[2]), Vec3(q[3], q[4], q[5])); }}},
      {"EllipsoidJoint", {[radii] {
                            auto j = std::make_unique<EllipsoidJoint>("j");
                            j->setRadii(radii);
                            return j;
                          },
                          [radii](auto& q) {
                            const Rotation R = Rx(q[0]) * Ry(q[1]) * Rz(q[2]);
                            return Transform(R, Vec3(radii.cwiseProduct(R.z())));  // Simbody's placement
                          }}},
  };
  for (const auto& [name, c] : cases) {
    CAPTURE(name);
    checkPose(c, 7);
    checkPose(c, 11);
  }
}

TEST_CASE("Joints: Ball and Free speeds are angular velocity in F, Gimbal speeds are angle rates") {
  for (const char* type : {"BallJoint", "FreeJoint", "GimbalJoint"}) {
    CAPTURE(type);
    std::unique_ptr<Joint> joint;
    if (type == std::string("BallJoint")) joint = std::make_unique<BallJoint>("j");
    else if (type == std::string("FreeJoint")) joint = std::make_unique<FreeJoint>("j");
    else joint = std::make_unique<GimbalJoint>("j");
    Model m = oneJoint(std::move(joint));
    sinew::State s = m.initSystem();
    const double q[3] = {0.3, -0.5, 0.8};
    const Vec3 u(0.7, -0.2, 1.1);
    for (int i = 0; i < 3; ++i) {
      m.getCoordinate(i).setValue(s, q[i]);
      m.getCoordinate(i).setSpeedValue(s, u[i]);
    }
    const sinew::System& system = m.getSystem();
    system.realize(s, sinew::Stage::Velocity);
    const Vec3 w_G = system.getTree().getBodyVelocity(s, m.getBodyIndex("b")).head<3>();
    const auto R_GF = offset(kParentLocation, kParentOrientation).R();
    if (type == std::string("GimbalJoint")) {
      // w_FM = x q0' + Rx y q1' + Rx Ry z q2'.
      const Vec3 w_F = Vec3::UnitX() * u[0] + Rx(q[0]) * Vec3::UnitY() * u[1] + (Rx(q[0]) * Ry(q[1])) * Vec3::UnitZ() * u[2];
      CHECK(w_G.isApprox(R_GF * w_F, 1e-12));
    } else {
      CHECK(w_G.isApprox(R_GF * u, 1e-12));
    }
    if (type == std::string("FreeJoint")) {
      CHECK(m.getCoordinate(3).getMotionType() == MotionType::Translational);
      CHECK(m.getCoordinate(0).getMotionType() == MotionType::Rotational);
    }
  }
}

TEST_CASE("CustomJoint: coupled coordinates equal the same FunctionBased motion built in the engine") {
  const std::vector<double> x{-2.0, -1.0, 0.0, 0.5, 1.5, 2.5}, y{0.00, 0.01, -0.005, 0.003, 0.02, 0.01};
  const std::vector<double> poly{0.02, -0.01, 0.4};  // 0.02 k^2 - 0.01 k + 0.4
  Model m("knee");
  m.addBody(std::make_unique<Body>("femur", 7.0, Vec3(0, -0.17, 0), sinew::Inertia(0.1, 0.03, 0.1)));
  m.addBody(std::make_unique<Body>("tibia", 3.0, Vec3(0, -0.2, 0.01), sinew::Inertia(0.04, 0.005, 0.04, 0.001, 0, 0)));
  auto& hip = m.addJoint(std::make_unique<PinJoint>("hip"));
  hip.connect("/ground", Vec3(0, 1, 0), Vec3::Zero(), "/bodyset/femur", Vec3::Zero(), Vec3::Zero());
  auto& knee = m.addJoint(std::make_unique<CustomJoint>("knee", "/bodyset/femur", "/bodyset/tibia",
                                                        std::vector<std::string>{"knee_angle", "tibia_shift"}));
  SpatialTransform& t = knee.updSpatialTransform();
  t.updAxis(0).setCoordinateNames({"knee_angle"});  // rotation1 about x: coupled, slope 0.2
  t.updAxis(0).setFunction(std::make_unique<LinearFunction>(0.2, 0.0));
  t.updAxis(2).setCoordinateNames({"knee_angle"});  // rotation3 about z: the knee angle
  t.updAxis(3).setCoordinateNames({"knee_angle"});  // translation1 (x): SimmSpline
  t.updAxis(3).setFunction(std::make_unique<SimmSpline>(x, y));
  t.updAxis(4).setCoordinateNames({"knee_angle"});  // translation2 (y): polynomial
  t.updAxis(4).setFunction(std::make_unique<PolynomialFunction>(poly));
  t.updAxis(5).setCoordinateNames({"tibia_shift"});  // translation3 (z): coupled, slope 2
  t.updAxis(5).setFunction(std::make_unique<LinearFunction>(2.0, 0.0));
  t.updAxis(5).setAxis(Vec3(0, 1, 1));
  sinew::State s = m.initSystem();
  CHECK(m.getCoordinate("knee_angle").getMotionType() == MotionType::Rotational);
  CHECK(m.getCoordinate("tibia_shift").getMotionType() == MotionType::Coupled);
  CHECK(m.getCoordinate("hip_coord_0").getMotionType() == MotionType::Rotational);

  // The same system, directly in the engine.
  sinew::System direct;
  auto& tree = direct.updTree();
  const auto femur = tree.addBody("femur", sinew::kGround, Transform(Vec3(0, 1, 0)), sinew::PinMobilizer{}, Transform(),
                                  sinew::MassProperties(7.0, Vec3(0, -0.17, 0), sinew::Inertia(0.1, 0.03, 0.1)));
  auto axes = sinew::FunctionBasedMobilizer::unitAxes();
  axes[0] = {std::make_shared<sinew::LinearFunction>(0.2, 0.0), {0}, Vec3::UnitX()};
  axes[2] = {std::make_shared<sinew::LinearFunction>(1.0, 0.0), {0}, Vec3::UnitZ()};
  axes[3] = {std::make_shared<sinew::SimmSpline>(x, y), {0}, Vec3::UnitX()};
  axes[4] = {std::make_shared<sinew::PolynomialFunction>(poly), {0}, Vec3::UnitY()};
  axes[5] = {std::make_shared<sinew::LinearFunction>(2.0, 0.0), {1}, Vec3(0, 1, 1)};
  tree.addBody("tibia", femur, Transform(), sinew::FunctionBasedMobilizer(2, axes), Transform(),
               sinew::MassProperties(3.0, Vec3(0, -0.2, 0.01), sinew::Inertia(0.04, 0.005, 0.04, 0.001, 0, 0)));
  direct.addForce<sinew::Gravity>(Vec3(0, -9.80665, 0));
  direct.buildSystem();
  sinew::State d = direct.makeState();

  const double values[3][3] = {{0.3, 1.2, 0.05}, {-0.7, -0.4, -0.02}, {0.1, 2.2, 0.1}};
  const double speeds[3] = {0.5, -1.0, 0.3};
  for (const auto& v : values) {
    for (int i = 0; i < 3; ++i) {
      m.getCoordinate(i).setValue(s, v[i]);
      m.getCoordinate(i).setSpeedValue(s, speeds[i]);
    }
    sinew::Vector q(3), u(3);
    q << v[0], v[1], v[2];
    u << speeds[0], speeds[1], speeds[2];
    d.setQ(q);
    d.setU(u);
    m.getSystem().realize(s, sinew::Stage::Acceleration);
    direct.realize(d, sinew::Stage::Acceleration);
    CHECK(s.getUDot().isApprox(d.getUDot(), 1e-12));
    const auto& Xm = m.getSystem().getTree().getBodyTransform(s, m.getBodyIndex("tibia"));
    const auto& Xd = direct.getTree().getBodyTransform(d, sinew::BodyIndex(2));
    CHECK(Xm.p().isApprox(Xd.p(), 1e-14));
  }
}

TEST_CASE("CustomJoint: translation-only axes equal a SliderJoint, an unused coordinate is an error") {
  Model custom("custom");
  custom.addBody(std::make_unique<Body>("b", 2.0, Vec3(0.1, 0, 0), sinew::Inertia(0.1, 0.1, 0.1)));
  auto& cj = custom.addJoint(std::make_unique<CustomJoint>("j", "/ground", "/bodyset/b", std::vector<std::string>{"x"}));
  cj.updSpatialTransform().updAxis(3).setCoordinateNames({"x"});
  Model slider("slider");
  slider.addBody(std::make_unique<Body>("b", 2.0, Vec3(0.1, 0, 0), sinew::Inertia(0.1, 0.1, 0.1)));
  slider.addJoint(std::make_unique<SliderJoint>("j", "/ground", "/bodyset/b"));
  custom.setGravity(Vec3(1.0, -9.8, 0.5));
  slider.setGravity(Vec3(1.0, -9.8, 0.5));
  sinew::State a = custom.initSystem(), b = slider.initSystem();
  CHECK(custom.getCoordinate("x").getMotionType() == MotionType::Translational);
  CHECK(custom.getCoordinate("x").getAccelerationValue(a) == doctest::Approx(slider.getCoordinate(0).getAccelerationValue(b)));
  CHECK(custom.getCoordinate("x").getAccelerationValue(a) == doctest::Approx(1.0));

  // Unused axes may have a zero direction (some files do); a used one may not.
  Model zeroAxis = custom;
  static_cast<CustomJoint&>(zeroAxis.updJoint("j")).updSpatialTransform().updAxis(1).setAxis(Vec3::Zero());
  sinew::State z = zeroAxis.initSystem();
  CHECK(zeroAxis.getCoordinate("x").getAccelerationValue(z) == doctest::Approx(1.0));
  static_cast<CustomJoint&>(zeroAxis.updJoint("j")).updSpatialTransform().updAxis(3).setAxis(Vec3::Zero());
  CHECK_THROWS_WITH(zeroAxis.initSystem(),
                    "CustomJoint 'j': TransformAxis 'translation1': property 'axis' = 0 0 0: must be finite and non-zero");

  Model unused = custom;
  static_cast<CustomJoint&>(unused.updJoint("j")).addCoordinate(std::make_unique<Coordinate>("spare"));
  CHECK_THROWS_WITH(unused.initSystem(),
                    doctest::Contains("CustomJoint 'j': coordinate 'spare' drives no TransformAxis of the SpatialTransform"));
  Model unknown = custom;
  static_cast<CustomJoint&>(unknown.updJoint("j")).updSpatialTransform().updAxis(4).setCoordinateNames({"nope"});
  CHECK_THROWS_WITH(unknown.initSystem(), "CustomJoint 'j': has no coordinate 'nope'; its coordinates: x");
  Model noFunction = custom;
  static_cast<CustomJoint&>(noFunction.updJoint("j")).addCoordinate(std::make_unique<Coordinate>("y"));
  static_cast<CustomJoint&>(noFunction.updJoint("j")).updSpatialTransform().updAxis(4).setCoordinateNames({"x", "y"});
  CHECK_THROWS_WITH(noFunction.initSystem(), doctest::Contains("TransformAxis 'translation2' has 2 coordinates but no function"));
}

TEST_CASE("CustomJoint: one coordinate turning one oblique axis runs as a Pin in rotated frames, with the function-based motion") {
  for (int kind = 0; kind < 2; ++kind) {  // 0: rotation (a Pin), 1: translation (a Slider)
    CAPTURE(kind);
    const Vec3 axis = Vec3(0.3, -0.5, 0.8);
    Model m("oblique");
    m.addBody(std::make_unique<Body>("arm", 2.0, Vec3(0.1, -0.3, 0.05), sinew::Inertia(0.05, 0.02, 0.04, 0.003, 0, 0)));
    auto& joint = m.addJoint(std::make_unique<CustomJoint>("j", "/ground", "/bodyset/arm", std::vector<std::string>{"angle"}));
    joint.connect("/ground", Vec3(0, 1, 0), Vec3(0.2, 0, 0.1), "/bodyset/arm", Vec3(0, 0.1, 0), Vec3(0, -0.3, 0));
    TransformAxis& moving = joint.updSpatialTransform().updAxis(kind == 0 ? 1 : 4);
    moving.setCoordinateNames({"angle"});
    moving.setAxis(axis);
    sinew::State s = m.initSystem();
    const auto armIndex = m.getBodyIndex("arm");
    const char* kindName = sinew::mobilizerKindName(m.getSystem().getTree().getBody(armIndex).mobilizer);
    CHECK(std::string(kindName) == (kind == 0 ? "Pin" : "Slider"));

    // The same joint as a function-based mobilizer, directly in the engine.
    sinew::System direct;
    auto axes = sinew::FunctionBasedMobilizer::unitAxes();
    axes[kind == 0 ? 1 : 4] = {std::make_shared<sinew::LinearFunction>(1.0, 0.0), {0}, axis};
    const Transform X_GF(sinew::Rotation::bodyFixedXYZ(Vec3(0.2, 0, 0.1)), Vec3(0, 1, 0));
    const Transform X_BM(sinew::Rotation::bodyFixedXYZ(Vec3(0, -0.3, 0)), Vec3(0, 0.1, 0));
    direct.updTree().addBody("arm", sinew::kGround, X_GF, sinew::FunctionBasedMobilizer(1, axes), X_BM,
                             sinew::MassProperties(2.0, Vec3(0.1, -0.3, 0.05), sinew::Inertia(0.05, 0.02, 0.04, 0.003, 0, 0)));
    direct.addForce<sinew::Gravity>(Vec3(0, -9.80665, 0));
    direct.buildSystem();
    sinew::State d = direct.makeState();
    for (double q : {-1.1, 0.0, 0.4, 2.0}) {
      m.getCoordinate("angle").setValue(s, q);
      m.getCoordinate("angle").setSpeedValue(s, 0.7 - q);
      sinew::Vector qd(1), ud(1);
      qd << q;
      ud << 0.7 - q;
      d.setQ(qd);
      d.setU(ud);
      m.getSystem().realize(s, sinew::Stage::Acceleration);
      direct.realize(d, sinew::Stage::Acceleration);
      CHECK(s.getUDot()[0] == doctest::Approx(d.getUDot()[0]).epsilon(1e-12));
      const auto& Xm = m.getSystem().getTree().getBodyTransform(s, armIndex);
      const auto& Xd = direct.getTree().getBodyTransform(d, sinew::BodyIndex(1));
      CHECK(Xm.p().isApprox(Xd.p(), 1e-13));
      CHECK(Xm.R().matrix().isApprox(Xd.R().matrix(), 1e-13));
    }
  }
}
