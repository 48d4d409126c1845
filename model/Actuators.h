#pragma once
// Actuators: forces driven by a control (category "Force"; isA("Actuator")).
// Common properties: min_control (-Inf), max_control (Inf). The control at a
// State is the actuator's own value (setControl, default 0) plus what every
// controller adds (model/Controllers.h), clamped to [min_control, max_control]
// (engine/controls/ControlledElement.h).
//   CoordinateActuator   coordinate, optimal_force (1): tau = optimal_force * control
//                        on the coordinate's mobility
//   PointActuator        body, point (0 0 0), point_is_global (false), direction
//                        (1 0 0; normalized), force_is_global (false), optimal_force (1)
//   TorqueActuator       bodyA, bodyB, axis (0 0 1; normalized), torque_is_global
//                        (true), optimal_force (1): torque on bodyA, its opposite on bodyB
#include "model/Forces.h"

namespace sinew::model {

class Actuator : public Force {
 public:
  bool isA(std::string_view category) const override;
  double getMinControl() const { return getDouble(minControl_); }
  double getMaxControl() const { return getDouble(maxControl_); }
  void setMinControl(double v) { setDouble(minControl_, v); }
  void setMaxControl(double v) { setDouble(maxControl_, v); }
  double getOptimalForce() const { return getDouble(optimalForce_); }
  void setOptimalForce(double f) { setDouble(optimalForce_, f); }

  ControlRange getControlRange() const { return {getMinControl(), getMaxControl()}; }

  /// The control in s, controllers included and clamped (realizes s to Velocity;
  /// after Model::initSystem(); throws otherwise).
  double getControl(const State& s) const;
  /// The actuator's own control (what setControl set).
  double getOwnControl(const State& s) const;
  /// Sets the actuator's own control; backs s up to Position.
  void setControl(State& s, double control) const;

  // Actuation (OpenSim's ScalarActuator; the Actuation analysis reports these) -------
  /// The actuator's scalar force or torque (after initSystem(); realizes s to Velocity).
  /// Each kind overrides it; the base throws std::logic_error naming the type.
  virtual double getActuation(const State& s) const;
  /// The speed conjugate to the actuation (actuation * speed is the power delivered).
  virtual double getSpeed(const State& s) const;
  /// Power delivered to the model: getActuation(s) * getSpeed(s) unless overridden.
  virtual double getPower(const State& s) const { return getActuation(s) * getSpeed(s); }
  /// ForceReporter: one column named after the actuator, its actuation.
  std::vector<std::string> getRecordLabels() const override { return {getName()}; }
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

  struct Binding {
    std::shared_ptr<const struct ModelBuild> build;
    const ControlledElement* element = nullptr;
  };
  void bind(Binding b) const { binding_.value = std::move(b); }
  void validate() const override;

 protected:
  explicit Actuator(std::string name);
  /// optimal_force is added by each kind after its own properties (OpenSim's order).
  int minControl_, maxControl_, optimalForce_;
  /// Throws std::logic_error naming the actuator unless it is part of the current build.
  const Binding& requireBound(const char* caller, const State& s) const;

 private:
  mutable NotCopied<Binding> binding_;
};

class CoordinateActuator final : public ComponentBase<CoordinateActuator, Actuator> {
 public:
  explicit CoordinateActuator(std::string coordinate = {});
  const char* typeName() const override { return "CoordinateActuator"; }
  const std::string& getCoordinateName() const { return getString(coordinate_); }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  /// optimal_force * control; speed: the coordinate's speed.
  double getActuation(const State& s) const override;
  double getSpeed(const State& s) const override;

 private:
  int coordinate_;
};

class PointActuator final : public ComponentBase<PointActuator, Actuator> {
 public:
  explicit PointActuator(std::string body = {});
  const char* typeName() const override { return "PointActuator"; }
  void setPoint(const Vec3& p) { setVec3(point_, p); }
  void setPointIsGlobal(bool g) { setBool(pointIsGlobal_, g); }
  void setDirection(const Vec3& d) { setVec3(direction_, d); }
  void setForceIsGlobal(bool g) { setBool(forceIsGlobal_, g); }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  /// optimal_force * control; speed: the point's velocity along the force direction.
  double getActuation(const State& s) const override;
  double getSpeed(const State& s) const override;

 private:
  int body_, point_, pointIsGlobal_, direction_, forceIsGlobal_;
};

class TorqueActuator final : public ComponentBase<TorqueActuator, Actuator> {
 public:
  TorqueActuator();
  TorqueActuator(std::string bodyA, std::string bodyB, const Vec3& axis, bool torqueIsGlobal = true);
  const char* typeName() const override { return "TorqueActuator"; }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  /// optimal_force * control; speed: bodyA's angular velocity relative to bodyB about the axis.
  double getActuation(const State& s) const override;
  double getSpeed(const State& s) const override;

 private:
  int bodyA_, bodyB_, axis_, torqueIsGlobal_;
};

}  // namespace sinew::model
