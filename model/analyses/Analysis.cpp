#include "model/analyses/Analysis.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/Model.h"

namespace sinew::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The rows of `table` at t0, t0 + dt, ... up to its last time (linear interpolation).
Storage resample(const Storage& table, double dt) {
  Storage out(table.getColumnLabels(), table.getName());
  out.setInDegrees(table.isInDegrees());
  if (table.getNumRows() == 0) return out;
  const double t0 = table.getTime(0), tf = table.getTime(table.getNumRows() - 1);
  const long n = static_cast<long>(std::floor((tf - t0) / dt + 1e-9)) + 1;
  out.reserveRows(static_cast<int>(n));
  std::vector<double> row(static_cast<size_t>(table.getNumColumns()));
  for (long k = 0; k < n; ++k) {
    const double t = std::min(t0 + static_cast<double>(k) * dt, tf);
    table.getRowAt(t, row);
    out.appendRow(t, row);
  }
  return out;
}

}  // namespace

Analysis::Analysis(std::string name) : Component(std::move(name)) {
  on_ = addProperty(Property::makeBool("on", true, "Whether the analysis runs"));
  startTime_ = addProperty(Property::makeDouble("start_time", -kInf, "First time recorded (s)"));
  endTime_ = addProperty(Property::makeDouble("end_time", kInf, "Last time recorded (s)"));
  stepInterval_ = addProperty(Property::makeInt(
      "step_interval", 1, "Record every step_interval-th recorded step of the simulation"));
  inDegrees_ = addProperty(Property::makeBool("in_degrees", true, "Rotational values in degrees"));
}

void Analysis::validate() const {
  if (getStepInterval() < 1)
    failProperty("step_interval", "must be >= 1 (1 records every step)");
  if (std::isnan(getStartTime())) failProperty("start_time", "must not be NaN");
  if (std::isnan(getEndTime())) failProperty("end_time", "must not be NaN");
  if (getStartTime() > getEndTime()) failProperty("start_time", "must be <= end_time");
}

const Model& Analysis::getModel() const {
  if (!model_)
    throw std::logic_error(describe() + ": attached to no model; add it with Model::addAnalysis() "
                                        "or call setModel()");
  return *model_;
}

const System& Analysis::getSystem() const { return getModel().getSystem(); }

double Analysis::angle(double radians) const { return getInDegrees() ? radians * 180.0 / M_PI : radians; }

// Running ---------------------------------------------------------------------------------
bool Analysis::proceed(const State& s, int stepNumber) const {
  const double t = s.getTime();
  return getOn() && stepNumber % getStepInterval() == 0 && t >= getStartTime() && t <= getEndTime();
}

void Analysis::recordChecked(const State& s) {
  const System& system = getSystem();
  try {  // names the analysis only on failure: this runs at every recorded step
    system.requireOwnState(s, "record");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(describe() + "::" + e.what());
  }
  system.realize(s, Stage::Velocity);
  record(s);
  recorded_ = true;
  lastRecordedTime_ = s.getTime();
}

void Analysis::begin(const State& s) {
  validate();
  getSystem().requireOwnState(s, (describe() + "::begin").c_str());
  storages_.clear();
  suffixes_.clear();
  recorded_ = false;
  getSystem().realize(s, Stage::Velocity);
  setUp(s);
  if (proceed(s, 0)) recordChecked(s);
}

void Analysis::step(const State& s, int stepNumber) {
  if (proceed(s, stepNumber)) recordChecked(s);
}

void Analysis::end(const State& s) {
  if (proceed(s, 0) && !(recorded_ && lastRecordedTime_ == s.getTime())) recordChecked(s);
}

// Tables ------------------------------------------------------------------------------------
int Analysis::addStorage(std::string name, std::vector<std::string> labels, std::string fileSuffix) {
  if (fileSuffix.empty()) fileSuffix = name;
  suffixes_.push_back(std::move(fileSuffix));
  storages_.emplace_back(std::move(labels), std::move(name));
  return getNumStorages() - 1;
}

const Storage& Analysis::getStorage(int i) const {
  if (i < 0 || i >= getNumStorages())
    throw std::out_of_range(describe() + ": storage index " + std::to_string(i) + " out of range; it has " +
                            std::to_string(getNumStorages()));
  return storages_[size_t(i)];
}

Storage& Analysis::updStorage(int i) { return const_cast<Storage&>(getStorage(i)); }

const Storage& Analysis::getStorage(std::string_view nameOrSuffix) const {
  std::string known;
  for (int i = 0; i < getNumStorages(); ++i) {
    if (storages_[size_t(i)].getName() == nameOrSuffix || suffixes_[size_t(i)] == nameOrSuffix)
      return storages_[size_t(i)];
    known += (known.empty() ? "" : ", ") + storages_[size_t(i)].getName() + " (" + suffixes_[size_t(i)] + ")";
  }
  throw std::invalid_argument(describe() + ": no storage named '" + std::string(nameOrSuffix) +
                              "'; its storages: " + (known.empty() ? "none (call begin() first)" : known));
}

const std::string& Analysis::getFileSuffix(int i) const {
  getStorage(i);
  return suffixes_[size_t(i)];
}

void Analysis::appendRow(int storage, double time, std::span<const double> values) {
  updStorage(storage).appendRow(time, values);
}

// Printing ----------------------------------------------------------------------------------
std::filesystem::path Analysis::getResultPath(int i, const std::string& baseName,
                                              const std::filesystem::path& dir,
                                              const std::string& extension) const {
  const std::string ext = extension.empty() || extension[0] == '.' ? extension : "." + extension;
  return dir / (baseName + "_" + getName() + "_" + getFileSuffix(i) + ext);
}

void Analysis::printResults(const std::string& baseName, const std::filesystem::path& dir, double interval,
                            const std::string& extension, WriteMode mode) const {
  if (!getOn()) return;
  if (std::isnan(interval) || std::isinf(interval))
    throw std::invalid_argument(describe() + "::printResults: the interval must be finite (<= 0 for the "
                                             "recorded rows); got " + std::to_string(interval));
  if (mode == WriteMode::RefuseExisting)
    for (int i = 0; i < getNumStorages(); ++i)
      if (const auto path = getResultPath(i, baseName, dir, extension); std::filesystem::exists(path))
        throw std::runtime_error(path.string() + ": the file already exists and was not overwritten (nor "
                                 "were the other results of " + describe() +
                                 "); choose another name or pass WriteMode::Overwrite");
  for (int i = 0; i < getNumStorages(); ++i) {
    const auto path = getResultPath(i, baseName, dir, extension);
    if (interval > 0) resample(storages_[size_t(i)], interval).write(path, mode);
    else storages_[size_t(i)].write(path, mode);
  }
}

}  // namespace sinew::model
