#include "model/analyses/BodyKinematics.h"

#include "model/Model.h"

namespace sinew::model {
namespace {

const char* const kCenterOfMass = "center_of_mass";

}  // namespace

BodyKinematics::BodyKinematics() : ComponentBase("BodyKinematics") {
  bodies_ = addProperty(Property::makeStringList(
      "bodies", {"all"}, "Bodies to record; 'all' for every body and the center of mass, "
                         "'center_of_mass' for the model's mass center"));
  localFrame_ = addProperty(Property::makeBool(
      "express_results_in_body_local_frame", false,
      "Velocities and accelerations in each body's frame instead of ground"));
}

void BodyKinematics::setUp(const State&) {
  const Model& m = getModel();
  recorded_.clear();
  recordCenterOfMass_ = false;
  std::vector<std::string> names;
  for (const std::string& name : getStringList(bodies_)) {
    if (name == "all") {
      recorded_.clear();
      names.clear();
      for (int i = 0; i < m.getNumBodies(); ++i) {
        names.push_back(m.getBody(i).getName());
        recorded_.push_back(m.getBodyIndex(names.back()));
      }
      recordCenterOfMass_ = true;
      break;
    }
    if (name == kCenterOfMass) {
      recordCenterOfMass_ = true;
      continue;
    }
    recorded_.push_back(m.getBodyIndex(name));  // throws listing the bodies
    names.push_back(name);
  }
  if (recordCenterOfMass_ && !(getSystem().getTree().calcSystemMass() > 0))
    fail("the model has no mass, so its center of mass is undefined; remove 'center_of_mass' "
         "(and 'all') from bodies");
  std::vector<std::string> labels;
  for (const std::string& name : names)
    for (const char* axis : {"_X", "_Y", "_Z", "_Ox", "_Oy", "_Oz"}) labels.push_back(name + axis);
  if (recordCenterOfMass_)
    for (const char* axis : {"_X", "_Y", "_Z"}) labels.push_back(std::string(kCenterOfMass) + axis);
  const std::string frame = getExpressResultsInLocalFrame() ? "_bodyLocal" : "_global";
  updStorage(addStorage("Positions", labels, "pos_global")).setInDegrees(getInDegrees());
  updStorage(addStorage("Velocities", labels, "vel" + frame)).setInDegrees(getInDegrees());
  updStorage(addStorage("Accelerations", labels, "acc" + frame)).setInDegrees(getInDegrees());
  row_.resize(labels.size());
}

Vec3 BodyKinematics::massCenterOf(const State& s, Quantity quantity) const {
  const MultibodyTree& tree = getSystem().getTree();
  Vec3 sum = Vec3::Zero();
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const MassProperties& mp = tree.getBody(BodyIndex(b)).massProperties;
    const Vec3 v = quantity == Quantity::Position   ? tree.findStationLocationInGround(s, BodyIndex(b), mp.p_BBc)
                   : quantity == Quantity::Velocity ? tree.findStationVelocityInGround(s, BodyIndex(b), mp.p_BBc)
                                                    : tree.findStationAccelerationInGround(s, BodyIndex(b), mp.p_BBc);
    sum += mp.mass * v;
  }
  return sum / tree.calcSystemMass();
}

void BodyKinematics::recordQuantity(const State& s, Quantity quantity) {
  // Inputs: s at Acceleration. Outputs: one row of the quantity's table.
  const MultibodyTree& tree = getSystem().getTree();
  const bool local = getExpressResultsInLocalFrame() && quantity != Quantity::Position;
  size_t k = 0;
  for (BodyIndex b : recorded_) {
    const Vec3& p_BBc = tree.getBody(b).massProperties.p_BBc;
    const Transform& X_GB = tree.getBodyTransform(s, b);
    Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
    switch (quantity) {
      case Quantity::Position:
        linear = tree.findStationLocationInGround(s, b, p_BBc);
        angular = X_GB.R().toBodyFixedXYZ();
        break;
      case Quantity::Velocity:
        linear = tree.findStationVelocityInGround(s, b, p_BBc);
        angular = tree.getBodyVelocity(s, b).head<3>();
        break;
      case Quantity::Acceleration:
        linear = tree.findStationAccelerationInGround(s, b, p_BBc);
        angular = tree.getBodyAcceleration(s, b).head<3>();
        break;
    }
    if (local) {
      linear = X_GB.R().matrix().transpose() * linear;
      angular = X_GB.R().matrix().transpose() * angular;
    }
    for (int i = 0; i < 3; ++i) row_[k + size_t(i)] = linear[i];
    for (int i = 0; i < 3; ++i) row_[k + 3 + size_t(i)] = angle(angular[i]);
    k += 6;
  }
  if (recordCenterOfMass_) {
    const Vec3 c = massCenterOf(s, quantity);
    for (int i = 0; i < 3; ++i) row_[k + size_t(i)] = c[i];
  }
  appendRow(static_cast<int>(quantity), s.getTime(), row_);
}

void BodyKinematics::record(const State& s) {
  getSystem().realize(s, Stage::Acceleration);
  for (Quantity q : {Quantity::Position, Quantity::Velocity, Quantity::Acceleration}) recordQuantity(s, q);
}

}  // namespace sinew::model
