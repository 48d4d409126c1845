#include "model/Manager.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/integrators/DormandPrince54Integrator.h"
#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/integrators/SemiExplicitEulerIntegrator.h"
#include "engine/study/Manager.h"
#include "model/analyses/Analysis.h"

namespace sinew::model {
namespace {

constexpr double kDefaultFixedStep = 1e-3;

void requirePositiveSetting(const char* setting, double value, bool zeroAllowed) {
  if (std::isfinite(value) && (value > 0 || (zeroAllowed && value == 0))) return;
  throw std::invalid_argument(std::string("model::Manager::") + setting + ": must be finite and " +
                              (zeroAllowed ? ">= 0" : "> 0") + "; got " + std::to_string(value));
}

/// Feeds the engine Manager's recorded states to the analyses: begin at the first,
/// step(s, k) at the k-th after it, end at the last.
class AnalysisObserver final : public Observer {
 public:
  explicit AnalysisObserver(std::vector<Analysis*> analyses) : analyses_(std::move(analyses)) {}
  void begin(const State& s) override {
    for (Analysis* a : analyses_) a->begin(s);
    stepNumber_ = 0;
  }
  void step(const State& s) override {
    if (stepNumber_++ == 0) return;  // the initial state, recorded by begin()
    for (Analysis* a : analyses_) a->step(s, stepNumber_ - 1);
  }
  void end(const State& s) override {
    for (Analysis* a : analyses_) a->end(s);
  }

 private:
  std::vector<Analysis*> analyses_;
  int stepNumber_ = 0;
};

}  // namespace

Manager::Manager(const Model& model) : model_(model) {}

void Manager::setIntegratorAccuracy(double accuracy) {
  requirePositiveSetting("setIntegratorAccuracy", accuracy, false);
  accuracy_ = accuracy;
}
void Manager::setIntegratorMinimumStepSize(double h) {
  requirePositiveSetting("setIntegratorMinimumStepSize", h, true);
  minStep_ = h;
}
void Manager::setIntegratorMaximumStepSize(double h) {
  requirePositiveSetting("setIntegratorMaximumStepSize", h, false);
  maxStep_ = h;
}
void Manager::setIntegratorInternalStepLimit(long steps) {
  if (steps < 0)
    throw std::invalid_argument("model::Manager::setIntegratorInternalStepLimit: must be >= 0 (0: no "
                                "limit); got " + std::to_string(steps));
  stepLimit_ = steps;
}
void Manager::setReportInterval(double interval) {
  requirePositiveSetting("setReportInterval", interval, true);
  interval_ = interval;
}

std::unique_ptr<Integrator> Manager::makeIntegrator(const System& system) const {
  const double fixedStep = maxStep_ > 0 ? maxStep_ : kDefaultFixedStep;
  std::unique_ptr<Integrator> integrator;
  switch (method_) {
    case IntegratorMethod::RungeKuttaMerson:
      integrator = std::make_unique<RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorMethod::DormandPrince54:
      integrator = std::make_unique<DormandPrince54Integrator>(system);
      break;
    case IntegratorMethod::RungeKutta4:
      integrator = std::make_unique<RungeKutta4Integrator>(system, fixedStep);
      break;
    case IntegratorMethod::SemiExplicitEuler:
      integrator = std::make_unique<SemiExplicitEulerIntegrator>(system, fixedStep);
      break;
  }
  integrator->setAccuracy(accuracy_);
  if (integrator->hasErrorControl()) {
    if (maxStep_ > 0) integrator->setMaximumStepSize(maxStep_);
    if (minStep_ > 0) integrator->setMinimumStepSize(minStep_);
  }
  integrator->setMaximumNumberOfSteps(stepLimit_);
  return integrator;
}

State Manager::integrate(const State& initial, double finalTime) {
  const System& system = model_.getSystem();  // throws when never built or stale
  system.requireOwnState(initial, "model::Manager::integrate");
  integrator_ = makeIntegrator(system);
  sinew::Manager engine(system, *integrator_);
  engine.setReportInterval(interval_);
  engine.setRecordTrajectory(writeToStorage_);
  std::vector<Analysis*> analyses;
  if (performAnalyses_)
    for (int i = 0; i < model_.analyses_.size(); ++i) {
      Analysis& a = model_.analyses_.at(i);
      a.setModel(model_);
      analyses.push_back(&a);
    }
  AnalysisObserver runner(std::move(analyses));
  engine.addObserver(runner);
  for (Observer* o : observers_) engine.addObserver(*o);
  states_ = Storage();
  State final = engine.integrate(initial, finalTime);
  trajectory_ = engine.getTrajectory();
  if (writeToStorage_) states_ = makeStatesTable(model_, initial, trajectory_);
  return final;
}

const Trajectory& Manager::getTrajectory() const { return trajectory_; }

const IntegratorStatistics& Manager::getStatistics() const {
  if (!integrator_) throw std::logic_error("model::Manager::getStatistics: no run yet; call integrate() first");
  return integrator_->getStatistics();
}

// States table ---------------------------------------------------------------------------
namespace {

/// Where each column of the states table comes from.
struct Column {
  enum class Source { kQ, kU, kZ } source;
  int index;
};

/// 4.x labels: /jointset/<joint>/<coordinate>/value and /speed, then every other
/// state variable by its path.
void stateColumns(const Model& m, const State& s, std::vector<std::string>& labels,
                  std::vector<Column>& columns) {
  for (int i = 0; i < m.getNumCoordinates(); ++i) {
    const Coordinate& c = m.getCoordinate(i);
    const Joint& j = m.getJointOfCoordinate(c);
    const bool inJointSet = m.getSet("jointset").findListItem(j.getName()) != nullptr;
    const std::string path = (inJointSet ? "/jointset/" : "/") + j.getName() + "/" + c.getName();
    labels.push_back(path + "/value");
    columns.push_back({Column::Source::kQ, c.getQIndex()});
    labels.push_back(path + "/speed");
    columns.push_back({Column::Source::kU, c.getUIndex()});
  }
  for (int i = 0; i < s.nz(); ++i) {
    const std::string& name = s.getZName(i);
    labels.push_back(!name.empty() && name[0] == '/' ? name : "/" + name);
    columns.push_back({Column::Source::kZ, i});
  }
}

}  // namespace

Storage makeStatesTable(const Model& m, const State& s0, const Trajectory& trajectory) {
  std::vector<std::string> labels;
  std::vector<Column> columns;
  stateColumns(m, s0, labels, columns);
  Storage table(labels, m.getName() + "_states");
  table.reserveRows(trajectory.size());
  std::vector<double> row(columns.size());
  for (int k = 0; k < trajectory.size(); ++k) {
    const auto q = trajectory.getQ(k), u = trajectory.getU(k), z = trajectory.getZ(k);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Column& col = columns[c];
      row[c] = col.source == Column::Source::kQ   ? q[col.index]
               : col.source == Column::Source::kU ? u[col.index]
                                                  : z[col.index];
    }
    table.appendRow(trajectory.time[k], row);
  }
  return table;
}

}  // namespace sinew::model
