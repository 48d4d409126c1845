#include "model/analyses/Actuation.h"

#include "model/Model.h"

namespace sinew::model {

Actuation::Actuation() : ComponentBase("Actuation") {}

void Actuation::setUp(const State&) {
  recorded_.clear();
  std::vector<std::string> labels;
  for (const Actuator* a : getModel().getActuators())
    if (a->getAppliesForce()) {
      recorded_.push_back(a);
      labels.push_back(a->getName());
    }
  addStorage("ActuatorForces", labels, "force");
  addStorage("ActuatorSpeeds", labels, "speed");
  addStorage("ActuatorPowers", labels, "power");
  row_.resize(recorded_.size());
}

void Actuation::record(const State& s) {
  getSystem().realize(s, Stage::Dynamics);
  auto recordEach = [&](int table, auto value) {
    for (size_t i = 0; i < recorded_.size(); ++i) row_[i] = value(*recorded_[i]);
    appendRow(table, s.getTime(), row_);
  };
  recordEach(0, [&](const Actuator& a) { return a.getActuation(s); });
  recordEach(1, [&](const Actuator& a) { return a.getSpeed(s); });
  recordEach(2, [&](const Actuator& a) { return a.getPower(s); });
}

}  // namespace sinew::model
