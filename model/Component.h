#pragma once
// Component: the base of everything in a model (bodies, joints, coordinates,
// forces, functions, geometry, ...). A component has a name (the XML `name`
// attribute), a type name equal to OpenSim's XML tag ("PinJoint"), a category
// ("Joint") that Object / ObjectList properties check, and a table of
// reflective properties (Property.h) in declaration order, which is the order
// OpenSim writes them. clone() is a deep copy; validate() throws
// std::invalid_argument naming the component, the property and the value:
//   "Body 'femur_r': property 'mass' = -1: mass must be >= 0"
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/Property.h"

namespace sinew::model {

class Component {
 public:
  virtual ~Component() = default;

  /// OpenSim's XML tag, e.g. "PinJoint", "Body", "LinearFunction".
  virtual const char* typeName() const = 0;
  /// "Body", "Frame", "Joint", "Coordinate", "Force", "Constraint", "Function",
  /// "Geometry", "Marker", "Model", ... Body and Ground are also Frames (isA).
  virtual const char* category() const = 0;
  /// True when this component belongs to `category` (its own, or a broader one:
  /// a Body is a "Frame", an Actuator is a "Force").
  virtual bool isA(std::string_view category) const;
  virtual std::unique_ptr<Component> clone() const = 0;

  const std::string& getName() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }

  // Property table -----------------------------------------------------------------
  int getNumProperties() const { return static_cast<int>(properties_.size()); }
  const Property& getProperty(int i) const;
  Property& updProperty(int i);
  /// Null when absent.
  const Property* findProperty(std::string_view name) const;
  Property* updFindProperty(std::string_view name);
  /// Throws std::invalid_argument listing the property names when absent.
  const Property& getProperty(std::string_view name) const;
  Property& updProperty(std::string_view name);

  /// Checks this component's properties (not those of owned components; Model
  /// validates the whole tree). Throws std::invalid_argument (see above).
  virtual void validate() const {}
  /// validate() on this component and, recursively, every owned component.
  void validateTree() const;

  /// Unknown child elements kept verbatim (XML text) for the round trip.
  const std::vector<std::string>& getExtraXml() const { return extraXml_; }
  std::vector<std::string>& updExtraXml() { return extraXml_; }

  /// "Body 'femur_r'" (or "Body (unnamed)").
  std::string describe() const;
  /// Throws std::invalid_argument "<describe()>: property '<p>' = <value>: <why>".
  [[noreturn]] void failProperty(std::string_view property, std::string_view why) const;
  /// Throws std::invalid_argument "<describe()>: <what>".
  [[noreturn]] void fail(std::string_view what) const;

 protected:
  explicit Component(std::string name = {}) : name_(std::move(name)) {}
  Component(const Component&) = default;
  Component& operator=(const Component&) = default;

  /// Appends a property; returns its index (stable across copies).
  int addProperty(Property p);
  // Typed shortcuts for the classes' accessors.
  bool getBool(int i) const { return properties_[i].getBool(); }
  int getInt(int i) const { return properties_[i].getInt(); }
  double getDouble(int i) const { return properties_[i].getDouble(); }
  const std::string& getString(int i) const { return properties_[i].getString(); }
  const Vec3& getVec3(int i) const { return properties_[i].getVec3(); }
  const Vec6& getVec6(int i) const { return properties_[i].getVec6(); }
  const std::vector<double>& getDoubleList(int i) const { return properties_[i].getDoubleList(); }
  const std::vector<std::string>& getStringList(int i) const { return properties_[i].getStringList(); }
  void setBool(int i, bool v) { properties_[i].setBool(v); }
  void setInt(int i, int v) { properties_[i].setInt(v); }
  void setDouble(int i, double v) { properties_[i].setDouble(v); }
  void setString(int i, std::string v) { properties_[i].setString(std::move(v)); }
  void setVec3(int i, const Vec3& v) { properties_[i].setVec3(v); }
  void setVec6(int i, const Vec6& v) { properties_[i].setVec6(v); }
  void setDoubleList(int i, std::vector<double> v) { properties_[i].setDoubleList(std::move(v)); }
  void setStringList(int i, std::vector<std::string> v) { properties_[i].setStringList(std::move(v)); }

  // Validation helpers (throw through failProperty).
  void requireFinite(int property) const;          ///< Double, Vec3, Vec6, DoubleList
  void requireNonNegative(int property) const;     ///< Double
  void requirePositive(int property) const;        ///< Double
  void requireNonZeroVec3(int property) const;

 private:
  std::string name_;
  std::vector<Property> properties_;
  std::vector<std::string> extraXml_;
};

/// CRTP helper: clone() by copy construction.
template <class Derived, class Base = Component>
class ComponentBase : public Base {
 public:
  using Base::Base;
  std::unique_ptr<Component> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

/// A member that is reset, not copied, when its owner is copied (moves keep it):
/// how built-system bindings stay out of copies of a Model.
template <class T>
struct NotCopied {
  T value{};
  NotCopied() = default;
  NotCopied(const NotCopied&) {}
  NotCopied& operator=(const NotCopied&) {
    value = T{};
    return *this;
  }
  NotCopied(NotCopied&& other) noexcept : value(std::move(other.value)) {}
  NotCopied& operator=(NotCopied&& other) noexcept {
    value = std::move(other.value);
    return *this;
  }
};

}  // namespace sinew::model
