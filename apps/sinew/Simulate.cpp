// sinew simulate: forward simulation from the model's default state (muscles in
// equilibrium), optionally driven by a controls file or a constant excitation,
// written as a .sto table with OpenSim 4.x state labels (radians), and a summary
// on stdout.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "apps/sinew/Commands.h"
#include "apps/sinew/ModelFile.h"
#include "apps/sinew/ProgressObserver.h"
#include "engine/integrators/DormandPrince54Integrator.h"
#include "engine/integrators/RungeKutta4Integrator.h"
#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "io/Storage.h"
#include "io/osim/ControlSetFile.h"
#include "model/Controllers.h"
#include "model/Manager.h"
#include "model/Muscles.h"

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

std::string lastSegment(std::string_view path) {
  const auto slash = path.find_last_of('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

std::string actuatorNames(const model::Model& m) {
  std::string names;
  for (const model::Actuator* a : m.getActuators()) names += (names.empty() ? "" : ", ") + a->getName();
  return names.empty() ? "none" : names;
}

/// A ControlSet (.xml; its warnings go to `err`) or a controls table (.sto, .mot).
model::ControlSet readControls(const std::string& path, std::FILE* err) {
  if (path.ends_with(".xml")) {
    io::ControlSetReadResult read = io::readControlSetFile(path);
    for (const io::OsimWarning& w : read.warnings)
      std::fprintf(err, "sinew: warning: %s\n", w.toString().c_str());
    return std::move(read.controls);
  }
  if (path.ends_with(".sto") || path.ends_with(".mot"))
    return model::ControlSet::fromStorage(Storage::read(path));
  throw std::runtime_error(path + ": --controls expects an OpenSim ControlSet (.xml) or a controls "
                                  "table (.sto, .mot)");
}

/// Adds a ControlSetController that plays `path` back on the actuators it names.
/// Every control (a table's column) must name an actuator of the model.
void addControls(model::Model& m, const std::string& path, std::FILE* err) {
  model::ControlSet controls = readControls(path, err);
  const bool table = !path.ends_with(".xml");
  if (controls.getNumControls() == 0)
    std::fprintf(err, "sinew: warning: %s holds no controls\n", path.c_str());
  std::vector<std::string> names;
  const std::vector<const model::Actuator*> actuators = m.getActuators();
  for (int i = 0; i < controls.getNumControls(); ++i) {
    const model::ControlLinear& control = controls.getControl(i);
    const std::string name = lastSegment(control.getActuatorName());
    const bool known = std::any_of(actuators.begin(), actuators.end(),
                                   [&](const model::Actuator* a) { return a->getName() == name; });
    if (!known)
      throw std::runtime_error(path + ": " + (table ? "column '" : "control '") + control.getName() +
                               "' names actuator '" + name + "', which model '" + m.getName() +
                               "' does not have; its actuators: " + actuatorNames(m));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  auto controller = std::make_unique<model::ControlSetController>("sinew_controls");
  controller->setActuatorNames(names);
  controller->setControlSet(std::move(controls));
  m.addController(std::move(controller));
}

/// --excitation: every muscle's own control.
void setExcitations(const model::Model& m, double excitation, const std::string& path, State& s) {
  const std::vector<const model::Muscle*> muscles = musclesOf(m);
  if (muscles.empty())
    throw std::runtime_error(path + ": --excitation sets muscle excitations, but model '" + m.getName() +
                             "' has no muscles");
  for (const model::Muscle* muscle : muscles) muscle->setControl(s, excitation);
}

/// The initial state: defaults (assembled), controls, muscles in equilibrium.
State initialState(LoadedModel& loaded, const CommandLine& line, std::FILE* err) {
  model::Model& m = loaded.model;
  const SimulateOptions& o = line.simulate;
  if (o.controlsPath) addControls(m, *o.controlsPath, err);
  State s = initModel(loaded, line.modelPath);
  if (o.excitation) setExcitations(m, *o.excitation, line.modelPath, s);
  if (!musclesOf(m).empty()) {
    try {
      model::equilibrateMuscles(m, s);
    } catch (const std::exception& e) {
      throw std::runtime_error(line.modelPath + ": the initial state: " + e.what());
    }
  }
  return s;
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
  const State initial = initialState(loaded, line, err);
  const System& system = m.getSystem();

  std::unique_ptr<Integrator> integrator = makeIntegrator(system, o);
  Manager manager(system, *integrator);
  manager.setReportInterval(o.reportInterval);
  manager.setRecordTrajectory(o.statesPath.has_value());
  ProgressObserver progress(initial.getTime(), o.finalTime, err);
  if (!o.quiet) manager.addObserver(progress);
  const State final = manager.integrate(initial, o.finalTime);

  if (o.statesPath)
    model::makeStatesTable(m, initial, manager.getTrajectory())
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
