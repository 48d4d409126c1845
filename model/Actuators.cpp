#include "model/Actuators.h"

#include <cmath>
#include <limits>

#include "model/ForceElements.h"
#include "model/Model.h"

namespace sinew::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 requireUnit(const Component& owner, const char* property, const Vec3& v) {
  if (!v.allFinite() || v.norm() == 0) owner.failProperty(property, "must be finite and non-zero");
  return v.normalized();
}

}  // namespace

Actuator::Actuator(std::string name) : Force(std::move(name)) {
  minControl_ = addProperty(Property::makeDouble("min_control", -kInf));
  maxControl_ = addProperty(Property::makeDouble("max_control", kInf));
  optimalForce_ = -1;  // added by each kind after its own properties (OpenSim's order)
}

bool Actuator::isA(std::string_view c) const { return c == "Actuator" || c == category(); }

void Actuator::validate() const {
  if (getMinControl() > getMaxControl()) failProperty("min_control", "must be <= max_control");
  requireFinite(optimalForce_);
}

const Actuator::Binding& Actuator::requireBound(const char* caller, const State& s) const {
  const Binding& b = binding_.value;
  if (!b.build)
    throw std::logic_error("Actuator '" + getName() + "'::" + caller +
                           ": not part of a built model; call Model::initSystem() first");
  if (!b.build->isCurrentFor(s))  // the message is built only when it is needed
    b.build->requireCurrent(("Actuator '" + getName() + "'::" + caller).c_str(), s);
  return b;
}

double Actuator::getControl(const State& s) const {
  const Binding& b = requireBound("getControl", s);
  b.build->system->realize(s, Stage::Velocity);
  return b.element->getControl(s);
}

double Actuator::getOwnControl(const State& s) const {
  return requireBound("getOwnControl", s).element->getOwnControl(s);
}

void Actuator::setControl(State& s, double control) const {
  if (!std::isfinite(control))
    throw std::invalid_argument("Actuator '" + getName() + "'::setControl: control must be finite");
  requireBound("setControl", s).element->setOwnControl(s, control);
}

double Actuator::getActuation(const State&) const {
  throw std::logic_error(describe() + "::getActuation: not implemented for " + typeName());
}

double Actuator::getSpeed(const State&) const {
  throw std::logic_error(describe() + "::getSpeed: not implemented for " + typeName());
}

void Actuator::getRecordValues(const State& s, std::vector<double>& values) const {
  values.push_back(getActuation(s));
}

namespace {

/// The actuator's engine element as E, s realized to Velocity.
template <class E>
const E& elementAt(const Actuator::Binding& b, const State& s) {
  b.build->system->realize(s, Stage::Velocity);
  return static_cast<const E&>(*b.element);
}

}  // namespace

// CoordinateActuator ---------------------------------------------------------------------------------
CoordinateActuator::CoordinateActuator(std::string coordinate) : ComponentBase(std::string()) {
  coordinate_ = addProperty(Property::makeString("coordinate", ""));
  optimalForce_ = addProperty(Property::makeDouble("optimal_force", 1.0));
  if (!coordinate.empty()) setString(coordinate_, std::move(coordinate));
}
void CoordinateActuator::validate() const {
  Actuator::validate();
  if (getCoordinateName().empty()) failProperty("coordinate", "no coordinate given");
}
void CoordinateActuator::addToSystem(BuildContext& context) const {
  const CoordinateSlot& slot = context.findCoordinate(*this, "coordinate", getCoordinateName());
  auto& e = context.system().addForce<CoordinateActuatorElement>(
      getName(), getControlRange(), MobilitySlot{slot.body, slot.whichQ}, getOptimalForce());
  context.actuators.emplace_back(this, &e);
}

double CoordinateActuator::getActuation(const State& s) const {
  return elementAt<CoordinateActuatorElement>(requireBound("getActuation", s), s).calcActuation(s);
}
double CoordinateActuator::getSpeed(const State& s) const {
  const Binding& b = requireBound("getSpeed", s);
  return elementAt<CoordinateActuatorElement>(b, s).calcSpeed(b.build->system->getTree(), s);
}

// PointActuator ------------------------------------------------------------------------------------------
PointActuator::PointActuator(std::string body) : ComponentBase(std::string()) {
  body_ = addProperty(Property::makeString("body", ""));
  point_ = addProperty(Property::makeVec3("point", Vec3::Zero()));
  pointIsGlobal_ = addProperty(Property::makeBool("point_is_global", false));
  direction_ = addProperty(Property::makeVec3("direction", Vec3::UnitX()));
  forceIsGlobal_ = addProperty(Property::makeBool("force_is_global", false));
  optimalForce_ = addProperty(Property::makeDouble("optimal_force", 1.0));
  if (!body.empty()) setString(body_, std::move(body));
}
void PointActuator::validate() const {
  Actuator::validate();
  if (getString(body_).empty()) failProperty("body", "no body given");
  requireFinite(point_);
  requireUnit(*this, "direction", getVec3(direction_));
}
void PointActuator::addToSystem(BuildContext& context) const {
  const BodyIndex body = context.findBody(*this, "body", getString(body_));
  auto& e = context.system().addForce<PointActuatorElement>(
      getName(), getControlRange(), body, getVec3(point_), getBool(pointIsGlobal_),
      requireUnit(*this, "direction", getVec3(direction_)), getBool(forceIsGlobal_), getOptimalForce());
  context.actuators.emplace_back(this, &e);
}

double PointActuator::getActuation(const State& s) const {
  return elementAt<PointActuatorElement>(requireBound("getActuation", s), s).calcActuation(s);
}
double PointActuator::getSpeed(const State& s) const {
  const Binding& b = requireBound("getSpeed", s);
  return elementAt<PointActuatorElement>(b, s).calcSpeed(b.build->system->getTree(), s);
}

// TorqueActuator -----------------------------------------------------------------------------------------
TorqueActuator::TorqueActuator() : ComponentBase(std::string()) {
  bodyA_ = addProperty(Property::makeString("bodyA", ""));
  bodyB_ = addProperty(Property::makeString("bodyB", ""));
  torqueIsGlobal_ = addProperty(Property::makeBool("torque_is_global", true));
  axis_ = addProperty(Property::makeVec3("axis", Vec3::UnitZ()));
  optimalForce_ = addProperty(Property::makeDouble("optimal_force", 1.0));
}
TorqueActuator::TorqueActuator(std::string bodyA, std::string bodyB, const Vec3& axis, bool torqueIsGlobal)
    : TorqueActuator() {
  setString(bodyA_, std::move(bodyA));
  setString(bodyB_, std::move(bodyB));
  setVec3(axis_, axis);
  setBool(torqueIsGlobal_, torqueIsGlobal);
}
void TorqueActuator::validate() const {
  Actuator::validate();
  if (getString(bodyA_).empty()) failProperty("bodyA", "no body given");
  if (getString(bodyB_).empty()) failProperty("bodyB", "no body given");
  requireUnit(*this, "axis", getVec3(axis_));
}
void TorqueActuator::addToSystem(BuildContext& context) const {
  const BodyIndex a = context.findBody(*this, "bodyA", getString(bodyA_));
  const BodyIndex b = context.findBody(*this, "bodyB", getString(bodyB_));
  auto& e = context.system().addForce<TorqueActuatorElement>(
      getName(), getControlRange(), a, b, requireUnit(*this, "axis", getVec3(axis_)), getBool(torqueIsGlobal_), getOptimalForce());
  context.actuators.emplace_back(this, &e);
}

double TorqueActuator::getActuation(const State& s) const {
  return elementAt<TorqueActuatorElement>(requireBound("getActuation", s), s).calcActuation(s);
}
double TorqueActuator::getSpeed(const State& s) const {
  const Binding& b = requireBound("getSpeed", s);
  return elementAt<TorqueActuatorElement>(b, s).calcSpeed(b.build->system->getTree(), s);
}

}  // namespace sinew::model
