// Coordinates on a built model: access by name and index, lock, clamp,
// prescribed motion, copies and the frozen structure.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using namespace sinew::model::testing;

namespace {

}  // namespace

TEST_CASE("Coordinates: get and set by name and by index map to the engine's q and u") {
  Model m = doublePendulum();
  m.updCoordinate("q2").setDefaultValue(0.25);
  m.updCoordinate("q2").setDefaultSpeedValue(-1.5);
  sinew::State s = m.initSystem();
  CHECK(m.getNumCoordinates() == 2);
  CHECK(&m.getCoordinate(1) == &m.getCoordinate("q2"));
  CHECK(&m.getCoordinate("/jointset/elbow/q2") == &m.getCoordinate("q2"));
  CHECK(m.getCoordinate("q2").getValue(s) == 0.25);
  CHECK(m.getCoordinate("q2").getSpeedValue(s) == -1.5);
  m.getCoordinate(0).setValue(s, 0.7);
  m.getCoordinate(0).setSpeedValue(s, 0.1);
  CHECK(s.getQ()[m.getCoordinate("q1").getQIndex()] == 0.7);
  CHECK(s.getU()[m.getCoordinate("q1").getUIndex()] == 0.1);
  CHECK(m.getCoordinate("q1").getMotionType() == MotionType::Rotational);
  CHECK_THROWS_WITH(m.getCoordinate("q3"), "Model 'double_pendulum': has no coordinate named 'q3'; its coordinates: q1, q2");
  CHECK_THROWS_WITH(m.getCoordinate(2), doctest::Contains("coordinate index 2 out of range; the model has 2"));
  CHECK(m.getJointOfCoordinate(m.getCoordinate("q2")).getName() == "elbow");
}

TEST_CASE("Coordinates: a locked coordinate does not move under gravity, unlocking frees it") {
  Model m = doublePendulum();
  sinew::State s = m.initSystem();
  const Coordinate& q1 = m.getCoordinate("q1");
  const Coordinate& q2 = m.getCoordinate("q2");
  q1.setValue(s, 0.5);
  q2.setValue(s, 0.3);
  q1.setLocked(s, true);
  CHECK(q1.getLocked(s));
  CHECK(std::abs(q1.getAccelerationValue(s)) < 1e-10);
  CHECK_THROWS_WITH(q1.setValue(s, 0.1), doctest::Contains("the coordinate is locked; unlock it first"));
  const sinew::State later = integrate(m, s, 1.0, 1e-9);
  CHECK(q1.getValue(later) == doctest::Approx(0.5).epsilon(1e-8));
  CHECK(std::abs(q2.getValue(later) - 0.3) > 0.05);  // the elbow swings
  q1.setLocked(s, false);
  CHECK(q1.getAccelerationValue(s) < -0.5);  // it falls back toward 0
  // Locked by default (property), at the default value.
  Model lockedModel = doublePendulum();
  lockedModel.updCoordinate("q1").setDefaultLocked(true);
  lockedModel.updCoordinate("q1").setDefaultValue(0.2);
  sinew::State ls = lockedModel.initSystem();
  CHECK(lockedModel.getCoordinate("q1").getLocked(ls));
  CHECK(lockedModel.getCoordinate("q1").getValue(integrate(lockedModel, ls, 0.5, 1e-9)) == doctest::Approx(0.2).epsilon(1e-8));
}

TEST_CASE("Coordinates: a clamped coordinate stops at its range") {
  Model m = pendulum();
  m.updCoordinate("theta").setRange(-0.1, 0.3);
  m.updCoordinate("theta").setDefaultClamped(true);
  sinew::State s = m.initSystem();
  const Coordinate& theta = m.getCoordinate("theta");
  CHECK(theta.getClamped(s));
  theta.setValue(s, 0.25);
  // Released at 0.25 it swings toward -0.25 but is stopped at -0.1.
  double lowest = 1;
  sinew::RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(1e-7);
  integrator.initialize(s);
  for (int k = 1; k <= 40; ++k) lowest = std::min(lowest, theta.getValue(integrator.stepTo(0.05 * k, 2.0)));
  CHECK(lowest >= -0.1 - 1e-9);
  CHECK(lowest < -0.09);
  // Unclamped it goes past.
  theta.setClamped(s, false);
  sinew::RungeKuttaMersonIntegrator free(m.getSystem());
  free.setAccuracy(1e-7);
  free.initialize(s);
  lowest = 1;
  for (int k = 1; k <= 40; ++k) lowest = std::min(lowest, theta.getValue(free.stepTo(0.05 * k, 2.0)));
  CHECK(lowest < -0.2);
}

TEST_CASE("Coordinates: a prescribed coordinate follows its function") {
  Model m = doublePendulum();
  Coordinate& q1 = m.updCoordinate("q1");
  q1.setPrescribedFunction(std::make_unique<Sine>(0.3, 2.0, 0.0, 0.1));
  q1.setDefaultIsPrescribed(true);
  sinew::State s = m.initSystem();
  const Coordinate& c = m.getCoordinate("q1");
  CHECK(c.isPrescribed(s));
  CHECK(c.getValue(s) == doctest::Approx(0.1).epsilon(1e-9));  // assembled at t = 0
  CHECK(c.getSpeedValue(s) == doctest::Approx(0.6).epsilon(1e-9));  // projected: f'(0) = 0.3 * 2
  const sinew::State later = integrate(m, s, 0.8, 1e-9);
  CHECK(c.getValue(later) == doctest::Approx(0.1 + 0.3 * std::sin(1.6)).epsilon(1e-7));
  CHECK(c.getSpeedValue(later) == doctest::Approx(0.6 * std::cos(1.6)).epsilon(1e-6));
  c.setIsPrescribed(s, false);
  CHECK_FALSE(c.isPrescribed(s));
  CHECK_THROWS_WITH(m.getCoordinate("q2").setIsPrescribed(s, true),
                    doctest::Contains("no prescribed_function was given before initSystem()"));
}

TEST_CASE("Model copy: components copied, the built system not, both build") {
  Model original = doublePendulum();
  sinew::State s = original.initSystem();
  Model copy = original;
  CHECK_FALSE(copy.isSystemCurrent());
  CHECK_THROWS_WITH(copy.getCoordinate("q1").getValue(s), doctest::Contains("not part of a built model; call Model::initSystem() first"));
  copy.updBody("link2").setMass(2.0);
  sinew::State c = copy.initSystem();
  CHECK(original.getBody("link2").getMass() == 0.5);
  for (const char* q : {"q1", "q2"}) {
    original.getCoordinate(q).setValue(s, 0.3);
    copy.getCoordinate(q).setValue(c, 0.3);
  }
  CHECK(original.getCoordinate("q1").getAccelerationValue(s) !=
        doctest::Approx(copy.getCoordinate("q1").getAccelerationValue(c)));
  // A State of one model is refused by the other.
  CHECK_THROWS_WITH(copy.getCoordinate("q1").getValue(s), doctest::Contains("not made by this System"));
  Model assigned;
  assigned = copy;
  CHECK(assigned.getBody("link2").getMass() == 2.0);
  CHECK_NOTHROW(assigned.initSystem());
}

TEST_CASE("Model: structure is frozen after initSystem until the next initSystem") {
  Model m = pendulum();
  sinew::State s = m.initSystem();
  CHECK(m.isSystemCurrent());
  m.addBody(std::make_unique<Body>("extra", 1.0, Vec3::Zero(), sinew::Inertia(1, 1, 1)));
  CHECK_FALSE(m.isSystemCurrent());
  CHECK_THROWS_WITH(m.getCoordinate("theta").getValue(s),
                    "Coordinate 'theta'::getValue: model 'pendulum' changed structurally after initSystem() "
                    "(added body 'extra'); call initSystem() again and use the State it returns");
  CHECK_THROWS_WITH(m.getSystem(), doctest::Contains("changed structurally after initSystem() (added body 'extra')"));
  auto& j = m.addJoint(std::make_unique<WeldJoint>("weld", "/bodyset/bob", "/bodyset/extra"));
  (void)j;
  sinew::State fresh = m.initSystem();
  CHECK(m.getCoordinate("theta").getValue(fresh) == 0.0);
  CHECK_THROWS_WITH(m.getCoordinate("theta").getValue(s), doctest::Contains("not made by this System"));
}

TEST_CASE("Actuators: controls per State drive CoordinateActuator, PointActuator, TorqueActuator") {
  Model m = pendulum(2.0, 0.7, 0.05);
  m.setGravity(Vec3::Zero());
  auto& motor = m.addForce(std::make_unique<CoordinateActuator>("theta"));
  motor.setName("motor");
  motor.setOptimalForce(10.0);
  sinew::State s = m.initSystem();
  const double IO = 0.05 + 2.0 * 0.49;
  CHECK(motor.getControl(s) == 0.0);
  motor.setControl(s, 0.3);
  CHECK(m.getCoordinate("theta").getAccelerationValue(s) == doctest::Approx(3.0 / IO).epsilon(1e-12));
  sinew::State other = s;
  motor.setControl(other, -1.0);
  CHECK(motor.getControl(s) == 0.3);
  CHECK(m.getActuators().size() == 1);

  // A point force along ground x at the bob (0.7 below the pin) and a torque.
  Model p = pendulum(2.0, 0.7, 0.05);
  p.setGravity(Vec3::Zero());
  auto& push = p.addForce(std::make_unique<PointActuator>("bob"));
  push.setName("push");
  push.setForceIsGlobal(true);
  push.setOptimalForce(4.0);
  auto& twist = p.addForce(std::make_unique<TorqueActuator>("bob", "ground", Vec3(0, 0, 2)));
  twist.setName("twist");
  sinew::State ps = p.initSystem();
  push.setControl(ps, 1.0);
  // Torque about the pin of +x force at (0, -0.7): r x f = (0,-0.7,0) x (4,0,0) = (0,0,2.8).
  CHECK(p.getCoordinate("theta").getAccelerationValue(ps) == doctest::Approx(2.8 / IO).epsilon(1e-12));
  push.setControl(ps, 0.0);
  twist.setControl(ps, 0.5);  // axis normalized: 0.5 N m about z
  CHECK(p.getCoordinate("theta").getAccelerationValue(ps) == doctest::Approx(0.5 / IO).epsilon(1e-12));
}

TEST_CASE("Model: bodies and joints placed directly in components (4.6 style) resolve by /name") {
  Model m("hanging");
  m.addComponent(std::make_unique<Body>("body", 0.5, Vec3::Zero(), sinew::Inertia(0.01, 0.01, 0.01)));
  auto slider = std::make_unique<SliderJoint>("slider", "/ground", "/body");
  m.addComponent(std::move(slider));
  CHECK(m.getNumBodies() == 1);
  CHECK(m.getNumJoints() == 1);
  sinew::State s = m.initSystem();
  // The slider's X is ground's X: gravity (along -Y) does not move it.
  CHECK(m.getCoordinate("slider_coord_0").getAccelerationValue(s) == 0.0);
  CHECK(m.getCoordinate("slider_coord_0").getMotionType() == MotionType::Translational);
}
