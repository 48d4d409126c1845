#include "model/Paths.h"

#include <stdexcept>

namespace sinew::model {
namespace {

constexpr const char* kAxisCoordinates[3] = {"socket_x_coordinate", "socket_y_coordinate",
                                             "socket_z_coordinate"};
constexpr const char* kAxisFunctions[3] = {"x_location", "y_location", "z_location"};

/// The path coordinate named by `property`; refuses a rotation whose rate is not its speed.
PathCoordinate pathCoordinate(BuildContext& context, const Component& owner,
                              const char* property, const std::string& name) {
  const CoordinateSlot& slot = context.findCoordinate(owner, property, name);
  if (!slot.qDotIsU)
    owner.failProperty(property, "a path point cannot follow a Ball, Free or Ellipsoid rotation "
                                 "coordinate (its speed is not its rate)");
  return PathCoordinate::of(context.tree(), slot.body, slot.whichQ);
}

}  // namespace

// AbstractPathPoint -----------------------------------------------------------------------
AbstractPathPoint::AbstractPathPoint(std::string name) : Component(std::move(name)) {
  parentFrame_ = addProperty(Property::makeString("socket_parent_frame", "",
                                                  "The frame the point is fixed in"));
}

void AbstractPathPoint::validate() const {
  if (getParentFrame().empty()) failProperty("socket_parent_frame", "no frame given");
}

// PathPoint --------------------------------------------------------------------------------
PathPoint::PathPoint() : ComponentBase(std::string()) {
  location_ = addProperty(Property::makeVec3("location", Vec3::Zero(), "In the parent frame (m)"));
}

PathPoint::PathPoint(std::string name, std::string parentFrame, const Vec3& location)
    : PathPoint() {
  setName(std::move(name));
  setParentFrame(std::move(parentFrame));
  setLocation(location);
}

void PathPoint::validate() const {
  AbstractPathPoint::validate();
  requireFinite(location_);
}

sinew::PathPoint PathPoint::createPoint(BuildContext& context) const {
  const FrameOnBody frame = context.resolveFrame(*this, "socket_parent_frame");
  return sinew::PathPoint::fixed(getName(), frame.body, frame.X_BF * getLocation());
}

// ConditionalPathPoint ---------------------------------------------------------------------
ConditionalPathPoint::ConditionalPathPoint() : ComponentBase(std::string()) {
  location_ = addProperty(Property::makeVec3("location", Vec3::Zero(), "In the parent frame (m)"));
  coordinate_ = addProperty(Property::makeString("socket_coordinate", ""));
  range_ = addProperty(Property::makeDoubleList(
      "range", {-0.1, 0.1}, "Active while the coordinate lies in [min, max] (rad or m)", 2));
}

ConditionalPathPoint::ConditionalPathPoint(std::string name, std::string parentFrame,
                                           const Vec3& location, std::string coordinate,
                                           double rangeMin, double rangeMax)
    : ConditionalPathPoint() {
  setName(std::move(name));
  setParentFrame(std::move(parentFrame));
  setVec3(location_, location);
  setString(coordinate_, std::move(coordinate));
  setDoubleList(range_, {rangeMin, rangeMax});
}

void ConditionalPathPoint::validate() const {
  AbstractPathPoint::validate();
  requireFinite(location_);
  requireFinite(range_);
  if (getString(coordinate_).empty()) failProperty("socket_coordinate", "no coordinate given");
  const std::vector<double>& range = getDoubleList(range_);
  if (range[0] > range[1]) failProperty("range", "min must not exceed max");
}

sinew::PathPoint ConditionalPathPoint::createPoint(BuildContext& context) const {
  const FrameOnBody frame = context.resolveFrame(*this, "socket_parent_frame");
  const std::vector<double>& range = getDoubleList(range_);
  return sinew::PathPoint::conditional(
      getName(), frame.body, frame.X_BF * getVec3(location_),
      pathCoordinate(context, *this, "socket_coordinate", getString(coordinate_)), range[0],
      range[1]);
}

// MovingPathPoint --------------------------------------------------------------------------
MovingPathPoint::MovingPathPoint() : ComponentBase(std::string()) {
  for (int k = 0; k < 3; ++k) coordinates_[k] = addProperty(Property::makeString(kAxisCoordinates[k], ""));
  for (int k = 0; k < 3; ++k)
    functions_[k] = addProperty(Property::makeObject(kAxisFunctions[k], "Function", true,
                                                     "Location component as a function of its coordinate (m)"));
}

MovingPathPoint::MovingPathPoint(std::string name, std::string parentFrame) : MovingPathPoint() {
  setName(std::move(name));
  setParentFrame(std::move(parentFrame));
}

void MovingPathPoint::setLocationFunction(int axis, std::string coordinate,
                                          std::unique_ptr<FunctionComponent> function) {
  if (axis < 0 || axis > 2)
    throw std::invalid_argument(describe() + ": axis must be 0, 1 or 2, got " + std::to_string(axis));
  setString(coordinates_[axis], std::move(coordinate));
  updProperty(functions_[axis]).setObject(std::move(function));
}

void MovingPathPoint::validate() const {
  AbstractPathPoint::validate();
  for (int k = 0; k < 3; ++k) {
    const bool hasFunction = getProperty(functions_[k]).hasObject();
    if (hasFunction && getString(coordinates_[k]).empty())
      failProperty(kAxisCoordinates[k], std::string("no coordinate given for ") + kAxisFunctions[k]);
    if (hasFunction) getProperty(functions_[k]).getObject().validate();
  }
}

sinew::PathPoint MovingPathPoint::createPoint(BuildContext& context) const {
  const FrameOnBody frame = context.resolveFrame(*this, "socket_parent_frame");
  if (!frame.X_BF.p().isZero() || !frame.X_BF.R().matrix().isIdentity())
    failProperty("socket_parent_frame",
                 "a MovingPathPoint must be on a body itself, not on an offset frame");
  std::array<std::unique_ptr<Function>, 3> functions;
  std::array<PathCoordinate, 3> coordinates;
  for (int k = 0; k < 3; ++k) {
    const Property& f = getProperty(functions_[k]);
    if (!f.hasObject()) continue;
    functions[k] = static_cast<const FunctionComponent&>(f.getObject()).createFunction();
    coordinates[k] = pathCoordinate(context, *this, kAxisCoordinates[k], getString(coordinates_[k]));
  }
  return sinew::PathPoint::moving(getName(), frame.body, Vec3::Zero(), std::move(functions),
                                  coordinates);
}

// PathWrap ---------------------------------------------------------------------------------
PathWrap::PathWrap() : ComponentBase(std::string()) {
  wrapObject_ = addProperty(Property::makeString("wrap_object", ""));
  method_ = addProperty(Property::makeString("method", "hybrid"));
  range_ = addProperty(Property::makeDoubleList("range", {-1, -1}, {}, 2));
}

// GeometryPath -----------------------------------------------------------------------------
GeometryPath::GeometryPath() : ComponentBase(std::string("path")) {
  points_ = addProperty(Property::makeObjectList("pathpoints", "PathPoint",
                                                 "The points, in order", "PathPointSet"));
  wraps_ = addProperty(Property::makeObjectList("pathwraps", "PathWrap", {}, "PathWrapSet"));
  appearance_ = addProperty(
      Property::makeObject("Appearance", "Appearance", true, {}, XmlForm::InlineObject));
  defaultColor_ = addProperty(Property::makeVec3("default_color", Vec3(0.8, 0.1, 0.1)));
}

const AbstractPathPoint& GeometryPath::getPathPoint(int i) const {
  return static_cast<const AbstractPathPoint&>(getProperty(points_).getListItem(i));
}

AbstractPathPoint& GeometryPath::appendPathPoint(std::unique_ptr<AbstractPathPoint> point) {
  return static_cast<AbstractPathPoint&>(updProperty(points_).appendToList(std::move(point)));
}

PathPoint& GeometryPath::appendNewPathPoint(std::string name, std::string parentFrame,
                                            const Vec3& location) {
  return static_cast<PathPoint&>(appendPathPoint(
      std::make_unique<PathPoint>(std::move(name), std::move(parentFrame), location)));
}

void GeometryPath::validate() const {
  if (getNumPathPoints() < 2)
    failProperty("pathpoints", "a path needs at least two points, got " +
                                     std::to_string(getNumPathPoints()));
  for (int i = 0; i < getNumPathPoints(); ++i) getPathPoint(i).validate();
}

sinew::GeometryPath GeometryPath::createPath(BuildContext& context, const Component& owner) const {
  validate();
  if (getNumPathWraps() > 0)
    context.warnOnce("path wrapping",
                     owner.describe() + " (and every other path with a PathWrap): wrapping over "
                                        "wrap objects is not simulated yet; such paths run as "
                                        "straight lines through their points");
  std::vector<sinew::PathPoint> points;
  points.reserve(getNumPathPoints());
  for (int i = 0; i < getNumPathPoints(); ++i) points.push_back(getPathPoint(i).createPoint(context));
  try {
    return sinew::GeometryPath(context.tree(), std::move(points), owner.getName());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(owner.describe() + ": " + e.what());
  }
}

}  // namespace sinew::model
