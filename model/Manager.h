#pragma once
// model::Manager: runs a Model forward (guide 2.11-2.12, OpenSim's Manager) and its
// analyses. Integrator settings (default Runge-Kutta-Merson at accuracy 1e-5, the
// figure OpenSim's tools use; OpenSim's bare Manager keeps Simbody's 1e-3) apply at
// the next integrate().
//
//   model::Manager manager(model);
//   manager.setIntegratorAccuracy(1e-6);
//   State final = manager.integrate(s0, 1.0);   // runs model.getAnalysis(i) too
//   manager.getStateStorage().write("run_states.sto");
//
// The states table has OpenSim 4.x labels (makeStatesTable) in radians, one row per
// recorded step (every step, or every report interval). Analyses get begin() at the
// initial state, step(s, k) at the k-th recorded state after it, end() at the final
// state (model/analyses/Analysis.h), through an engine Observer.
#include <memory>

#include "engine/integrators/Integrator.h"
#include "engine/study/Observer.h"
#include "engine/study/Trajectory.h"
#include "io/Storage.h"
#include "model/Model.h"

namespace sinew::model {

enum class IntegratorMethod { RungeKuttaMerson, DormandPrince54, RungeKutta4, SemiExplicitEuler };

class Manager {
 public:
  /// The model must outlive the Manager.
  explicit Manager(const Model& model);

  void setIntegratorMethod(IntegratorMethod method) { method_ = method; }
  IntegratorMethod getIntegratorMethod() const { return method_; }
  /// Relative accuracy of the error-controlled methods, > 0 (default 1e-5).
  void setIntegratorAccuracy(double accuracy);
  void setIntegratorMinimumStepSize(double h);
  /// Upper bound on the step; the step of the fixed-step methods (default 1e-3 for them).
  void setIntegratorMaximumStepSize(double h);
  /// Most steps before an IntegrationError; 0 (default) for no limit.
  void setIntegratorInternalStepLimit(long steps);
  /// Recording interval; 0 (default) records every step (OpenSim records every step).
  void setReportInterval(double interval);
  void setPerformAnalyses(bool perform) { performAnalyses_ = perform; }
  void setWriteToStorage(bool write) { writeToStorage_ = write; }
  /// Another observer of the run (not owned; it must outlive the runs).
  void addObserver(Observer& observer) { observers_.push_back(&observer); }

  /// Integrates from `initial` (a State of the model's current build) to finalTime,
  /// running the model's analyses; returns the final state.
  State integrate(const State& initial, double finalTime);

  /// The states of the last run (empty before; see setWriteToStorage).
  const Storage& getStateStorage() const { return states_; }
  const Trajectory& getTrajectory() const;
  /// The last run's integrator statistics (throws before the first run).
  const IntegratorStatistics& getStatistics() const;

 private:
  std::unique_ptr<Integrator> makeIntegrator(const System& system) const;

  const Model& model_;
  IntegratorMethod method_ = IntegratorMethod::RungeKuttaMerson;
  double accuracy_ = 1e-5, minStep_ = 0, maxStep_ = 0, interval_ = 0;
  long stepLimit_ = 0;
  bool performAnalyses_ = true, writeToStorage_ = true;
  std::vector<Observer*> observers_;
  std::unique_ptr<Integrator> integrator_;  // of the last run
  Trajectory trajectory_;
  Storage states_;
};

/// The states table of a run with OpenSim 4.x labels: /jointset/<joint>/<coordinate>/value
/// and /speed per coordinate (model order; "/<joint>/..." for a joint in `components`),
/// then every z variable by its path (/forceset/<muscle>/activation, ...); radians.
/// s0 is any State of the build (it names the z variables).
Storage makeStatesTable(const Model& model, const State& s0, const Trajectory& trajectory);

}  // namespace sinew::model
