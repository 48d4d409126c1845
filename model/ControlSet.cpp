#include "model/ControlSet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "io/Storage.h"

namespace sinew::model {
namespace {

constexpr std::string_view kExcitationSuffix = ".excitation";

struct Nodes {
  std::vector<double> t, v;
};

Nodes nodesOf(const Property& list) {
  Nodes n;
  for (int i = 0; i < list.getListSize(); ++i) {
    const auto& node = static_cast<const ControlLinearNode&>(list.getListItem(i));
    n.t.push_back(node.getTime());
    n.v.push_back(node.getValue());
  }
  return n;
}

double lerp(double t0, double v0, double t1, double v1, double t) {
  return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
}

/// OpenSim's ControlLinear value at `time` (ControlSet.h); t strictly increasing, n >= 1.
double valueAt(const Nodes& n, bool steps, bool extrapolate, double time) {
  const size_t size = n.t.size();
  if (size == 1) return n.v[0];
  const size_t last = size - 1;
  const bool outside = time < n.t[0] || time > n.t[last];
  if (outside && (steps || !extrapolate)) return time < n.t[0] ? n.v[0] : n.v[last];
  if (time < n.t[0]) return lerp(n.t[0], n.v[0], n.t[1], n.v[1], time);
  if (time >= n.t[last]) return lerp(n.t[last - 1], n.v[last - 1], n.t[last], n.v[last], time);
  // Node k with t_k <= time < t_k+1.
  const size_t k = size_t(std::upper_bound(n.t.begin(), n.t.end(), time) - n.t.begin()) - 1;
  if (!steps) return lerp(n.t[k], n.v[k], n.t[k + 1], n.v[k + 1], time);
  return time == n.t[k] ? n.v[k] : n.v[k + 1];
}

/// The slope of the piece holding `time` (0 for steps and constants).
double slopeAt(const Nodes& n, bool steps, bool extrapolate, double time) {
  const size_t size = n.t.size();
  if (size == 1 || steps) return 0.0;
  const size_t last = size - 1;
  if ((time < n.t[0] || time > n.t[last]) && !extrapolate) return 0.0;
  size_t k = size_t(std::upper_bound(n.t.begin(), n.t.end(), time) - n.t.begin());
  k = std::clamp<size_t>(k, 1, last) - 1;
  return (n.v[k + 1] - n.v[k]) / (n.t[k + 1] - n.t[k]);
}

/// x_nodes as an engine function: self-contained copies of the nodes.
class ControlLinearCurve final : public sinew::ScalarFunction {
 public:
  ControlLinearCurve(Nodes nodes, bool steps, bool extrapolate)
      : nodes_(std::move(nodes)), steps_(steps), extrapolate_(extrapolate) {}
  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double t) const override { return valueAt(nodes_, steps_, extrapolate_, t); }
  double derivative(int order, double t) const override {
    return order == 1 ? slopeAt(nodes_, steps_, extrapolate_, t) : 0.0;
  }
  std::unique_ptr<Function> clone() const override { return std::make_unique<ControlLinearCurve>(*this); }
  const char* typeName() const override { return "ControlLinear"; }

 private:
  Nodes nodes_;
  bool steps_, extrapolate_;
};

}  // namespace

// ControlLinearNode ----------------------------------------------------------------------------
ControlLinearNode::ControlLinearNode(double t, double value) {
  t_ = addProperty(Property::makeDouble("t", 0.0));
  value_ = addProperty(Property::makeDouble("value", 0.0));
  if (t != 0.0) setTime(t);
  if (value != 0.0) setValue(value);
}

void ControlLinearNode::validate() const {
  requireFinite(t_);
  requireFinite(value_);
}

// ControlLinear -----------------------------------------------------------------------------------
ControlLinear::ControlLinear(std::string name) : ComponentBase(std::move(name)) {
  isModelControl_ = addProperty(Property::makeBool("is_model_control", true));
  extrapolate_ = addProperty(Property::makeBool("extrapolate", true));
  defaultMin_ = addProperty(Property::makeDouble("default_min", 0.02));
  defaultMax_ = addProperty(Property::makeDouble("default_max", 1.0));
  filterOn_ = addProperty(Property::makeBool("filter_on", false));
  useSteps_ = addProperty(Property::makeBool("use_steps", false));
  xNodes_ = addProperty(Property::makeObjectList("x_nodes", "ControlLinearNode", "The control's value"));
  minNodes_ = addProperty(Property::makeObjectList("min_nodes", "ControlLinearNode", "Its lower bound"));
  maxNodes_ = addProperty(Property::makeObjectList("max_nodes", "ControlLinearNode", "Its upper bound"));
  kp_ = addProperty(Property::makeDouble("kp", 100.0, "CMC's position gain"));
  kv_ = addProperty(Property::makeDouble("kv", 20.0, "CMC's velocity gain"));
}

std::string ControlLinear::getActuatorName() const {
  const std::string& name = getName();
  if (name.size() > kExcitationSuffix.size() && name.ends_with(kExcitationSuffix))
    return name.substr(0, name.size() - kExcitationSuffix.size());
  return name;
}

int ControlLinear::getNumNodes() const { return getProperty(xNodes_).getListSize(); }

const ControlLinearNode& ControlLinear::getNode(int i) const {
  return static_cast<const ControlLinearNode&>(getProperty(xNodes_).getListItem(i));
}

void ControlLinear::setNodeValue(int list, double t, double value) {
  if (!std::isfinite(t) || !std::isfinite(value))
    fail("setControlValue: time and value must be finite; got t = " + std::to_string(t) +
         ", value = " + std::to_string(value));
  Property& nodes = updProperty(list);
  nodes.setIsSet(true);
  const int size = nodes.getListSize();
  if (size == 0 || static_cast<const ControlLinearNode&>(nodes.getListItem(size - 1)).getTime() < t) {
    nodes.appendToList(std::make_unique<ControlLinearNode>(t, value));  // the usual case: in time order
    return;
  }
  int at = 0;
  for (; at < nodes.getListSize(); ++at) {
    auto& node = static_cast<ControlLinearNode&>(nodes.updListItem(at));
    if (node.getTime() == t) {
      node.setValue(value);
      return;
    }
    if (node.getTime() > t) break;
  }
  nodes.insertIntoList(at, std::make_unique<ControlLinearNode>(t, value));
}

void ControlLinear::setControlValue(double t, double value) { setNodeValue(xNodes_, t, value); }
void ControlLinear::setControlValueMin(double t, double value) { setNodeValue(minNodes_, t, value); }
void ControlLinear::setControlValueMax(double t, double value) { setNodeValue(maxNodes_, t, value); }

double ControlLinear::getFirstTime() const {
  if (getNumNodes() == 0) fail("has no x_nodes; give it at least one ControlLinearNode");
  return getNode(0).getTime();
}
double ControlLinear::getLastTime() const {
  if (getNumNodes() == 0) fail("has no x_nodes; give it at least one ControlLinearNode");
  return getNode(getNumNodes() - 1).getTime();
}

void ControlLinear::validate() const {
  requireFinite(defaultMin_);
  requireFinite(defaultMax_);
  if (getDefaultMin() > getDefaultMax())
    failProperty("default_min", "must be <= default_max (" + std::to_string(getDefaultMax()) + ")");
  for (int list : {xNodes_, minNodes_, maxNodes_}) {
    const Property& nodes = getProperty(list);
    for (int i = 0; i < nodes.getListSize(); ++i) {
      const auto& node = static_cast<const ControlLinearNode&>(nodes.getListItem(i));
      if (!std::isfinite(node.getTime()) || !std::isfinite(node.getValue()))
        fail(nodes.getName() + " node " + std::to_string(i) + ": t and value must be finite; got t = " +
             std::to_string(node.getTime()) + ", value = " + std::to_string(node.getValue()));
      if (i > 0) {
        const double before = static_cast<const ControlLinearNode&>(nodes.getListItem(i - 1)).getTime();
        if (node.getTime() <= before)
          fail(nodes.getName() + " node " + std::to_string(i) + ": t = " + std::to_string(node.getTime()) +
               " is not after the previous node's t = " + std::to_string(before) +
               "; node times must increase strictly");
      }
    }
  }
}

double ControlLinear::getControlValue(double t) const {
  validate();
  if (getNumNodes() == 0) fail("has no x_nodes, so it has no value; give it at least one ControlLinearNode");
  return valueAt(nodesOf(getProperty(xNodes_)), getUseSteps(), getExtrapolate(), t);
}

double ControlLinear::getControlValueMin(double t) const {
  validate();
  const Property& nodes = getProperty(minNodes_);
  if (nodes.getListSize() == 0) return getDefaultMin();
  return valueAt(nodesOf(nodes), getUseSteps(), getExtrapolate(), t);
}

double ControlLinear::getControlValueMax(double t) const {
  validate();
  const Property& nodes = getProperty(maxNodes_);
  if (nodes.getListSize() == 0) return getDefaultMax();
  return valueAt(nodesOf(nodes), getUseSteps(), getExtrapolate(), t);
}

std::unique_ptr<sinew::Function> ControlLinear::createCurve() const {
  validate();
  if (getNumNodes() == 0) fail("has no x_nodes, so it has no value; give it at least one ControlLinearNode");
  return std::make_unique<ControlLinearCurve>(nodesOf(getProperty(xNodes_)), getUseSteps(), getExtrapolate());
}

// ControlSet ---------------------------------------------------------------------------------------
ControlSet::ControlSet(std::string name) : ComponentBase(std::move(name)) {
  objects_ = addProperty(Property::makeObjectList("objects", "Control", "The controls, one per actuator"));
}

int ControlSet::getNumControls() const { return getProperty(objects_).getListSize(); }

const ControlLinear& ControlSet::getControl(int i) const {
  return static_cast<const ControlLinear&>(getProperty(objects_).getListItem(i));
}
ControlLinear& ControlSet::updControl(int i) {
  return static_cast<ControlLinear&>(updProperty(objects_).updListItem(i));
}

const ControlLinear* ControlSet::findControl(std::string_view name) const {
  for (int i = 0; i < getNumControls(); ++i)
    if (getControl(i).getName() == name) return &getControl(i);
  for (int i = 0; i < getNumControls(); ++i)
    if (getControl(i).getActuatorName() == name) return &getControl(i);
  return nullptr;
}

const ControlLinear& ControlSet::getControl(std::string_view name) const {
  if (const ControlLinear* c = findControl(name)) return *c;
  std::string known;
  for (int i = 0; i < getNumControls(); ++i) known += (known.empty() ? "" : ", ") + getControl(i).getName();
  fail("has no control named '" + std::string(name) + "'; its controls: " + (known.empty() ? "none" : known));
}

ControlLinear& ControlSet::addControl(std::unique_ptr<ControlLinear> control) {
  if (!control) fail("addControl: null control");
  return static_cast<ControlLinear&>(updProperty(objects_).appendToList(std::move(control)));
}

void ControlSet::setControlValues(double t, std::span<const double> values) {
  if (static_cast<int>(values.size()) != getNumControls())
    fail("setControlValues: got " + std::to_string(values.size()) + " values, expected " +
         std::to_string(getNumControls()) + " (one per control)");
  for (int i = 0; i < getNumControls(); ++i) updControl(i).setControlValue(t, values[size_t(i)]);
}

ControlSet ControlSet::fromStorage(const sinew::Storage& table) {
  ControlSet set(table.getName().empty() ? std::string("Control Set") : table.getName());
  for (int c = 0; c < table.getNumColumns(); ++c) {
    auto control = std::make_unique<ControlLinear>(table.getColumnLabel(c));
    for (int row = 0; row < table.getNumRows(); ++row)  // a repeated time keeps its last row
      control->setControlValue(table.getTime(row), table.getValue(row, c));
    set.addControl(std::move(control));
  }
  return set;
}

}  // namespace sinew::model
