#pragma once
// Kinematics (OpenSim's Kinematics analysis): every coordinate's value, speed and
// acceleration. Property coordinates ("all", or names). Tables (storage name /
// file suffix): Coordinates / q, Speeds / u, Accelerations / dudt; columns named
// after the coordinates; rotational ones in degrees when in_degrees (the header's
// inDegrees flag then says yes).
#include "model/analyses/Analysis.h"

namespace sinew::model {

class Coordinate;

class Kinematics final : public ComponentBase<Kinematics, Analysis> {
 public:
  Kinematics();
  const char* typeName() const override { return "Kinematics"; }
  void setCoordinates(std::vector<std::string> names) { setStringList(coordinates_, std::move(names)); }

 protected:
  void setUp(const State& s) override;
  void record(const State& s) override;

 private:
  int coordinates_;
  std::vector<const Coordinate*> recorded_;  // of this run
  std::vector<double> row_;
};

}  // namespace sinew::model
