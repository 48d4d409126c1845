#pragma once
// OpenSim's controls as data (guide 4.2): a ControlSet of ControlLinear curves,
// each a control of time through nodes. What a ControlSetController plays back
// and what OpenSim's ForwardTool reads as `controls_file`.
//   ControlLinearNode  t (0), value (0)
//   ControlLinear      is_model_control (true), extrapolate (true), default_min
//                      (0.02), default_max (1), filter_on (false), use_steps (false),
//                      x_nodes, min_nodes, max_nodes (lists of ControlLinearNode),
//                      kp (100), kv (20)
//   ControlSet         objects (ControlLinear)
// Values at time t (OpenSim's ControlLinear rules; node times strictly increasing):
//   - linear (use_steps false): linear interpolation between the nodes that bracket
//     t; outside [t_first, t_last] linear extrapolation through the two end nodes
//     when `extrapolate`, else the end node's value;
//   - steps (use_steps true): on (t_i, t_i+1] the value of node i+1, at t_first the
//     first value (a node's value holds over the interval that ends at it); before
//     the first node the first value, after the last the last value; steps never
//     extrapolate;
//   - one node: its value everywhere; no node: an error naming the control.
// min_nodes and max_nodes follow the same rules and fall back to default_min and
// default_max when empty (what CMC bounds a control with); a ControlSetController
// uses x_nodes only. filter_on, kp and kv are kept for the round trip (CMC's).
// A control named "<actuator>.excitation" drives actuator "<actuator>".
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "engine/math/Function.h"
#include "model/Component.h"

namespace sinew {
class Storage;
}

namespace sinew::model {

class ControlLinearNode final : public ComponentBase<ControlLinearNode> {
 public:
  explicit ControlLinearNode(double t = 0.0, double value = 0.0);
  const char* typeName() const override { return "ControlLinearNode"; }
  const char* category() const override { return "ControlLinearNode"; }
  double getTime() const { return getDouble(t_); }
  double getValue() const { return getDouble(value_); }
  void setTime(double t) { setDouble(t_, t); }
  void setValue(double v) { setDouble(value_, v); }
  void validate() const override;

 private:
  int t_, value_;
};

class ControlLinear final : public ComponentBase<ControlLinear> {
 public:
  explicit ControlLinear(std::string name = {});
  const char* typeName() const override { return "ControlLinear"; }
  const char* category() const override { return "Control"; }

  // Properties ---------------------------------------------------------------------
  bool getIsModelControl() const { return getBool(isModelControl_); }
  void setIsModelControl(bool b) { setBool(isModelControl_, b); }
  bool getExtrapolate() const { return getBool(extrapolate_); }
  void setExtrapolate(bool b) { setBool(extrapolate_, b); }
  double getDefaultMin() const { return getDouble(defaultMin_); }
  double getDefaultMax() const { return getDouble(defaultMax_); }
  void setDefaultMin(double v) { setDouble(defaultMin_, v); }
  void setDefaultMax(double v) { setDouble(defaultMax_, v); }
  bool getFilterOn() const { return getBool(filterOn_); }
  bool getUseSteps() const { return getBool(useSteps_); }
  void setUseSteps(bool b) { setBool(useSteps_, b); }
  double getKp() const { return getDouble(kp_); }
  double getKv() const { return getDouble(kv_); }

  /// The actuator this control drives: the name without a ".excitation" suffix.
  std::string getActuatorName() const;

  // Nodes ---------------------------------------------------------------------------
  int getNumNodes() const;
  const ControlLinearNode& getNode(int i) const;
  /// Sets the value at t: replaces the node at exactly t or inserts one in time order.
  void setControlValue(double t, double value);
  void setControlValueMin(double t, double value);
  void setControlValueMax(double t, double value);
  /// The first and last node times (throws when there is no node).
  double getFirstTime() const;
  double getLastTime() const;

  // Values (rules in the header comment; each validates and allocates: not for a
  // simulation loop, where createCurve() is used) -----------------------------------------
  double getControlValue(double t) const;
  double getControlValueMin(double t) const;
  double getControlValueMax(double t) const;
  /// x_nodes as an immutable function of time (what a controller holds).
  std::unique_ptr<sinew::Function> createCurve() const;

  /// Finite values; node times strictly increasing in each list; default_min <=
  /// default_max. Throws naming the control, the list and the node.
  void validate() const override;

 private:
  void setNodeValue(int list, double t, double value);
  int isModelControl_, extrapolate_, defaultMin_, defaultMax_, filterOn_, useSteps_, xNodes_,
      minNodes_, maxNodes_, kp_, kv_;
};

class ControlSet final : public ComponentBase<ControlSet> {
 public:
  explicit ControlSet(std::string name = "Control Set");
  const char* typeName() const override { return "ControlSet"; }
  const char* category() const override { return "ControlSet"; }

  int getNumControls() const;
  const ControlLinear& getControl(int i) const;
  ControlLinear& updControl(int i);
  /// By name, or by actuator name ("m1" finds "m1.excitation"); null when absent.
  const ControlLinear* findControl(std::string_view name) const;
  /// Throws listing the names when absent.
  const ControlLinear& getControl(std::string_view name) const;
  ControlLinear& addControl(std::unique_ptr<ControlLinear> control);
  /// Sets control i's value at t to values[i] for every control (guide 4.2);
  /// throws unless values.size() == getNumControls().
  void setControlValues(double t, std::span<const double> values);

  /// Each data column a ControlLinear named by its label, one node per row
  /// (OpenSim's ControlSet(Storage)): linear interpolation, extrapolated.
  static ControlSet fromStorage(const sinew::Storage& table);

 private:
  int objects_;
};

}  // namespace sinew::model
