#pragma once
// Actuation (OpenSim's Actuation analysis): per actuator that applies force, its
// actuation (force or torque, Actuator::getActuation), speed (getSpeed) and power
// delivered to the model (getPower: actuation x speed). Tables (storage name / file
// suffix): ActuatorForces / force, ActuatorSpeeds / speed, ActuatorPowers / power;
// columns named after the actuators; SI units (rad/s, never degrees, as OpenSim).
#include "model/analyses/Analysis.h"

namespace sinew::model {

class Actuator;

class Actuation final : public ComponentBase<Actuation, Analysis> {
 public:
  Actuation();
  const char* typeName() const override { return "Actuation"; }

 protected:
  void setUp(const State& s) override;
  void record(const State& s) override;

 private:
  std::vector<const Actuator*> recorded_;  // of this run
  std::vector<double> row_;
};

}  // namespace sinew::model
