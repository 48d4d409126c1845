#include "model/Joint.h"

#include <utility>
#include <limits>
#include <set>
#include <stdexcept>

#include "model/Joints.h"

namespace sinew::model {
namespace {

std::string lastSegment(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

Joint::Joint(std::string name, int numCoordinates) : Component(std::move(name)) {
  parent_ = addProperty(Property::makeString("socket_parent_frame", "", "Path to the parent frame"));
  child_ = addProperty(Property::makeString("socket_child_frame", "", "Path to the child frame"));
  coordinates_ = addProperty(Property::makeObjectList("coordinates", "Coordinate",
                                                      "The joint's generalized coordinates"));
  frames_ = addProperty(Property::makeObjectList("frames", "Frame", "Frames owned by the joint"));
  if (getName().empty()) return;  // the registry's blank joint: a reader fills the coordinates
  for (int i = 0; i < numCoordinates; ++i)
    addCoordinate(std::make_unique<Coordinate>(getName() + "_coord_" + std::to_string(i)));
}

Joint::Joint(std::string name, const std::string& parentPath, const std::string& childPath,
             int numCoordinates)
    : Joint(std::move(name), numCoordinates) {
  setParentFramePath(parentPath);
  setChildFramePath(childPath);
}

void Joint::connect(const std::string& parentPath, const Vec3& locationInParent,
                    const Vec3& orientationInParent, const std::string& childPath,
                    const Vec3& locationInChild, const Vec3& orientationInChild) {
  const std::string parentName = lastSegment(parentPath) + "_offset";
  std::string childName = lastSegment(childPath) + "_offset";
  if (childName == parentName) childName = "child_" + childName;
  addFrame(std::make_unique<PhysicalOffsetFrame>(parentName, parentPath, locationInParent,
                                                 orientationInParent));
  addFrame(std::make_unique<PhysicalOffsetFrame>(childName, childPath, locationInChild,
                                                 orientationInChild));
  setParentFramePath(parentName);
  setChildFramePath(childName);
}

int Joint::getNumCoordinates() const { return getProperty(coordinates_).getListSize(); }
const Coordinate& Joint::getCoordinate(int i) const {
  return static_cast<const Coordinate&>(getProperty(coordinates_).getListItem(i));
}
Coordinate& Joint::updCoordinate(int i) {
  return static_cast<Coordinate&>(updProperty(coordinates_).updListItem(i));
}
const Coordinate& Joint::getCoordinate(std::string_view name) const {
  if (const Component* c = getProperty(coordinates_).findListItem(name))
    return static_cast<const Coordinate&>(*c);
  std::string known;
  for (int i = 0; i < getNumCoordinates(); ++i)
    known += (i ? ", " : "") + getCoordinate(i).getName();
  fail("has no coordinate '" + std::string(name) + "'; its coordinates: " +
       (known.empty() ? "none" : known));
}
Coordinate& Joint::updCoordinate(std::string_view name) {
  return const_cast<Coordinate&>(std::as_const(*this).getCoordinate(name));
}
Coordinate& Joint::addCoordinate(std::unique_ptr<Coordinate> c) {
  return static_cast<Coordinate&>(updProperty(coordinates_).appendToList(std::move(c)));
}
int Joint::getNumFrames() const { return getProperty(frames_).getListSize(); }
const PhysicalOffsetFrame& Joint::getFrame(int i) const {
  return static_cast<const PhysicalOffsetFrame&>(getProperty(frames_).getListItem(i));
}
PhysicalOffsetFrame& Joint::addFrame(std::unique_ptr<PhysicalOffsetFrame> f) {
  return static_cast<PhysicalOffsetFrame&>(updProperty(frames_).appendToList(std::move(f)));
}

void Joint::validate() const {
  if (getParentFramePath().empty()) failProperty("socket_parent_frame", "no parent frame given");
  if (getChildFramePath().empty()) failProperty("socket_child_frame", "no child frame given");
  const int required = requiredNumCoordinates();
  if (getNumCoordinates() != required)
    fail("has " + std::to_string(getNumCoordinates()) + " coordinates in 'coordinates', expected " +
         std::to_string(required));
  std::set<std::string> names;
  for (int i = 0; i < getNumCoordinates(); ++i)
    if (!names.insert(getCoordinate(i).getName()).second)
      fail("coordinate name '" + getCoordinate(i).getName() + "' appears twice in 'coordinates'");
}

// EllipsoidJoint ---------------------------------------------------------------------------
EllipsoidJoint::EllipsoidJoint(std::string name) : FixedJoint(std::move(name)) {
  radii_ = addProperty(Property::makeVec3("radii_x_y_z", Vec3::Constant(std::numeric_limits<double>::quiet_NaN()),
                                          "Radii of the ellipsoid along the parent frame's X, Y, Z (m)"));
}
EllipsoidJoint::EllipsoidJoint(std::string name, const std::string& parentPath,
                               const std::string& childPath, const Vec3& radii)
    : EllipsoidJoint(std::move(name)) {
  setParentFramePath(parentPath);
  setChildFramePath(childPath);
  setRadii(radii);
}
void EllipsoidJoint::validate() const {
  Joint::validate();
  const Vec3& r = getRadii();
  if (!r.allFinite() || r.minCoeff() <= 0) failProperty("radii_x_y_z", "radii must be finite and > 0");
}
Mobilizer EllipsoidJoint::createMobilizer() const {
  validate();
  return EllipsoidMobilizer(getRadii());
}

}  // namespace sinew::model
