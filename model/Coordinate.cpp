#include "model/Coordinate.h"

#include <cmath>
#include <stdexcept>

#include "engine/constraints/CoordinateClamp.h"
#include "engine/constraints/CoordinateLock.h"
#include "engine/system/System.h"
#include "model/Model.h"

namespace sinew::model {

const char* motionTypeName(MotionType type) {
  switch (type) {
    case MotionType::Rotational: return "rotational";
    case MotionType::Translational: return "translational";
    case MotionType::Coupled: return "coupled";
    case MotionType::Undefined: break;
  }
  return "undefined";
}

Coordinate::Coordinate() {
  defaultValue_ = addProperty(Property::makeDouble("default_value", 0.0, "rad or m"));
  defaultSpeed_ = addProperty(Property::makeDouble("default_speed_value", 0.0, "rad/s or m/s"));
  range_ = addProperty(Property::makeDoubleList("range", {-10.0, 10.0}, "min max", 2));
  clamped_ = addProperty(Property::makeBool("clamped", false));
  locked_ = addProperty(Property::makeBool("locked", false));
  prescribedFunction_ = addProperty(Property::makeObject("prescribed_function", "Function", true));
  prescribed_ = addProperty(Property::makeBool("prescribed", false));
  freeToSatisfy_ = addProperty(Property::makeBool("is_free_to_satisfy_constraints", false));
}

Coordinate::Coordinate(std::string name, double defaultValue, double min, double max) : Coordinate() {
  setName(std::move(name));
  if (defaultValue != 0.0) setDefaultValue(defaultValue);
  if (min != -10.0 || max != 10.0) setRange(min, max);
}

bool Coordinate::hasPrescribedFunction() const { return getProperty(prescribedFunction_).hasObject(); }
const FunctionComponent& Coordinate::getPrescribedFunction() const {
  return getFunctionProperty(*this, getProperty(prescribedFunction_));
}
void Coordinate::setPrescribedFunction(std::unique_ptr<FunctionComponent> f) {
  updProperty(prescribedFunction_).setObject(std::move(f));
}

void Coordinate::validate() const {
  if (getName().empty()) fail("a coordinate needs a name");
  requireFinite(defaultValue_);
  requireFinite(defaultSpeed_);
  const auto& r = getDoubleList(range_);
  if (r.size() != 2) failProperty("range", "expected 2 values (min max)");
  if (std::isnan(r[0]) || std::isnan(r[1])) failProperty("range", "must not be NaN");
  if (r[0] > r[1]) failProperty("range", "min must be <= max");
  if (getDefaultIsPrescribed() && !hasPrescribedFunction())
    failProperty("prescribed", "a prescribed coordinate needs a prescribed_function");
}

// Built model ------------------------------------------------------------------------------
const Coordinate::Binding& Coordinate::requireBound(const char* caller) const {
  const Binding& b = binding_.value;
  if (!b.build)
    throw std::logic_error("Coordinate::" + std::string(caller) + ": coordinate '" + getName() +
                           "' is not part of a built model; call Model::initSystem() first");
  return b;
}

const Coordinate::Binding& Coordinate::requireBound(const char* caller, const State& s) const {
  const Binding& b = requireBound(caller);
  if (!b.build->isCurrentFor(s))  // the message is built only when it is needed
    b.build->requireCurrent(("Coordinate '" + getName() + "'::" + caller).c_str(), s);
  return b;
}

MotionType Coordinate::getMotionType() const { return requireBound("getMotionType").motionType; }
int Coordinate::getQIndex() const { return requireBound("getQIndex").qIndex; }
int Coordinate::getUIndex() const { return requireBound("getUIndex").uIndex; }

double Coordinate::getValue(const State& s) const { return s.getQ()[requireBound("getValue", s).qIndex]; }

namespace {

/// Whether any constraint with equations is enforced in s.
bool anyEnforced(const System& system, const State& s) {
  for (int i = 0; i < system.getNumConstraints(); ++i) {
    const sinew::Constraint& c = system.getConstraint(i);
    if (c.getNumEquations() > 0 && c.isEnabled(s)) return true;
  }
  return false;
}

}  // namespace

void Coordinate::setValue(State& s, double value, bool enforceConstraints) const {
  const Binding& b = requireBound("setValue", s);
  if (b.lock->isLocked(s))
    throw std::logic_error("Coordinate '" + getName() +
                           "'::setValue: the coordinate is locked; unlock it first (setLocked(s, false))");
  if (!std::isfinite(value))
    throw std::invalid_argument("Coordinate '" + getName() + "'::setValue: value must be finite");
  s.updQ()[b.qIndex] = value;
  const System& system = *b.build->system;
  if (!enforceConstraints || !anyEnforced(system, s)) return;
  // Hold this coordinate with its lock while the others move onto the constraints.
  b.lock->lock(s, value);
  try {
    system.assemble(s, b.build->assemblyAccuracy);
  } catch (const std::exception& e) {
    b.lock->unlock(s);
    throw std::invalid_argument("Coordinate '" + getName() + "'::setValue(" + std::to_string(value) +
                                "): cannot satisfy the constraints: " + e.what());
  }
  b.lock->unlock(s);
}

double Coordinate::getSpeedValue(const State& s) const { return s.getU()[requireBound("getSpeedValue", s).uIndex]; }

void Coordinate::setSpeedValue(State& s, double speed) const {
  const Binding& b = requireBound("setSpeedValue", s);
  if (!std::isfinite(speed))
    throw std::invalid_argument("Coordinate '" + getName() + "'::setSpeedValue: speed must be finite");
  s.updU()[b.uIndex] = speed;
}

double Coordinate::getAccelerationValue(const State& s) const {
  const Binding& b = requireBound("getAccelerationValue", s);
  b.build->system->realize(s, Stage::Acceleration);
  return s.getUDot()[b.uIndex];
}

bool Coordinate::getLocked(const State& s) const { return requireBound("getLocked", s).lock->isLocked(s); }

void Coordinate::setLocked(State& s, bool locked) const {
  const Binding& b = requireBound("setLocked", s);
  if (locked) {
    if (!b.lock->isLocked(s)) b.lock->lock(s);
  } else {
    b.lock->unlock(s);
  }
}

bool Coordinate::getClamped(const State& s) const { return requireBound("getClamped", s).clamp->isClamped(s); }
void Coordinate::setClamped(State& s, bool clamped) const {
  requireBound("setClamped", s).clamp->setClamped(s, clamped);
}

bool Coordinate::isPrescribed(const State& s) const {
  const Binding& b = requireBound("isPrescribed", s);
  return b.prescribed && b.prescribed->isEnabled(s);
}
void Coordinate::setIsPrescribed(State& s, bool prescribed) const {
  const Binding& b = requireBound("setIsPrescribed", s);
  if (!b.prescribed) {
    if (!prescribed) return;
    throw std::logic_error("Coordinate '" + getName() +
                           "'::setIsPrescribed: no prescribed_function was given before initSystem()");
  }
  b.prescribed->setEnabled(s, prescribed);
}

}  // namespace sinew::model
