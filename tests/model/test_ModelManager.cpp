// model::Manager: the same run as the engine Manager, OpenSim 4.x state labels,
// the analyses through it, settings and errors.
#include <doctest/doctest.h>

#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "model/Manager.h"
#include "model/analyses/Kinematics.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using sinew::State;

namespace {

Model swingingDoublePendulum() {
  Model m = testing::doublePendulum();
  m.updCoordinate("q1").setDefaultValue(0.8);
  m.updCoordinate("q2").setDefaultSpeedValue(-1.0);
  return m;
}

void checkSameState(const State& a, const State& b) {
  CHECK(a.getTime() == doctest::Approx(b.getTime()).epsilon(1e-15));
  for (int i = 0; i < a.nq(); ++i) CHECK(a.getQ()[i] == doctest::Approx(b.getQ()[i]).epsilon(1e-14));
  for (int i = 0; i < a.nu(); ++i) CHECK(a.getU()[i] == doctest::Approx(b.getU()[i]).epsilon(1e-14));
}

}  // namespace

TEST_CASE("model::Manager: the engine Manager's final state with the same integrator (RK-Merson 1e-5 default)") {
  Model m = swingingDoublePendulum();
  const State s0 = m.initSystem();
  Manager manager(m);
  const State final = manager.integrate(s0, 2.0);

  sinew::RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(1e-5);
  sinew::Manager engine(m.getSystem(), integrator);
  const State expected = engine.integrate(s0, 2.0);
  checkSameState(final, expected);
  CHECK(manager.getStatistics().stepsTaken == engine.getStatistics().stepsTaken);
  CHECK(manager.getTrajectory().size() == engine.getTrajectory().size());

  // A fixed-step method at the maximum step size, reporting every 0.1 s.
  Manager fixed(m);
  fixed.setIntegratorMethod(IntegratorMethod::RungeKutta4);
  fixed.setIntegratorMaximumStepSize(0.01);
  fixed.setReportInterval(0.1);
  sinew::RungeKutta4Integrator rk4(m.getSystem(), 0.01);
  sinew::Manager engineFixed(m.getSystem(), rk4);
  engineFixed.setReportInterval(0.1);
  checkSameState(fixed.integrate(s0, 1.0), engineFixed.integrate(s0, 1.0));
  CHECK(fixed.getStateStorage().getNumRows() == 11);
}

TEST_CASE("model::Manager: the state storage has OpenSim 4.x labels, radians, every recorded step") {
  Model m = swingingDoublePendulum();
  const State s0 = m.initSystem();
  Manager manager(m);
  manager.setReportInterval(0.05);
  manager.integrate(s0, 0.5);
  const sinew::Storage& states = manager.getStateStorage();
  CHECK(states.getName() == "double_pendulum_states");
  CHECK(states.getColumnLabels() == std::vector<std::string>{"/jointset/shoulder/q1/value", "/jointset/shoulder/q1/speed",
                                                             "/jointset/elbow/q2/value", "/jointset/elbow/q2/speed"});
  CHECK_FALSE(states.isInDegrees());
  const sinew::Trajectory& tr = manager.getTrajectory();
  REQUIRE(states.getNumRows() == tr.size());
  REQUIRE(states.getNumRows() == 11);
  CHECK(states.getValue(0, 0) == doctest::Approx(0.8).epsilon(1e-15));
  CHECK(states.getValue(0, 3) == doctest::Approx(-1.0).epsilon(1e-15));
  for (int k = 0; k < tr.size(); ++k) {
    CHECK(states.getTime(k) == tr.time[size_t(k)]);
    CHECK(states.getValue(k, 2) == doctest::Approx(tr.getQ(k)[m.getCoordinate("q2").getQIndex()]).epsilon(1e-15));
  }
  CHECK(states.findCoordinateValueColumn("q2") == 2);  // io's 4.x lookup finds them

  manager.setWriteToStorage(false);
  manager.integrate(s0, 0.5);
  CHECK(manager.getStateStorage().getNumRows() == 0);
}

TEST_CASE("model::Manager: runs the model's analyses or not, settings and errors") {
  Model m = swingingDoublePendulum();
  auto& kin = m.addAnalysis(std::make_unique<Kinematics>());
  const State s0 = m.initSystem();
  Manager manager(m);
  manager.setReportInterval(0.1);
  manager.integrate(s0, 1.0);
  CHECK(kin.getStorage("q").getNumRows() == 11);
  CHECK(kin.getStorage("q").getTime(10) == doctest::Approx(1.0).epsilon(1e-15));
  manager.setPerformAnalyses(false);
  manager.integrate(s0, 0.5);
  CHECK(kin.getStorage("q").getNumRows() == 11);  // untouched

  CHECK_THROWS_WITH_AS(manager.setIntegratorAccuracy(0), "model::Manager::setIntegratorAccuracy: must be finite and > 0; got 0.000000",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(manager.setReportInterval(-1), doctest::Contains("setReportInterval: must be finite and >= 0"),
                       std::invalid_argument);
  CHECK_THROWS_AS(manager.integrate(s0, -1.0), std::invalid_argument);
  Manager fresh(m);
  CHECK_THROWS_WITH_AS(fresh.getStatistics(), doctest::Contains("no run yet"), std::logic_error);
  // A State of another build is refused.
  Model other = swingingDoublePendulum();
  CHECK_THROWS_AS(manager.integrate(other.initSystem(), 1.0), std::logic_error);
  // A step limit stops the run.
  manager.setIntegratorInternalStepLimit(3);
  manager.setIntegratorAccuracy(1e-12);
  CHECK_THROWS(manager.integrate(s0, 5.0));
}
