#include "model/analyses/PointKinematics.h"

#include "model/Model.h"

namespace sinew::model {
namespace {

/// "b", "/bodyset/b" or "/ground" -> the body's name.
std::string bodyName(const std::string& nameOrPath) {
  const auto slash = nameOrPath.find_last_of('/');
  return slash == std::string::npos ? nameOrPath : nameOrPath.substr(slash + 1);
}

}  // namespace

PointKinematics::PointKinematics() : ComponentBase("PointKinematics") {
  body_ = addProperty(Property::makeString("body_name", "ground", "Body the point is fixed on"));
  relativeTo_ = addProperty(Property::makeString(
      "relative_to_body_name", "none", "Body in whose frame the results are expressed ('none': ground)"));
  pointName_ = addProperty(Property::makeString("point_name", "NONAME", "Name used in the column labels"));
  point_ = addProperty(Property::makeVec3("point", Vec3::Zero(), "The point, in the body frame (m)"));
}

void PointKinematics::setUp(const State&) {
  requireFinite(point_);
  if (getPointName().empty() || getPointName().find_first_of(" \t") != std::string::npos)
    failProperty("point_name", "must be non-empty and free of whitespace (it names the columns)");
  const Model& m = getModel();
  body_B_ = m.getBodyIndex(bodyName(getString(body_)));  // throws listing the bodies
  const std::string relative = getString(relativeTo_);
  relative_ = !relative.empty() && relative != "none";
  if (relative_) relativeTo_R_ = m.getBodyIndex(bodyName(relative));
  const std::vector<std::string> labels{getPointName() + "_X", getPointName() + "_Y", getPointName() + "_Z"};
  addStorage("PointPosition", labels, getPointName() + "_pos");
  addStorage("PointVelocity", labels, getPointName() + "_vel");
  addStorage("PointAcceleration", labels, getPointName() + "_acc");
}

void PointKinematics::record(const State& s) {
  const MultibodyTree& tree = getSystem().getTree();
  getSystem().realize(s, Stage::Acceleration);
  const Vec3& p_BS = getVec3(point_);
  Vec3 p = tree.findStationLocationInGround(s, body_B_, p_BS);
  Vec3 v = tree.findStationVelocityInGround(s, body_B_, p_BS);
  Vec3 a = tree.findStationAccelerationInGround(s, body_B_, p_BS);
  if (relative_) {
    const Transform& X_GR = tree.getBodyTransform(s, relativeTo_R_);
    const Mat33 R_RG = X_GR.R().matrix().transpose();
    p = X_GR.inverse() * p;
    v = R_RG * v;
    a = R_RG * a;
  }
  appendRow(0, s.getTime(), p);
  appendRow(1, s.getTime(), v);
  appendRow(2, s.getTime(), a);
}

}  // namespace sinew::model
