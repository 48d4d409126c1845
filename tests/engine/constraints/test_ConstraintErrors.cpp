// Every error path of the constraints, checked by its message.
#include <doctest/doctest.h>

#include "tests/engine/constraints/ConstraintTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

// A one-argument function with first derivatives only.
class FirstOrderOnly final : public ScalarFunction {
 public:
  int maxDerivativeOrder() const override { return 1; }
  double value(double x) const override { return x; }
  double derivative(int, double) const override { return 1; }
  std::unique_ptr<Function> clone() const override { return std::make_unique<FirstOrderOnly>(); }
  const char* typeName() const override { return "FirstOrderOnly"; }
};

// A system of a pin body "arm" and a free body "block", not yet built.
struct Scene {
  System system;
  BodyIndex arm, block;
  Scene() {
    arm = system.updTree().addBody("arm", kGround, Transform(), PinMobilizer{}, Transform(),
                                   unitRod());
    block = system.updTree().addBody("block", kGround, Transform(), FreeMobilizer{}, Transform(),
                                     unitRod());
  }
};

template <class C, class... Args>
void checkBuildFails(const std::string& message, Args&&... args) {
  Scene scene;
  scene.system.addConstraint<C>(std::forward<Args>(args)...);
  CHECK_THROWS_WITH_AS(scene.system.buildSystem(), doctest::Contains(message.c_str()),
                       std::invalid_argument);
}

}  // namespace

TEST_CASE("station constraints refuse bad bodies and geometry") {
  checkBuildFails<BallConstraint>("Ball constraint 'b' connects body 'arm' to itself", "b",
                                  BodyIndex(1), Vec3::Zero(), BodyIndex(1), Vec3::Zero());
  checkBuildFails<BallConstraint>(
      "Ball constraint 'b' has an unknown second body index 7; expected 0 (ground) to 2", "b",
      BodyIndex(1), Vec3::Zero(), BodyIndex(7), Vec3::Zero());
  checkBuildFails<WeldConstraint>("Weld constraint 'w' has an unknown first body index -1", "w",
                                  BodyIndex(-1), Transform(), BodyIndex(1), Transform());
  checkBuildFails<PointInPlaneConstraint>(
      "PointInPlane constraint 'p' has the same plane and follower body 'block'", "p",
      BodyIndex(2), Vec3(0, 1, 0), 0.0, BodyIndex(2), Vec3::Zero());
  checkBuildFails<PointOnLineConstraint>(
      "PointOnLine constraint 'l' has an unknown follower body index 3", "l", kGround,
      Vec3(1, 0, 0), Vec3::Zero(), BodyIndex(3), Vec3::Zero());
  checkBuildFails<RodConstraint>("Rod constraint 'r' connects body 'block' to itself", "r",
                                 BodyIndex(2), Vec3::Zero(), BodyIndex(2), Vec3(1, 0, 0), 1.0);
  checkBuildFails<NoSlip1DConstraint>(
      "NoSlip1D constraint 'n' has body 'ground' on both sides of the contact", "n", BodyIndex(1),
      Vec3::Zero(), Vec3(1, 0, 0), kGround, kGround);
  checkBuildFails<NoSlip1DConstraint>("NoSlip1D constraint 'n' has an unknown case body index 5",
                                      "n", BodyIndex(5), Vec3::Zero(), Vec3(1, 0, 0), kGround,
                                      BodyIndex(1));
  CHECK_THROWS_WITH_AS(RodConstraint("r", kGround, Vec3::Zero(), BodyIndex(1), Vec3::Zero(), 0.0),
                       doctest::Contains("Rod constraint 'r' needs a positive, finite length; got 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      PointInPlaneConstraint("p", kGround, Vec3::Zero(), 0.0, BodyIndex(1), Vec3::Zero()),
      doctest::Contains("PointInPlane constraint 'p' needs a non-zero, finite plane normal; got (0 0 0)"),
      std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      PointOnLineConstraint("l", kGround, Vec3::Zero(), Vec3::Zero(), BodyIndex(1), Vec3::Zero()),
      doctest::Contains("needs a non-zero, finite line direction"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(NoSlip1DConstraint("n", kGround, Vec3::Zero(), Vec3::Zero(), kGround,
                                          BodyIndex(1)),
                       doctest::Contains("needs a non-zero, finite no-slip direction"),
                       std::invalid_argument);
}

TEST_CASE("coordinate constraints refuse bad coordinates and functions") {
  const auto linear = std::make_shared<LinearFunction>(2.0, 0.0);
  checkBuildFails<CoordinateCouplerConstraint>(
      "CoordinateCoupler constraint 'c' refers to coordinate 1 of body 'block', a quaternion "
      "component of its Free mobilizer",
      "c", linear, std::vector<CoordinateId>{{BodyIndex(2), 1}}, CoordinateId{BodyIndex(1), 0});
  checkBuildFails<CoordinateCouplerConstraint>(
      "refers to coordinate 3 of body 'arm', whose Pin mobilizer has 1 coordinates; expected 0 to 0",
      "c", linear, std::vector<CoordinateId>{{BodyIndex(1), 3}}, CoordinateId{BodyIndex(2), 5});
  checkBuildFails<CoordinateCouplerConstraint>(
      "uses coordinate 0 of body 'arm' as both dependent and independent", "c", linear,
      std::vector<CoordinateId>{{BodyIndex(1), 0}}, CoordinateId{BodyIndex(1), 0});
  checkBuildFails<PrescribedMotionConstraint>(
      "PrescribedMotion constraint 'p' has an unknown coordinate body index 0; expected 1 to 2 "
      "(ground has no coordinates)",
      "p", linear, kGround, 0);
  checkBuildFails<ConstantSpeedConstraint>(
      "ConstantSpeed constraint 's' refers to speed 6 of body 'block', whose Free mobilizer has 6 "
      "speeds; expected 0 to 5",
      "s", BodyIndex(2), 6, 1.0);
  checkBuildFails<CoordinateLock>("CoordinateLock constraint 'k' refers to coordinate 0 of body "
                                  "'block', a quaternion component",
                                  "k", BodyIndex(2), 0);
  checkBuildFails<CoordinateClamp>("CoordinateClamp constraint 'r' refers to coordinate 2", "r",
                                   BodyIndex(1), 2, -1.0, 1.0);
  CHECK_THROWS_WITH_AS(
      CoordinateCouplerConstraint("c", nullptr, {{BodyIndex(1), 0}}, CoordinateId{BodyIndex(2), 4}),
      doctest::Contains("CoordinateCoupler constraint 'c' needs a function; got none"),
      std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      CoordinateCouplerConstraint("c", linear, {{BodyIndex(1), 0}, {BodyIndex(2), 4}},
                                  CoordinateId{BodyIndex(2), 5}),
      doctest::Contains("has a LinearFunction of 1 arguments; got 2 independent coordinates"),
      std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      CoordinateCouplerConstraint("c", linear, {}, CoordinateId{BodyIndex(2), 5}),
      doctest::Contains("needs 1 to 6 independent coordinates; got 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      CoordinateCouplerConstraint("c", std::make_shared<FirstOrderOnly>(), {{BodyIndex(1), 0}},
                                  CoordinateId{BodyIndex(2), 5}),
      doctest::Contains("needs a function with derivatives to order 2; its FirstOrderOnly has order 1"),
      std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      PrescribedMotionConstraint("p", std::make_shared<LinearCombination>(std::vector<double>{1, 1}),
                                 BodyIndex(1), 0),
      doctest::Contains("needs a function of time alone; its LinearCombination takes 2 arguments"),
      std::invalid_argument);
  CHECK_THROWS_WITH_AS(PrescribedMotionConstraint("p", nullptr, BodyIndex(1), 0),
                       doctest::Contains("needs a function of time; got none"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(ConstantSpeedConstraint("s", BodyIndex(1), 0, NAN),
                       doctest::Contains("needs a finite speed; got nan"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(CoordinateClamp("r", BodyIndex(1), 0, 1.0, -1.0),
                       doctest::Contains("CoordinateClamp constraint 'r' needs min <= max; got min 1, max -1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(CoordinateLock("k", BodyIndex(1), 0, INFINITY),
                       doctest::Contains("needs a finite default value; got inf"),
                       std::invalid_argument);
}

TEST_CASE("the System refuses misuse of constraints") {
  Scene scene;
  System& system = scene.system;
  const auto& lock = system.addConstraint<CoordinateLock>("k", scene.arm, 0);
  CHECK_THROWS_WITH_AS(system.addConstraint<CoordinateLock>("k", scene.arm, 0),
                       doctest::Contains("a constraint named 'k' already exists"),
                       std::invalid_argument);
  State none;
  CHECK_THROWS_WITH_AS(lock.isLocked(none),
                       doctest::Contains("CoordinateLock constraint 'k' is not part of a built System"),
                       std::invalid_argument);
  system.buildSystem();
  CHECK_THROWS_WITH_AS(system.addConstraint<BallConstraint>("b", scene.arm, Vec3::Zero(), kGround,
                                                            Vec3::Zero()),
                       doctest::Contains("cannot add constraint 'b'; the system is already built"),
                       std::logic_error);
  State s = system.makeState();
  CHECK_THROWS_WITH_AS(lock.lock(s, NAN), doctest::Contains("cannot lock at a non-finite value"),
                       std::invalid_argument);
  const ConstraintSet& cs = system.getConstraints();
  CHECK_THROWS_WITH_AS(cs.findIndex("loop"),
                       doctest::Contains("no constraint named 'loop'; known constraints: k"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(cs.getForces(s, 0),
                       doctest::Contains("ConstraintSet::getForces requires the state realized to "
                                         "stage Acceleration"),
                       std::logic_error);
  Vector perr;
  CHECK_THROWS_WITH_AS(cs.calcPositionErrors(s, perr),
                       doctest::Contains("requires the state realized to stage Position"),
                       std::logic_error);
  system.realize(s, Stage::Velocity);
  Vector aerr;
  CHECK_THROWS_WITH_AS(cs.calcAccelerationErrors(s, Vector::Zero(2), aerr),
                       doctest::Contains("udot has the wrong size; got 2, expected 7"),
                       std::invalid_argument);
  CHECK_THROWS_AS(cs.get(3), std::out_of_range);
  FourBar other = makeFourBar();
  State foreign = other.system->makeState();
  CHECK_THROWS_WITH_AS(system.projectQ(foreign, 1e-8),
                       doctest::Contains("System::projectQ: the State was not made by this System"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(system.assemble(foreign),
                       doctest::Contains("System::assemble: the State was not made by this System"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(system.assemble(s, NAN),
                       doctest::Contains("System::assemble: the constraint tolerance must be "
                                         "positive and finite; got nan"),
                       std::invalid_argument);
}
