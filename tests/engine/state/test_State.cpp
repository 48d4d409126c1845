// The State's stage ladder: every invalidation rule of guide 5.7.3, lazy cache
// entries, and the error messages of its getters and setters.
#include <doctest/doctest.h>

#include "tests/engine/AllocationCounter.h"
#include "tests/models/TestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

// A force element that owns one of each kind of variable, so the rules can be seen.
class VariableHolder final : public ForceElement {
 public:
  VariableHolder() : ForceElement("holder") {}
  void allocate(StateLayout& layout) override {
    z = layout.addZ("holder/z", 0.5);
    instance = layout.addInstanceParameter("holder/gain", 2.0);
    discrete = layout.addDiscreteVariable({"holder/mode", Stage::Dynamics, Vector::Ones(1)});
  }
  void calcForces(const MultibodyTree&, const State&, ForceAccumulator&) const override {}
  int z = -1, instance = -1, discrete = -1;
};

struct Fixture {
  Fixture() : system(std::make_unique<System>()) {
    MultibodyTree& tree = system->updTree();
    for (const BodySpec& b : rodChain(3).bodies)
      tree.addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM, b.massProperties);
    system->addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
    holder = &system->addForce<VariableHolder>();
    system->buildSystem();
  }
  std::unique_ptr<System> system;
  VariableHolder* holder;
};

}  // namespace

TEST_CASE("realize computes every stage up to the one asked") {
  Fixture f;
  State s = f.system->makeState();
  CHECK(s.getStage() == Stage::Model);
  f.system->realize(s, Stage::Position);
  CHECK(s.getStage() == Stage::Position);
  f.system->realize(s, Stage::Report);
  CHECK(s.getStage() == Stage::Report);
}

TEST_CASE("each kind of variable backs the stage up as the guide's 5.7.3 says") {
  Fixture f;
  State s = f.system->makeState();
  auto realized = [&]() -> State& {
    f.system->realize(s, Stage::Report);
    return s;
  };
  realized().setInstanceParameter(f.holder->instance, 3.0);
  CHECK(s.getStage() == Stage::Model);
  realized().setTime(1.0);
  CHECK(s.getStage() == Stage::Instance);
  realized().updQ()[0] = 0.1;
  CHECK(s.getStage() == Stage::Time);
  realized().updU()[0] = 0.1;
  CHECK(s.getStage() == Stage::Position);
  realized().updZ()[f.holder->z] = 0.1;
  CHECK(s.getStage() == Stage::Velocity);
  realized().updDiscreteVariable(f.holder->discrete)[0] = 2.0;
  CHECK(s.getStage() == Stage::Velocity);  // declared to invalidate Dynamics
  realized().setQ(Vector::Zero(3));
  CHECK(s.getStage() == Stage::Time);
  realized().setU(Vector::Zero(3));
  CHECK(s.getStage() == Stage::Position);
  realized().setZ(Vector::Zero(1));
  CHECK(s.getStage() == Stage::Velocity);
  // A write never advances the stage.
  State fresh = f.system->makeState();
  fresh.updU()[0] = 1;
  CHECK(fresh.getStage() == Stage::Model);
}

TEST_CASE("getters say which stage they need") {
  Fixture f;
  State s = f.system->makeState();
  const MultibodyTree& tree = f.system->getTree();
  CHECK_THROWS_WITH_AS(tree.getBodyTransform(s, BodyIndex(1)),
                       doctest::Contains("requires the state realized to stage Position"),
                       std::logic_error);
  f.system->realize(s, Stage::Position);
  CHECK_THROWS_WITH_AS(tree.getBodyVelocity(s, BodyIndex(1)),
                       doctest::Contains("stage Velocity; it is at stage Position"),
                       std::logic_error);
  CHECK_THROWS_WITH_AS(s.getUDot(), doctest::Contains("call system.realize(state, Stage::Acceleration)"),
                       std::logic_error);
  CHECK_THROWS_WITH_AS(s.getQDot(), doctest::Contains("stage Velocity"), std::logic_error);
  CHECK_THROWS_WITH_AS(f.system->getAppliedForces(s), doctest::Contains("stage Dynamics"),
                       std::logic_error);
}

TEST_CASE("setters reject wrong sizes and indices") {
  Fixture f;
  State s = f.system->makeState();
  CHECK_THROWS_WITH_AS(s.setQ(Vector::Zero(7)), doctest::Contains("got 7, expected 3"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(s.setU(Vector::Zero(2)), doctest::Contains("got 2, expected 3"),
                       std::invalid_argument);
  CHECK_THROWS_AS(s.setInstanceParameter(5, 1.0), std::out_of_range);
  CHECK_THROWS_AS(s.updDiscreteVariable(-1), std::out_of_range);
}

TEST_CASE("a state from another system is refused") {
  Fixture a, b;
  State s = a.system->makeState();
  CHECK_THROWS_WITH_AS(b.system->realize(s, Stage::Position),
                       doctest::Contains("not made by this System"), std::invalid_argument);
}

TEST_CASE("the mass matrix is computed lazily, once, until q changes") {
  Fixture f;
  const MultibodyTree& tree = f.system->getTree();
  State s = f.system->makeState();
  f.system->realize(s, Stage::Position);
  CHECK(tree.getMassMatrixEvaluationCount(s) == 0);
  const Matrix M1 = tree.getMassMatrix(s);
  tree.getMassMatrix(s);
  CHECK(tree.getMassMatrixEvaluationCount(s) == 1);
  s.updU()[0] = 3;  // speeds don't change M
  f.system->realize(s, Stage::Velocity);
  tree.getMassMatrix(s);
  CHECK(tree.getMassMatrixEvaluationCount(s) == 1);
  s.updQ()[1] = 0.7;
  f.system->realize(s, Stage::Position);
  const Matrix M2 = tree.getMassMatrix(s);
  CHECK(tree.getMassMatrixEvaluationCount(s) == 2);
  CHECK((M1 - M2).norm() > 1e-3);
}

TEST_CASE("a copied state owns its cache") {
  Fixture f;
  State a = f.system->makeState();
  a.updQ()[0] = 0.3;
  f.system->realize(a, Stage::Acceleration);
  State b = a;
  CHECK(b.getStage() == Stage::Acceleration);
  CHECK(b.getUDot() == a.getUDot());
  b.updQ()[0] = -0.3;
  f.system->realize(b, Stage::Acceleration);
  CHECK(a.getUDot()[0] == doctest::Approx(-b.getUDot()[0]));
  const Vec3 pa = f.system->getTree().getBodyTransform(a, BodyIndex(2)).p();
  const Vec3 pb = f.system->getTree().getBodyTransform(b, BodyIndex(2)).p();
  CHECK(pa.x() == doctest::Approx(-pb.x()));
  CHECK(std::abs(pa.x()) > 0.1);
}

TEST_CASE("assigning a state of the same system copies in place, allocating nothing") {
  Fixture f;
  State a = f.system->makeState();
  a.updQ()[0] = 0.3;
  a.updZ()[f.holder->z] = 0.7;
  a.setInstanceParameter(f.holder->instance, 3.0);
  a.updDiscreteVariable(f.holder->discrete)[0] = 4.0;
  f.system->realize(a, Stage::Acceleration);
  State b = f.system->makeState();  // at its defaults, Model stage
  startCountingAllocations();
  b = a;
  CHECK(stopCountingAllocations() == 0);
  CHECK(b.getStage() == Stage::Acceleration);
  CHECK(b.getQ() == a.getQ());
  CHECK(b.getZ()[f.holder->z] == 0.7);
  CHECK(b.getInstanceParameter(f.holder->instance) == 3.0);
  CHECK(b.getDiscreteVariable(f.holder->discrete)[0] == 4.0);
  CHECK(b.getUDot() == a.getUDot());
  CHECK(b.isCacheEntryValid(0) == a.isCacheEntryValid(0));
  // Still two States: changing one leaves the other's variables and cache alone.
  const Vector udot = a.getUDot();
  b.updQ()[0] = -0.3;
  f.system->realize(b, Stage::Acceleration);
  CHECK(a.getQ()[0] == 0.3);
  CHECK(a.getUDot() == udot);
  CHECK(b.getUDot()[0] == doctest::Approx(-udot[0]));
  // A State of another system is copied whole.
  Fixture other;
  State c = other.system->makeState();
  c = a;
  CHECK(c.systemId() == a.systemId());
  CHECK(c.getUDot() == a.getUDot());
}

TEST_CASE("discrete variables must invalidate Instance or later") {
  StateLayout layout;
  CHECK_THROWS_WITH_AS(layout.addDiscreteVariable({"bad", Stage::Model, Vector::Zero(1)}),
                       doctest::Contains("must invalidate Instance or a later stage"),
                       std::invalid_argument);
}
