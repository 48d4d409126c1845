// Manager: trajectories at every step and at an interval, observers, runs from any
// start time, failures mid-run, and many Managers on many threads over one System.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "tests/engine/integrators/IntegratorTestModels.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

class CountingObserver final : public Observer {
 public:
  void begin(const State& s) override {
    ++begins;
    tBegin = s.getTime();
  }
  void step(const State& s) override {
    ++steps;
    times.push_back(s.getTime());
  }
  void end(const State& s) override {
    ++ends;
    tEnd = s.getTime();
  }
  int begins = 0, steps = 0, ends = 0;
  double tBegin = -1, tEnd = -1;
  std::vector<double> times;
};

struct RunResult {
  Trajectory trajectory;
  Vector q, u;
  IntegratorStatistics statistics;
};

RunResult runChain(const System& system, double q0, double interval) {
  RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(1e-5);
  Manager manager(system, integ);
  manager.setReportInterval(interval);
  const State final = manager.integrate(chainState(system, q0), 3.0);
  return {manager.getTrajectory(), final.getQ(), final.getU(), manager.getStatistics()};
}

}  // namespace

TEST_CASE("the Manager records every step by default") {
  const auto system = buildSystem(rodChain(4));
  RungeKuttaMersonIntegrator integ(*system);
  Manager manager(*system, integ);
  CountingObserver observer;
  manager.addObserver(observer);
  const State final = manager.integrate(chainState(*system, 0.5), 2.0);
  const Trajectory& tr = manager.getTrajectory();
  CHECK(final.getTime() == 2.0);
  CHECK(tr.size() == manager.getStatistics().stepsTaken + 1);
  CHECK(tr.time.front() == 0.0);
  CHECK(tr.time.back() == 2.0);
  for (int i = 1; i < tr.size(); ++i) CHECK(tr.time[i] > tr.time[i - 1]);
  CHECK(tr.q.size() == static_cast<std::size_t>(tr.size() * 4));
  CHECK(tr.getQ(tr.size() - 1) == final.getQ());
  CHECK(tr.getU(0) == Vector::Zero(4));
  CHECK(observer.begins == 1);
  CHECK(observer.tBegin == 0.0);
  CHECK(observer.steps == tr.size());
  CHECK(observer.ends == 1);
  CHECK(observer.tEnd == 2.0);
  CHECK(observer.times == tr.time);
}

TEST_CASE("the Manager records at a fixed interval without changing the result") {
  const auto system = buildSystem(rodChain(4));
  const RunResult everyStep = runChain(*system, 0.5, 0.0);
  const RunResult interval = runChain(*system, 0.5, 0.1);
  CHECK(interval.trajectory.size() == 31);
  for (int k = 0; k <= 30; ++k) CHECK(interval.trajectory.time[k] == 0.1 * k);
  CHECK(interval.trajectory.time.back() == 3.0);
  CHECK(everyStep.q == interval.q);
  CHECK(everyStep.u == interval.u);
  CHECK(everyStep.statistics.stepsTaken == interval.statistics.stepsTaken);
  CHECK(everyStep.statistics.derivativeEvaluations == interval.statistics.derivativeEvaluations);
  // An interval that does not divide the span: the last report is the final time.
  const RunResult uneven = runChain(*system, 0.5, 0.7);
  CHECK(uneven.trajectory.time == std::vector<double>{0, 0.7, 1.4, 0.7 * 3, 2.8, 3.0});
  CHECK(uneven.q == everyStep.q);
}

TEST_CASE("the Manager starts from the state's time and calls every observer") {
  const auto system = buildSystem(rodChain(2));
  State s = chainState(*system, 0.3);
  s.setTime(2.0);
  RungeKuttaMersonIntegrator integ(*system);
  Manager manager(*system, integ);
  manager.setReportInterval(0.25);
  manager.setRecordTrajectory(false);
  struct Observed final : Observer {
    void begin(const State& st) override { times.push_back(-st.getTime()); }
    void step(const State& st) override { times.push_back(st.getTime()); }
    void end(const State& st) override { times.push_back(-10 - st.getTime()); }
    std::vector<double> times;
  } observer;
  manager.addObserver(observer);
  const State final = manager.integrate(s, 3.0);
  CHECK(final.getTime() == 3.0);
  CHECK(manager.getTrajectory().empty());
  CHECK(observer.times == std::vector<double>{-2.0, 2.0, 2.25, 2.5, 2.75, 3.0, -13.0});
  CHECK_THROWS_WITH_AS(manager.integrate(s, 1.0), doctest::Contains("is before the initial time"),
                       std::invalid_argument);
  CHECK_THROWS_AS(manager.setReportInterval(-1), std::invalid_argument);
  const auto other = buildSystem(rodChain(2));
  CHECK_THROWS_WITH_AS(Manager(*other, integ), doctest::Contains("made for another System"),
                       std::invalid_argument);
}

TEST_CASE("a failing run keeps what was recorded before the failure") {
  const auto system = combWithNaN(5, 3, 1.25);
  RungeKuttaMersonIntegrator integ(*system);
  Manager manager(*system, integ);
  manager.setReportInterval(0.5);
  CHECK_THROWS_WITH_AS(manager.integrate(chainState(*system, 0.5), 2.0),
                       doctest::Contains("u[3] (body 'rod4', mobility 0) is NaN"), IntegrationError);
  CHECK(manager.getTrajectory().time == std::vector<double>{0, 0.5, 1.0});
}

TEST_CASE("many Managers on many threads over one System match sequential runs bitwise") {
  const auto system = buildSystem(rodChain(6));
  constexpr int kRuns = 8;
  std::vector<RunResult> sequential;
  for (int i = 0; i < kRuns; ++i) sequential.push_back(runChain(*system, 0.2 + 0.05 * i, i % 2 ? 0.1 : 0));

  std::vector<RunResult> parallel(kRuns);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = t; i < kRuns; i += 4) parallel[i] = runChain(*system, 0.2 + 0.05 * i, i % 2 ? 0.1 : 0);
    });
  for (std::thread& th : threads) th.join();

  for (int i = 0; i < kRuns; ++i) {
    CAPTURE(i);
    CHECK(parallel[i].trajectory.time == sequential[i].trajectory.time);
    CHECK(parallel[i].trajectory.q == sequential[i].trajectory.q);
    CHECK(parallel[i].trajectory.u == sequential[i].trajectory.u);
    CHECK(parallel[i].q == sequential[i].q);
    CHECK(parallel[i].statistics.derivativeEvaluations ==
          sequential[i].statistics.derivativeEvaluations);
  }
  CHECK(sequential[0].q != sequential[1].q);
}
