#include "model/CustomJoint.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

#include "engine/math/Constant.h"
#include "engine/math/LinearFunction.h"

namespace sinew::model {
namespace {

const char* const kAxisNames[6] = {"rotation1", "rotation2", "rotation3",
                                   "translation1", "translation2", "translation3"};

/// The function of an axis as the mobilizer takes it (OpenSim's defaults when absent).
std::shared_ptr<const sinew::Function> axisFunction(const CustomJoint& joint, const TransformAxis& axis) {
  const size_t n = axis.getCoordinateNames().size();
  if (axis.hasFunction()) {
    auto f = axis.getFunction().createSharedFunction();
    if (n == 0) {
      // No coordinates: a constant displacement (or none). OpenSim's files write
      // it as a Constant or as, e.g., a MultiplierFunction of a Constant; any
      // function is evaluated once, with its arguments at zero.
      const std::vector<double> zeros(static_cast<size_t>(std::max(0, f->argumentSize())), 0.0);
      const double value = f->calcValue(zeros);
      if (!std::isfinite(value))
        joint.fail(std::string("TransformAxis '") + axis.getName() +
                   "' has no coordinates and its function is not finite at 0; give a finite "
                   "constant");
      if (value == 0.0) return nullptr;
      return std::make_shared<sinew::Constant>(value, 0);
    }
    return f;
  }
  if (n == 0) return nullptr;
  if (n == 1) return std::make_shared<sinew::LinearFunction>(1.0, 0.0);
  joint.fail(std::string("TransformAxis '") + axis.getName() + "' has " + std::to_string(n) +
             " coordinates but no function; give a function of them");
}

/// Whether `axis` uses coordinate `name` through a LinearFunction of slope +-1.
bool isUnitLinear(const TransformAxis& axis, const std::string& name) {
  const auto& names = axis.getCoordinateNames();
  if (names.size() != 1 || names[0] != name) return false;
  if (!axis.hasFunction()) return true;  // the default LinearFunction(1, 0)
  const auto* linear = dynamic_cast<const LinearFunction*>(&axis.getFunction());
  return linear && std::abs(std::abs(linear->getSlope()) - 1.0) < 1e-12;
}

bool usesCoordinate(const TransformAxis& axis, const std::string& name) {
  for (const auto& n : axis.getCoordinateNames())
    if (n == name) return true;
  return false;
}

}  // namespace

// TransformAxis -------------------------------------------------------------------------------
TransformAxis::TransformAxis() {
  coordinates_ = addProperty(Property::makeStringList("coordinates", {}, "Names of the coordinates"));
  axis_ = addProperty(Property::makeVec3("axis", Vec3::UnitX(), "Rotation or translation axis in the parent frame"));
  function_ = addProperty(Property::makeObject("function", "Function", true, {}, XmlForm::NamedObject));
}
TransformAxis::TransformAxis(std::string name, const Vec3& axis) : TransformAxis() {
  setName(std::move(name));
  // The default of this axis slot (X, Y or Z); not marked as set.
  updProperty(axis_).setVec3(axis);
  updProperty(axis_).setIsSet(false);
}
bool TransformAxis::hasFunction() const { return getProperty(function_).hasObject(); }
const FunctionComponent& TransformAxis::getFunction() const {
  return getFunctionProperty(*this, getProperty(function_));
}
void TransformAxis::setFunction(std::unique_ptr<FunctionComponent> f) {
  updProperty(function_).setObject(std::move(f));
}
void TransformAxis::validate() const { requireFinite(axis_); }

// SpatialTransform -----------------------------------------------------------------------------
SpatialTransform::SpatialTransform() {
  for (int i = 0; i < 6; ++i) {
    axes_[i] = addProperty(Property::makeObject(kAxisNames[i], "TransformAxis", false, {},
                                                XmlForm::NamedObject));
    updProperty(axes_[i]).setObject(
        std::make_unique<TransformAxis>(kAxisNames[i], Vec3::Unit(i % 3)));
    updProperty(axes_[i]).setIsSet(false);
  }
}
const TransformAxis& SpatialTransform::getAxis(int i) const {
  return static_cast<const TransformAxis&>(getProperty(axes_.at(i)).getObject());
}
TransformAxis& SpatialTransform::updAxis(int i) {
  updProperty(axes_.at(i)).setIsSet(true);
  return static_cast<TransformAxis&>(updProperty(axes_.at(i)).updObject());
}

// CustomJoint -------------------------------------------------------------------------------------
CustomJoint::CustomJoint() : ComponentBase(std::string(), 0) {
  transform_ = addProperty(Property::makeObject("SpatialTransform", "SpatialTransform", false, {},
                                                XmlForm::InlineObject));
  updProperty(transform_).setObject(std::make_unique<SpatialTransform>());
}

CustomJoint::CustomJoint(std::string name, const std::string& parentPath,
                         const std::string& childPath, const std::vector<std::string>& coordinateNames)
    : CustomJoint() {
  setName(std::move(name));
  setParentFramePath(parentPath);
  setChildFramePath(childPath);
  for (const auto& c : coordinateNames) addCoordinate(std::make_unique<Coordinate>(c));
}

const SpatialTransform& CustomJoint::getSpatialTransform() const {
  return static_cast<const SpatialTransform&>(getProperty(transform_).getObject());
}
SpatialTransform& CustomJoint::updSpatialTransform() {
  return static_cast<SpatialTransform&>(updProperty(transform_).updObject());
}

int CustomJoint::requiredNumCoordinates() const {
  const int n = getNumCoordinates();
  return n >= 1 && n <= 6 ? n : (n < 1 ? 1 : 6);
}

MotionType CustomJoint::coordinateMotionType(int i) const {
  const std::string& name = getCoordinate(i).getName();
  const SpatialTransform& t = getSpatialTransform();
  for (int a = 0; a < 3; ++a)
    if (isUnitLinear(t.getAxis(a), name)) return MotionType::Rotational;
  for (int a = 3; a < 6; ++a)
    if (isUnitLinear(t.getAxis(a), name)) return MotionType::Translational;
  return MotionType::Coupled;
}

void CustomJoint::validate() const {
  Joint::validate();
  const SpatialTransform& t = getSpatialTransform();
  for (int a = 0; a < 6; ++a) {
    const TransformAxis& axis = t.getAxis(a);
    const bool used = axis.hasFunction() || !axis.getCoordinateNames().empty();
    if (used && (!axis.getAxis().allFinite() || axis.getAxis().norm() == 0))
      fail(std::string("TransformAxis '") + kAxisNames[a] + "': property 'axis' = " +
           axis.getProperty("axis").toText() + ": must be finite and non-zero");
    for (const auto& name : axis.getCoordinateNames()) getCoordinate(name);  // throws naming it
  }
  for (int i = 0; i < getNumCoordinates(); ++i) {
    const std::string& name = getCoordinate(i).getName();
    bool used = false;
    for (int a = 0; a < 6; ++a) used = used || usesCoordinate(t.getAxis(a), name);
    if (!used)
      fail("coordinate '" + name + "' drives no TransformAxis of the SpatialTransform; "
           "remove it or add it to an axis (its mobility would have no inertia)");
  }
}

namespace {

/// Whether `axis` is q itself: no function (the default identity), or a
/// LinearFunction of slope exactly 1 and intercept 0.
bool isIdentityOfCoordinate(const TransformAxis& axis) {
  if (axis.getCoordinateNames().size() != 1) return false;
  if (!axis.hasFunction()) return true;
  const auto* linear = dynamic_cast<const LinearFunction*>(&axis.getFunction());
  return linear && linear->getSlope() == 1.0 && linear->getIntercept() == 0.0;
}

/// A rotation taking `from` (a unit vector) onto the unit vector along `to`.
Rotation rotationTaking(const Vec3& from, const Vec3& to) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(from, to.normalized());
  return Rotation::fromApproximateMatrix(q.toRotationMatrix());
}

}  // namespace

Joint::PlacedMobilizer CustomJoint::createPlacedMobilizer() const {
  Mobilizer general = createMobilizer();  // validates
  if (getNumCoordinates() != 1) return {std::move(general), Rotation()};
  const SpatialTransform& t = getSpatialTransform();
  int moving = -1;
  for (int a = 0; a < 6; ++a) {
    if (!axisFunction(*this, t.getAxis(a))) continue;  // no displacement
    if (moving >= 0) return {std::move(general), Rotation()};
    moving = a;
  }
  if (moving < 0 || !isIdentityOfCoordinate(t.getAxis(moving))) return {std::move(general), Rotation()};
  const Vec3 direction = t.getAxis(moving).getAxis();
  if (moving < 3) return {PinMobilizer{}, rotationTaking(Vec3::UnitZ(), direction)};
  return {SliderMobilizer{}, rotationTaking(Vec3::UnitX(), direction)};
}

Mobilizer CustomJoint::createMobilizer() const {
  validate();
  std::array<FunctionBasedAxis, 6> axes;
  const SpatialTransform& t = getSpatialTransform();
  for (int a = 0; a < 6; ++a) {
    const TransformAxis& axis = t.getAxis(a);
    axes[a].function = axisFunction(*this, axis);
    // An axis that does not move keeps its slot's unit direction (its own may be 0 0 0).
    axes[a].axis = axes[a].function ? axis.getAxis() : Vec3(Vec3::Unit(a % 3));
    if (!axes[a].function) continue;
    for (const auto& name : axis.getCoordinateNames()) {
      int index = 0;
      while (getCoordinate(index).getName() != name) ++index;
      axes[a].coordinates.push_back(index);
    }
  }
  try {
    return FunctionBasedMobilizer(getNumCoordinates(), axes);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

}  // namespace sinew::model
