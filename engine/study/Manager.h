#pragma once
// Manager: runs a simulation (guide 2.11-2.12). From any State, at its time t0, to a
// final time tf, with an Integrator; records the trajectory (time, q, u, z) at every
// step or every reporting interval, calls the observers at each recorded time, and
// returns the final state; the integrator's statistics tell the cost.
//
//   RungeKuttaMersonIntegrator integ(system);
//   integ.setAccuracy(1e-5);
//   Manager manager(system, integ);
//   manager.setReportInterval(0.01);
//   const State& final = manager.integrate(s0, 10.0);  // the integrator's state
//   const Trajectory& trajectory = manager.getTrajectory();
//
// Recorded times: t0, then with an interval dt > 0, t0 + k dt for every k with
// t0 + k dt < tf (computed by multiplication, so no drift), then tf; with dt = 0
// (the default) the end of every step. Reporting never changes the step sequence
// (Integrator.h), so the final state is the same, bit for bit, at any interval.
//
// Threads: the System is const and shared; a Manager and its Integrator are one
// simulation's. Many Manager/Integrator pairs on many threads over one System give
// exactly the results of running them one after another.
#include <vector>

#include "engine/integrators/Integrator.h"
#include "engine/study/Observer.h"
#include "engine/study/Trajectory.h"

namespace sinew {

class Manager {
 public:
  /// Throws std::invalid_argument when the integrator belongs to another System.
  Manager(const System& system, Integrator& integrator);

  /// Recording interval in time; 0 (default) records at every step.
  void setReportInterval(double interval);
  double getReportInterval() const { return interval_; }
  /// Record the trajectory (default true); observers are called either way.
  void setRecordTrajectory(bool record) { record_ = record; }
  /// Adds an observer (not owned; it must outlive the runs).
  void addObserver(Observer& observer) { observers_.push_back(&observer); }

  /// Integrates from `initial` (made by this System; at its time t0) to finalTime >= t0
  /// and returns the final state, the integrator's own (as OpenSim's Manager does):
  /// valid until the integrator runs again; copy it to keep it. Initializes the
  /// integrator, so its statistics are this run's. An IntegrationError propagates
  /// after the trajectory and observers have received everything recorded before it.
  const State& integrate(const State& initial, double finalTime);

  const Trajectory& getTrajectory() const { return trajectory_; }
  const IntegratorStatistics& getStatistics() const { return integrator_.getStatistics(); }
  Integrator& updIntegrator() { return integrator_; }

 private:
  void record(const State& s);

  const System& system_;
  Integrator& integrator_;
  double interval_ = 0;
  bool record_ = true;
  std::vector<Observer*> observers_;
  Trajectory trajectory_;
};

}  // namespace sinew
