#pragma once
// Coordinate: one generalized coordinate of a joint (owned by the joint's
// `coordinates` list). Properties, OpenSim's order and defaults:
//   default_value (0), default_speed_value (0)       rad or m (rad/s or m/s)
//   range (-10 10)                                    [min, max]
//   clamped (false), locked (false)
//   prescribed_function (Object, Function, optional), prescribed (false)
//   is_free_to_satisfy_constraints (false)            kept; not used by the engine yet
//
// After Model::initSystem() a coordinate reads and writes its value and speed
// on a State of that model: the q and u slots of its joint's mobilizer (for
// Ball, Free and Ellipsoid rotations the speed is the angular-velocity
// component in the parent frame F, not the angle rate, as in OpenSim). Every
// State access throws std::logic_error when the model was never built, was
// changed structurally since, or the State belongs to another build.
#include <memory>

#include "engine/state/State.h"
#include "model/Functions.h"

namespace sinew {
class System;
class CoordinateLock;
class CoordinateClamp;
class Constraint;
}  // namespace sinew

namespace sinew::model {

enum class MotionType { Undefined, Rotational, Translational, Coupled };
const char* motionTypeName(MotionType type);

struct ModelBuild;

class Coordinate final : public ComponentBase<Coordinate> {
 public:
  Coordinate();
  explicit Coordinate(std::string name, double defaultValue = 0.0, double min = -10.0, double max = 10.0);
  const char* typeName() const override { return "Coordinate"; }
  const char* category() const override { return "Coordinate"; }

  // Properties ---------------------------------------------------------------------
  double getDefaultValue() const { return getDouble(defaultValue_); }
  void setDefaultValue(double v) { setDouble(defaultValue_, v); }
  double getDefaultSpeedValue() const { return getDouble(defaultSpeed_); }
  void setDefaultSpeedValue(double v) { setDouble(defaultSpeed_, v); }
  double getRangeMin() const { return getDoubleList(range_)[0]; }
  double getRangeMax() const { return getDoubleList(range_)[1]; }
  void setRange(double min, double max) { setDoubleList(range_, {min, max}); }
  void setRange(const double range[2]) { setRange(range[0], range[1]); }
  bool getDefaultClamped() const { return getBool(clamped_); }
  void setDefaultClamped(bool c) { setBool(clamped_, c); }
  bool getDefaultLocked() const { return getBool(locked_); }
  void setDefaultLocked(bool l) { setBool(locked_, l); }
  bool getDefaultIsPrescribed() const { return getBool(prescribed_); }
  void setDefaultIsPrescribed(bool p) { setBool(prescribed_, p); }
  bool hasPrescribedFunction() const;
  const FunctionComponent& getPrescribedFunction() const;
  /// Sets the function (and leaves `prescribed` as it is, as OpenSim does).
  void setPrescribedFunction(std::unique_ptr<FunctionComponent> f);
  /// range min <= max, values finite; prescribed requires a function.
  void validate() const override;

  // Built model (after Model::initSystem()) -------------------------------------------
  /// From the joint kind (or the CustomJoint transform).
  MotionType getMotionType() const;
  /// Index into the State's q and u.
  int getQIndex() const;
  int getUIndex() const;
  double getValue(const State& s) const;
  /// Writes q (backs the State up to Time). With enforceConstraints (OpenSim's
  /// default) and constraints enforced in s, the other coordinates are then
  /// assembled onto them while this one is held at `value` (pass false when
  /// setting several coordinates, then call Model::assemble(s) once). Throws
  /// std::logic_error when locked; std::invalid_argument naming the constraint
  /// when the assembly fails (q is then restored).
  void setValue(State& s, double value, bool enforceConstraints = true) const;
  double getSpeedValue(const State& s) const;
  void setSpeedValue(State& s, double speed) const;
  /// udot of the coordinate's mobility (Acceleration stage; realizes it).
  double getAccelerationValue(const State& s) const;
  bool getLocked(const State& s) const;
  /// Locks at the current value (engine CoordinateLock), or unlocks.
  void setLocked(State& s, bool locked) const;
  bool getClamped(const State& s) const;
  void setClamped(State& s, bool clamped) const;
  /// Whether the prescribed motion constraint is enforced.
  bool isPrescribed(const State& s) const;
  void setIsPrescribed(State& s, bool prescribed) const;

  /// What initSystem() binds (internal).
  struct Binding {
    std::shared_ptr<const ModelBuild> build;
    int qIndex = -1, uIndex = -1;
    MotionType motionType = MotionType::Undefined;
    const CoordinateLock* lock = nullptr;
    const CoordinateClamp* clamp = nullptr;
    const sinew::Constraint* prescribed = nullptr;
  };
  void bind(Binding b) const { binding_.value = std::move(b); }

 private:
  const Binding& requireBound(const char* caller) const;
  const Binding& requireBound(const char* caller, const State& s) const;

  int defaultValue_, defaultSpeed_, range_, clamped_, locked_, prescribedFunction_, prescribed_,
      freeToSatisfy_;
  mutable NotCopied<Binding> binding_;
};

}  // namespace sinew::model
