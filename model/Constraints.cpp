#include "model/Constraints.h"

#include "engine/constraints/BallConstraint.h"
#include "engine/constraints/CoordinateCouplerConstraint.h"
#include "engine/constraints/PointOnLineConstraint.h"
#include "engine/constraints/RodConstraint.h"
#include "engine/constraints/WeldConstraint.h"
#include "engine/math/MultiplierFunction.h"
#include "model/Frames.h"

namespace sinew::model {
namespace {

/// Adds an engine constraint, re-throwing its complaints with the model component named.
template <class C, class... Args>
void addEngineConstraint(BuildContext& context, const Constraint& owner, Args&&... args) {
  try {
    auto& c = context.system().addConstraint<C>(std::forward<Args>(args)...);
    c.setEnabledByDefault(owner.getIsEnforced());
  } catch (const std::invalid_argument& e) {
    owner.fail(e.what());
  }
}

}  // namespace

Constraint::Constraint(std::string name) : Component(std::move(name)) {
  isEnforced_ = addProperty(Property::makeBool("isEnforced", true, "Whether the constraint is enforced"));
}

// WeldConstraint ---------------------------------------------------------------------------------
WeldConstraint::WeldConstraint() : ComponentBase(std::string()) {
  frame1_ = addProperty(Property::makeString("socket_frame1", ""));
  frame2_ = addProperty(Property::makeString("socket_frame2", ""));
  frames_ = addProperty(Property::makeObjectList("frames", "Frame"));
}
WeldConstraint::WeldConstraint(std::string name, std::string frame1, std::string frame2) : WeldConstraint() {
  setName(std::move(name));
  setString(frame1_, std::move(frame1));
  setString(frame2_, std::move(frame2));
}
WeldConstraint::WeldConstraint(std::string name, std::string frame1, const Transform& X_1F,
                               std::string frame2, const Transform& X_2M)
    : WeldConstraint(name, name + "_frame1", name + "_frame2") {
  auto offset = [](std::string n, std::string parent, const Transform& X) {
    return std::make_unique<PhysicalOffsetFrame>(std::move(n), std::move(parent), X.p(),
                                                 X.R().toBodyFixedXYZ());
  };
  updProperty(frames_).appendToList(offset(name + "_frame1", std::move(frame1), X_1F));
  updProperty(frames_).appendToList(offset(name + "_frame2", std::move(frame2), X_2M));
}
void WeldConstraint::validate() const {
  if (getString(frame1_).empty()) failProperty("socket_frame1", "no frame given");
  if (getString(frame2_).empty()) failProperty("socket_frame2", "no frame given");
}
void WeldConstraint::addToSystem(BuildContext& context, const std::string& engineName) const {
  const FrameOnBody f1 = context.resolveFrame(*this, "socket_frame1", &getProperty(frames_));
  const FrameOnBody f2 = context.resolveFrame(*this, "socket_frame2", &getProperty(frames_));
  addEngineConstraint<sinew::WeldConstraint>(context, *this, engineName, f1.body, f1.X_BF, f2.body, f2.X_BF);
}

// Point constraints -----------------------------------------------------------------------------------
TwoBodyPointsConstraint::TwoBodyPointsConstraint(std::string name, std::string body1, const Vec3& p1,
                                                 std::string body2, const Vec3& p2)
    : Constraint(std::move(name)) {
  body1_ = addProperty(Property::makeString("socket_body_1", ""));
  body2_ = addProperty(Property::makeString("socket_body_2", ""));
  location1_ = addProperty(Property::makeVec3("location_body_1", Vec3::Zero()));
  location2_ = addProperty(Property::makeVec3("location_body_2", Vec3::Zero()));
  if (!body1.empty()) setString(body1_, std::move(body1));
  if (!body2.empty()) setString(body2_, std::move(body2));
  if (!p1.isZero(0)) setVec3(location1_, p1);
  if (!p2.isZero(0)) setVec3(location2_, p2);
}
void TwoBodyPointsConstraint::validateSockets() const {
  if (getBody1Path().empty()) failProperty("socket_body_1", "no body given");
  if (getBody2Path().empty()) failProperty("socket_body_2", "no body given");
  requireFinite(location1_);
  requireFinite(location2_);
}

void PointConstraint::validate() const { validateSockets(); }
void PointConstraint::addToSystem(BuildContext& context, const std::string& engineName) const {
  const FrameOnBody b1 = context.resolveFrame(*this, "socket_body_1");
  const FrameOnBody b2 = context.resolveFrame(*this, "socket_body_2");
  addEngineConstraint<BallConstraint>(context, *this, engineName, b1.body, Vec3(b1.X_BF * getLocation1()),
                                      b2.body, Vec3(b2.X_BF * getLocation2()));
}

ConstantDistanceConstraint::ConstantDistanceConstraint()
    : ComponentBase(std::string(), std::string(), Vec3::Zero(), std::string(), Vec3::Zero()) {
  distance_ = addProperty(Property::makeDouble("constant_distance", 0.0, "The distance to keep (m)"));
}
ConstantDistanceConstraint::ConstantDistanceConstraint(std::string name, std::string body1,
                                                       const Vec3& p1, std::string body2,
                                                       const Vec3& p2, double distance)
    : ComponentBase(std::move(name), std::move(body1), p1, std::move(body2), p2) {
  distance_ = addProperty(Property::makeDouble("constant_distance", 0.0, "The distance to keep (m)"));
  setConstantDistance(distance);
}
void ConstantDistanceConstraint::validate() const {
  validateSockets();
  requirePositive(distance_);
}
void ConstantDistanceConstraint::addToSystem(BuildContext& context, const std::string& engineName) const {
  const FrameOnBody b1 = context.resolveFrame(*this, "socket_body_1");
  const FrameOnBody b2 = context.resolveFrame(*this, "socket_body_2");
  addEngineConstraint<RodConstraint>(context, *this, engineName, b1.body, Vec3(b1.X_BF * getLocation1()),
                                     b2.body, Vec3(b2.X_BF * getLocation2()), getConstantDistance());
}

// PointOnLineConstraint ------------------------------------------------------------------------------
PointOnLineConstraint::PointOnLineConstraint() : ComponentBase(std::string()) {
  lineBody_ = addProperty(Property::makeString("socket_line_body", ""));
  followerBody_ = addProperty(Property::makeString("socket_follower_body", ""));
  direction_ = addProperty(Property::makeVec3("line_direction_vec", Vec3::Zero(), "Direction of the line in the line body"));
  pointOnLine_ = addProperty(Property::makeVec3("point_on_line", Vec3::Zero()));
  pointOnFollower_ = addProperty(Property::makeVec3("point_on_follower", Vec3::Zero()));
}
PointOnLineConstraint::PointOnLineConstraint(std::string name, std::string lineBody,
                                             const Vec3& direction, const Vec3& pointOnLine,
                                             std::string followerBody, const Vec3& pointOnFollower)
    : PointOnLineConstraint() {
  setName(std::move(name));
  setString(lineBody_, std::move(lineBody));
  setString(followerBody_, std::move(followerBody));
  setVec3(direction_, direction);
  setVec3(pointOnLine_, pointOnLine);
  setVec3(pointOnFollower_, pointOnFollower);
}
void PointOnLineConstraint::validate() const {
  if (getString(lineBody_).empty()) failProperty("socket_line_body", "no body given");
  if (getString(followerBody_).empty()) failProperty("socket_follower_body", "no body given");
  requireNonZeroVec3(direction_);
  requireFinite(pointOnLine_);
  requireFinite(pointOnFollower_);
}
void PointOnLineConstraint::addToSystem(BuildContext& context, const std::string& engineName) const {
  const FrameOnBody line = context.resolveFrame(*this, "socket_line_body");
  const FrameOnBody follower = context.resolveFrame(*this, "socket_follower_body");
  addEngineConstraint<sinew::PointOnLineConstraint>(
      context, *this, engineName, line.body, Vec3(line.X_BF.R() * getVec3(direction_)),
      Vec3(line.X_BF * getVec3(pointOnLine_)), follower.body,
      Vec3(follower.X_BF * getVec3(pointOnFollower_)));
}

// CoordinateCouplerConstraint --------------------------------------------------------------------------
CoordinateCouplerConstraint::CoordinateCouplerConstraint() : ComponentBase(std::string()) {
  function_ = addProperty(Property::makeObject("coupled_coordinates_function", "Function", false));
  independent_ = addProperty(Property::makeStringList("independent_coordinate_names", {}));
  dependent_ = addProperty(Property::makeString("dependent_coordinate_name", ""));
  scale_ = addProperty(Property::makeDouble("scale_factor", 1.0));
}
CoordinateCouplerConstraint::CoordinateCouplerConstraint(std::string name, std::vector<std::string> independent,
                                                         std::string dependent,
                                                         std::unique_ptr<FunctionComponent> f, double scale)
    : CoordinateCouplerConstraint() {
  setName(std::move(name));
  setStringList(independent_, std::move(independent));
  setString(dependent_, std::move(dependent));
  setFunction(std::move(f));
  if (scale != 1.0) setDouble(scale_, scale);
}
void CoordinateCouplerConstraint::setFunction(std::unique_ptr<FunctionComponent> f) {
  updProperty(function_).setObject(std::move(f));
}
void CoordinateCouplerConstraint::validate() const {
  getFunctionProperty(*this, getProperty(function_));
  const auto& independent = getStringList(independent_);
  if (independent.empty() || independent.size() > 6)
    failProperty("independent_coordinate_names", "expected 1 to 6 coordinate names");
  if (getString(dependent_).empty()) failProperty("dependent_coordinate_name", "no coordinate given");
  requireFinite(scale_);
}
void CoordinateCouplerConstraint::addToSystem(BuildContext& context, const std::string& engineName) const {
  std::vector<CoordinateId> independent;
  for (const auto& name : getStringList(independent_)) {
    const CoordinateSlot& slot = context.findCoordinate(*this, "independent_coordinate_names", name);
    independent.push_back({slot.body, slot.whichQ});
  }
  const CoordinateSlot& dep = context.findCoordinate(*this, "dependent_coordinate_name", getString(dependent_));
  std::shared_ptr<const sinew::Function> f =
      getFunctionProperty(*this, getProperty(function_)).createFunction();
  if (getDouble(scale_) != 1.0) f = std::make_shared<sinew::MultiplierFunction>(f->clone(), getDouble(scale_));
  if (f->argumentSize() != static_cast<int>(independent.size()))
    failProperty("independent_coordinate_names",
                 "the function takes " + std::to_string(f->argumentSize()) + " arguments; got " +
                     std::to_string(independent.size()) + " coordinates");
  addEngineConstraint<sinew::CoordinateCouplerConstraint>(context, *this, engineName, f, independent,
                                                          CoordinateId{dep.body, dep.whichQ});
}

}  // namespace sinew::model
