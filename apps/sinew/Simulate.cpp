// sinew simulate: forward simulation from the model's default state, written as a
// .sto table with OpenSim 4.x state labels (radians), and a summary on stdout.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/sinew/Commands.h"
#include "apps/sinew/ModelFile.h"
#include "apps/sinew/ProgressObserver.h"
#include "engine/integrators/DormandPrince54Integrator.h"
#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "io/Storage.h"

namespace sinew::cli {
namespace {

constexpr double kDefaultFixedStep = 1e-3;

std::unique_ptr<Integrator> makeIntegrator(const System& system, const SimulateOptions& o) {
  std::unique_ptr<Integrator> integrator;
  switch (o.integrator) {
    case IntegratorKind::kRungeKuttaMerson:
      integrator = std::make_unique<RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::kDormandPrince5:
      integrator = std::make_unique<DormandPrince54Integrator>(system);
      break;
    case IntegratorKind::kRungeKutta4:
      integrator = std::make_unique<RungeKutta4Integrator>(
          system, o.stepSize > 0 ? o.stepSize : kDefaultFixedStep);
      break;
  }
  integrator->setAccuracy(o.accuracy);
  if (o.stepSize > 0 && o.integrator != IntegratorKind::kRungeKutta4)
    integrator->setMaximumStepSize(o.stepSize);
  return integrator;
}

/// Where each column of the states table comes from.
struct Column {
  enum class Source { kQ, kU, kZ } source;
  int index;
};

/// 4.x labels: /jointset/<joint>/<coordinate>/value and /speed, then every other
/// state variable by its path.
void stateColumns(const model::Model& m, const State& s, std::vector<std::string>& labels,
                  std::vector<Column>& columns) {
  for (int i = 0; i < m.getNumCoordinates(); ++i) {
    const model::Coordinate& c = m.getCoordinate(i);
    const model::Joint& j = m.getJointOfCoordinate(c);
    const bool inJointSet = m.getSet("jointset").findListItem(j.getName()) != nullptr;
    const std::string path =
        (inJointSet ? "/jointset/" : "/") + j.getName() + "/" + c.getName();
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

Storage statesTable(const model::Model& m, const State& s0, const Trajectory& trajectory) {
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

}  // namespace

void runSimulate(const CommandLine& line, std::FILE* out, std::FILE* err) {
  const auto wallStart = std::chrono::steady_clock::now();
  const SimulateOptions& o = line.simulate;
  // Refuse an existing output before spending the simulation on it.
  if (o.statesPath && !line.overwrite && std::filesystem::exists(*o.statesPath))
    throw std::runtime_error("'" + *o.statesPath +
                             "' exists; pass --overwrite to replace it, or choose another name");
  LoadedModel loaded = loadModel(line.modelPath);
  model::Model& m = loaded.model;
  for (const std::string& p : summarizePending(loaded.pending))
    std::fprintf(err, "sinew: warning: not simulated (awaits a later issue): %s\n", p.c_str());
  const State initial = initModel(loaded, line.modelPath);  // defaults, assembled
  const System& system = m.getSystem();

  std::unique_ptr<Integrator> integrator = makeIntegrator(system, o);
  Manager manager(system, *integrator);
  manager.setReportInterval(o.reportInterval);
  manager.setRecordTrajectory(o.statesPath.has_value());
  ProgressObserver progress(initial.getTime(), o.finalTime, err);
  if (!o.quiet) manager.addObserver(progress);
  const State final = manager.integrate(initial, o.finalTime);

  if (o.statesPath)
    statesTable(m, initial, manager.getTrajectory())
        .write(*o.statesPath, line.overwrite ? WriteMode::Overwrite : WriteMode::RefuseExisting);

  const IntegratorStatistics& stats = manager.getStatistics();
  const double wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  std::fprintf(out,
               "Simulated %s from t = %g to %g s with %s at accuracy %g: %ld steps (%ld "
               "attempted, %ld error-test failures, %ld projection failures), %ld derivative "
               "evaluations, %.3f s wall time%s%s\n",
               m.getName().c_str(), initial.getTime(), final.getTime(),
               integratorName(o.integrator), o.accuracy, stats.stepsTaken, stats.stepsAttempted,
               stats.errorTestFailures, stats.projectionFailures, stats.derivativeEvaluations,
               wallSeconds, o.statesPath ? "; states in " : "",
               o.statesPath ? o.statesPath->c_str() : "");
}

}  // namespace sinew::cli
