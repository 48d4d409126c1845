#pragma once
// Controllers (category "Controller"; guide 2.15, 4.1, 4.2): they compute actuator
// controls from the State. Model::initSystem() builds each enabled controller
// after every force, as an engine ControllerElement (engine/controls) that adds
// its contribution to its actuators' controls at the end of the Velocity stage;
// the System then clamps each control to the actuator's [min_control,
// max_control]. Actuator::getControl(s) reads the result.
//
// Common properties (OpenSim's order and defaults):
//   enabled (true)
//   socket_actuators   the actuators, as paths ("/forceset/<name>"; OpenSim 4.6)
//   actuator_list      the same as names (OpenSim < 4.6; "ALL" = every actuator)
// An actuator is found by the last segment of its path or name; the list is both
// lists, socket_actuators first. The reader turns a pre-4.6 actuator_list into
// socket_actuators (io/osim/LegacyUpgrader.h) except "ALL".
//
//   PrescribedController   ControlFunctions (FunctionSet): one function of time
//                          per actuator, in list order; controls_file (a .sto: each
//                          column named by an actuator, by name or path, gives the
//                          function of an actuator that has none, and adds the
//                          actuator when it is not listed); interpolation_method (1):
//                          0 steps, 1 linear, 3/5/7 GCV spline of that degree
//   ControlSetController   controls_file: a ControlSet (.xml, read by
//                          io/osim/ControlSetFile.h) or a .sto (ControlSet::fromStorage);
//                          each control drives the actuator it names (ControlSet.h),
//                          added to the list if absent; a control naming no actuator
//                          of the model is an error
//   CustomController       the base of controllers written in C++ (below)
//
// Data read from files (a ControlSet, a controls table) is kept with the
// component (copied with it, not a property). readOsim loads it relative to the
// model file; otherwise initSystem() reads controls_file as given (absolute, or
// relative to the working directory). Every built controller holds copies of its
// functions and curves: later edits take effect at the next initSystem().
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/Storage.h"
#include "model/Actuators.h"
#include "model/ControlSet.h"

namespace sinew::model {

class Controller : public Component {
 public:
  const char* category() const override { return "Controller"; }
  bool isEnabled() const { return getBool(enabled_); }
  void setEnabled(bool enabled) { setBool(enabled_, enabled); }

  /// Appends the actuator ("/forceset/<name>" in socket_actuators).
  void addActuator(const Actuator& actuator);
  /// Replaces the list by names (or paths) ...
  void setActuatorNames(const std::vector<std::string>& names);
  /// ... or actuators, e.g. setActuators(model.getActuators()) (guide 2.15).
  void setActuators(const std::vector<const Actuator*>& actuators);
  /// socket_actuators' last segments, then actuator_list ("ALL" kept as it is).
  std::vector<std::string> getActuatorNames() const;

  /// Adds the engine controller. Throws std::invalid_argument naming the
  /// controller and what is wrong (an unknown actuator, a missing function, ...).
  virtual void addToSystem(BuildContext& context) const = 0;

  /// An actuator resolved in a build; element is null when the actuator does not
  /// apply force (left out of the System: the controller skips it).
  struct BoundActuator {
    const Actuator* actuator = nullptr;
    const ControlledElement* element = nullptr;
  };
  /// The list resolved in `context` (after every force is built). Throws naming
  /// the controller, the unknown actuator and the model's actuators.
  std::vector<BoundActuator> resolveActuators(BuildContext& context) const;
  /// One actuator by name or path; null when the model has none of that name.
  static std::optional<BoundActuator> findActuator(const BuildContext& context, std::string_view name);

 protected:
  explicit Controller(std::string name);
  int enabled_, socketActuators_, actuatorList_;
};

class PrescribedController final : public ComponentBase<PrescribedController, Controller> {
 public:
  explicit PrescribedController(std::string name = {});
  const char* typeName() const override { return "PrescribedController"; }

  /// The function of time for `actuator` (guide 2.15), replacing a previous one;
  /// an actuator not yet listed is added (addActuator-style path). Functions are
  /// kept in list order, so prescribe them in that order: throws when an earlier
  /// actuator of the list has no function yet.
  void prescribeControlForActuator(std::string_view actuator, std::unique_ptr<FunctionComponent> function);
  /// The same by position in getActuatorNames().
  void prescribeControlForActuator(int index, std::unique_ptr<FunctionComponent> function);
  int getNumFunctions() const;
  const FunctionComponent& getFunction(int i) const;

  const std::string& getControlsFile() const { return getString(controlsFile_); }
  void setControlsFile(std::string path) { setString(controlsFile_, std::move(path)); }
  int getInterpolationMethod() const { return getInt(interpolation_); }
  void setInterpolationMethod(int method) { setInt(interpolation_, method); }
  /// The controls_file table, when already read (readOsim does); else initSystem() reads it.
  void setControlsTable(sinew::Storage table);
  bool hasControlsTable() const { return table_ != nullptr; }

  void validate() const override;
  void addToSystem(BuildContext& context) const override;

 private:
  std::unique_ptr<sinew::Function> functionFromColumn(const sinew::Storage& table, int column) const;
  int functions_, controlsFile_, interpolation_;
  std::shared_ptr<const sinew::Storage> table_;  // immutable, shared by copies
};

class ControlSetController final : public ComponentBase<ControlSetController, Controller> {
 public:
  explicit ControlSetController(std::string name = {});
  const char* typeName() const override { return "ControlSetController"; }

  const std::string& getControlsFile() const { return getString(controlsFile_); }
  void setControlsFile(std::string path) { setString(controlsFile_, std::move(path)); }
  /// The controls to play back (guide 4.2), used instead of reading controls_file.
  void setControlSet(ControlSet controls) { controls_ = std::move(controls); }
  bool hasControlSet() const { return controls_.has_value(); }
  const ControlSet& getControlSet() const;
  ControlSet& updControlSet();

  void addToSystem(BuildContext& context) const override;

 private:
  ControlSet loadControls() const;
  int controlsFile_;
  std::optional<ControlSet> controls_;
};

/// What a CustomController adds to during a simulation: one slot per actuator of
/// the controller, in getActuatorNames() order (resolved at initSystem()).
class ActuatorControls {
 public:
  ActuatorControls(std::span<const Controller::BoundActuator> actuators, Vector& controls)
      : actuators_(actuators), controls_(controls) {}
  int size() const { return static_cast<int>(actuators_.size()); }
  const Actuator& getActuator(int i) const;
  /// Adds `value` to actuator i's control (ignored for an actuator that applies no force).
  void add(int i, double value);
  /// The same by actuator (one of the controller's; throws otherwise).
  void add(const Actuator& actuator, double value);

 private:
  std::span<const Controller::BoundActuator> actuators_;
  Vector& controls_;
};

/// The base of controllers written in C++ (guide 4.1). Derive, give a typeName,
/// and implement computeControls; e.g. a PD law on one coordinate:
///
///   class SliderPd final : public ComponentBase<SliderPd, CustomController> {
///    public:
///     SliderPd(const Coordinate& q, double kp, double kv, double target)
///         : ComponentBase("pd"), q_(&q), kp_(kp), kv_(kv), target_(target) {}
///     const char* typeName() const override { return "SliderPd"; }
///     void computeControls(const State& s, ActuatorControls& controls) const override {
///       controls.add(0, kp_ * (target_ - q_->getValue(s)) - kv_ * q_->getSpeedValue(s));
///     }
///    private:
///     const Coordinate* q_;
///     double kp_, kv_, target_;
///   };
///   model.addController(std::make_unique<SliderPd>(model.getCoordinate("height"), 100, 20, 0.5))
///       .addActuator(actuator);
///
/// Lifetime: unlike the other controllers, the engine controller calls back into
/// this component (a clone would not help: computeControls reads the model's own
/// components, as the guide's controller does). So a System built by initSystem()
/// simulates with a CustomController only while its Model lives and has not
/// changed structurally (nor been built again); otherwise the simulation stops
/// with std::logic_error naming the controller, never touching freed memory.
/// A copy of the Model copies the controller with the pointers it holds: give the
/// copy controllers of its own.
class CustomController : public Controller {
 public:
  /// Adds this controller's contribution (s is realized to Velocity: time, q, u
  /// and force-element caches are available; controls and accelerations are not).
  virtual void computeControls(const State& s, ActuatorControls& controls) const = 0;
  void addToSystem(BuildContext& context) const final;

 protected:
  using Controller::Controller;
};

}  // namespace sinew::model
