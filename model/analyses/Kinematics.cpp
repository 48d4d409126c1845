#include "model/analyses/Kinematics.h"

#include "model/Model.h"

namespace sinew::model {

Kinematics::Kinematics() : ComponentBase("Kinematics") {
  coordinates_ = addProperty(Property::makeStringList(
      "coordinates", {"all"}, "Names of the coordinates to record; 'all' for every one"));
}

void Kinematics::setUp(const State&) {
  const Model& m = getModel();
  recorded_.clear();
  for (const std::string& name : getStringList(coordinates_)) {
    if (name == "all") {
      recorded_.clear();
      for (int i = 0; i < m.getNumCoordinates(); ++i) recorded_.push_back(&m.getCoordinate(i));
      break;
    }
    recorded_.push_back(&m.getCoordinate(name));  // throws listing the names
  }
  std::vector<std::string> labels;
  for (const Coordinate* c : recorded_) labels.push_back(c->getName());
  for (const auto& [name, suffix] : {std::pair{"Coordinates", "q"}, {"Speeds", "u"}, {"Accelerations", "dudt"}})
    updStorage(addStorage(name, labels, suffix)).setInDegrees(getInDegrees());
  row_.resize(recorded_.size());
}

void Kinematics::record(const State& s) {
  getSystem().realize(s, Stage::Acceleration);
  auto recordEach = [&](int table, auto value) {
    for (size_t i = 0; i < recorded_.size(); ++i) {
      const double v = value(*recorded_[i]);
      row_[i] = recorded_[i]->getMotionType() == MotionType::Rotational ? angle(v) : v;
    }
    appendRow(table, s.getTime(), row_);
  };
  recordEach(0, [&](const Coordinate& c) { return c.getValue(s); });
  recordEach(1, [&](const Coordinate& c) { return c.getSpeedValue(s); });
  recordEach(2, [&](const Coordinate& c) { return c.getAccelerationValue(s); });
}

}  // namespace sinew::model
