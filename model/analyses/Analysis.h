#pragma once
// Analysis: a computation recorded along a simulation (guide chapter 3; OpenSim's
// Analysis). Category "Analysis"; properties (OpenSim's names and defaults):
//   on (true), start_time (-Inf), end_time (Inf), step_interval (1: every
//   recorded step), in_degrees (true: rotational values in degrees)
//
// A Model owns its analyses (Model::addAnalysis; they are not part of the .osim
// file) and model::Manager runs them: begin(s) at the initial state, step(s, k) at
// every recorded step k >= 1, end(s) at the final state. begin() clears the result
// tables, lets the analysis declare them (setUp) and records s; step() records when
// on, k is a multiple of step_interval and t is in [start_time, end_time]; end()
// records s unless it was the last row recorded (OpenSim records it a second time).
// The State is realized to Velocity at least; an analysis realizes further if it
// needs (System::realize works on a const State).
//
// Results: one sinew::Storage per table (getStorages()); printResults() writes
// <dir>/<baseName>_<analysis name>_<table suffix><extension>, OpenSim's file names
// (e.g. arm26_Kinematics_q.sto; the analysis name defaults to its type name),
// each table's name (OpenSim's storage name, e.g. "Coordinates") as the header.
//
// A new analysis in a few lines (guide 3.2, option B):
//   class ComReporter final : public ComponentBase<ComReporter, Analysis> {
//    public:
//     ComReporter() : ComponentBase("ComReporter") {}
//     const char* typeName() const override { return "ComReporter"; }
//    protected:
//     void setUp(const State&) override { addStorage("Positions", {"com_X", "com_Y", "com_Z"}, "pos"); }
//     void record(const State& s) override {
//       const Vec3 p = getModel().getSystem().getTree().calcSystemMassCenterLocationInGround(s);
//       appendRow(0, s.getTime(), p);
//     }
//   };
//   model.addAnalysis(std::make_unique<ComReporter>());
//
// Built in (model/analyses/): Kinematics, BodyKinematics, PointKinematics,
// Actuation, ForceReporter, MuscleAnalysis (the muscles' lengths, velocities,
// forces, powers and moment arms).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/state/State.h"
#include "io/Storage.h"
#include "model/Component.h"

namespace sinew {
class System;
}

namespace sinew::model {

class Model;

class Analysis : public Component {
 public:
  const char* category() const override { return "Analysis"; }

  // Properties -------------------------------------------------------------------
  bool getOn() const { return getBool(on_); }
  void setOn(bool on) { setBool(on_, on); }
  double getStartTime() const { return getDouble(startTime_); }
  void setStartTime(double t) { setDouble(startTime_, t); }
  double getEndTime() const { return getDouble(endTime_); }
  void setEndTime(double t) { setDouble(endTime_, t); }
  int getStepInterval() const { return getInt(stepInterval_); }
  void setStepInterval(int n) { setInt(stepInterval_, n); }
  bool getInDegrees() const { return getBool(inDegrees_); }
  void setInDegrees(bool d) { setBool(inDegrees_, d); }
  /// step_interval >= 1, start_time <= end_time.
  void validate() const override;

  // The model analysed (not owned; Model::addAnalysis and model::Manager set it) -----
  void setModel(const Model& model) { model_ = &model; }
  void clearModel() { model_ = nullptr; }
  bool hasModel() const { return model_ != nullptr; }
  /// Throws std::logic_error when the analysis is attached to no model.
  const Model& getModel() const;

  // Running -----------------------------------------------------------------------
  /// Validates, clears the tables, calls setUp(s), records s. Throws
  /// std::logic_error when the model is not built or s belongs to another build.
  void begin(const State& s);
  void step(const State& s, int stepNumber);
  void end(const State& s);

  // Results ----------------------------------------------------------------------
  int getNumStorages() const { return static_cast<int>(storages_.size()); }
  const std::vector<Storage>& getStorages() const { return storages_; }
  const Storage& getStorage(int i) const;
  /// By OpenSim storage name ("Coordinates") or file suffix ("q"); throws listing them.
  const Storage& getStorage(std::string_view nameOrSuffix) const;
  const std::string& getFileSuffix(int i) const;
  /// <dir>/<baseName>_<getName()>_<suffix><extension> for table i.
  std::filesystem::path getResultPath(int i, const std::string& baseName,
                                      const std::filesystem::path& dir = ".",
                                      const std::string& extension = ".sto") const;
  /// Writes every table (nothing when off). interval > 0 resamples each at t0,
  /// t0 + interval, ... <= the last time by linear interpolation; <= 0 writes the
  /// recorded rows. With RefuseExisting no file is written if any exists.
  void printResults(const std::string& baseName, const std::filesystem::path& dir = ".",
                    double interval = -1, const std::string& extension = ".sto",
                    WriteMode mode = WriteMode::RefuseExisting) const;

 protected:
  explicit Analysis(std::string name);
  /// Declares the tables of this run with addStorage() (called by begin()).
  virtual void setUp(const State& s) = 0;
  /// Appends one row to every table at s.
  virtual void record(const State& s) = 0;

  /// Adds a table: OpenSim's storage name, column labels, file suffix (default: the
  /// name). Returns its index.
  int addStorage(std::string name, std::vector<std::string> labels, std::string fileSuffix = {});
  Storage& updStorage(int i);
  void appendRow(int storage, double time, std::span<const double> values);
  void appendRow(int storage, double time, const Vec3& values) {
    appendRow(storage, time, std::span<const double>(values.data(), 3));
  }
  /// The analysed model's System (getModel().getSystem()).
  const System& getSystem() const;
  /// Multiplies by 180/pi when in_degrees.
  double angle(double radians) const;

 private:
  bool proceed(const State& s, int stepNumber) const;
  void recordChecked(const State& s);

  int on_, startTime_, endTime_, stepInterval_, inDegrees_;
  const Model* model_ = nullptr;
  std::vector<Storage> storages_;
  std::vector<std::string> suffixes_;
  double lastRecordedTime_ = 0;
  bool recorded_ = false;
};

}  // namespace sinew::model
