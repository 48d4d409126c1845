#pragma once
// BodyKinematics (OpenSim's BodyKinematics analysis): per body its mass center's
// position, velocity and acceleration and its orientation (body-fixed X-Y-Z angles
// of R_GB), angular velocity and angular acceleration; then the whole model's
// mass center. Properties: bodies ("all": every body and the center of mass; or
// body names and "center_of_mass"), express_results_in_body_local_frame (false:
// velocities and accelerations in ground; true: in each body's frame; positions
// and the center of mass always in ground).
// Tables (storage name / file suffix): Positions / pos_global, Velocities /
// vel_global (vel_bodyLocal), Accelerations / acc_global (acc_bodyLocal). Columns
// <body>_X, _Y, _Z, _Ox, _Oy, _Oz per body, then center_of_mass_X, _Y, _Z; angles
// and angular rates in degrees when in_degrees.
#include "engine/tree/MultibodyTree.h"
#include "model/analyses/Analysis.h"

namespace sinew::model {

class BodyKinematics final : public ComponentBase<BodyKinematics, Analysis> {
 public:
  BodyKinematics();
  const char* typeName() const override { return "BodyKinematics"; }
  void setBodies(std::vector<std::string> names) { setStringList(bodies_, std::move(names)); }
  bool getExpressResultsInLocalFrame() const { return getBool(localFrame_); }
  void setExpressResultsInLocalFrame(bool local) { setBool(localFrame_, local); }

 protected:
  void setUp(const State& s) override;
  void record(const State& s) override;

 private:
  enum class Quantity { Position, Velocity, Acceleration };
  void recordQuantity(const State& s, Quantity quantity);
  Vec3 massCenterOf(const State& s, Quantity quantity) const;

  int bodies_, localFrame_;
  std::vector<BodyIndex> recorded_;  // of this run
  bool recordCenterOfMass_ = false;
  std::vector<double> row_;
};

}  // namespace sinew::model
