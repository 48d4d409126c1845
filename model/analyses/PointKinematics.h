#pragma once
// PointKinematics (OpenSim's PointKinematics analysis): the position, velocity and
// acceleration of a point fixed on a body. Properties: body_name ("ground"),
// relative_to_body_name ("none": in ground; else the position is measured from that
// body's origin and every vector expressed in its frame), point_name ("NONAME"),
// point (0 0 0, in the body frame).
// Tables (storage name / file suffix): PointPosition / <point_name>_pos,
// PointVelocity / <point_name>_vel, PointAcceleration / <point_name>_acc; columns
// <point_name>_X, _Y, _Z.
#include "engine/tree/MultibodyTree.h"
#include "model/analyses/Analysis.h"

namespace sinew::model {

class PointKinematics final : public ComponentBase<PointKinematics, Analysis> {
 public:
  PointKinematics();
  const char* typeName() const override { return "PointKinematics"; }
  void setBodyName(std::string name) { setString(body_, std::move(name)); }
  void setRelativeToBodyName(std::string name) { setString(relativeTo_, std::move(name)); }
  void setPointName(std::string name) { setString(pointName_, std::move(name)); }
  const std::string& getPointName() const { return getString(pointName_); }
  void setPoint(const Vec3& p_BS) { setVec3(point_, p_BS); }

 protected:
  void setUp(const State& s) override;
  void record(const State& s) override;

 private:
  int body_, relativeTo_, pointName_, point_;
  BodyIndex body_B_, relativeTo_R_;  // of this run
  bool relative_ = false;
};

}  // namespace sinew::model
