#pragma once
// A reflective property of a component: a name (the OpenSim XML element name),
// a kind, a typed value with its default, and whether it was set. Readers and
// writers fill and emit every component through this one interface (and the
// text helpers fromText/toText); each class's typed accessors (Body::setMass,
// Coordinate::setRange, ...) sit over the same storage.
//
// Kinds and their XML (XmlForm::Element, the usual case):
//   Bool, Int, Double, String   <name>value</name>
//   Vec3, Vec6                  <name>x y z</name>, 3 or 6 numbers
//   DoubleList, StringList      <name>a b c</name>, whitespace-separated
//   Object                      <name><Type ...>...</Type></name>: one owned component
//   ObjectList                  <name><Type/><Type/>...</name>: owned components, in order
// Other forms (getXmlForm()):
//   InlineObject   the object's own element sits directly in the owner, its tag is the
//                  object's type: <SpatialTransform>, <Appearance>, <Ground name="ground">.
//   NamedObject    the object's element carries name="<property name>":
//                  <LinearFunction name="function"> inside a TransformAxis.
//   Set            an ObjectList written <SetType name="<property name>"><objects>..
//                  </objects><groups/></SetType>, SetType = getSetTypeName(); the
//                  <groups> (and anything else unknown inside the set) go verbatim
//                  into updExtraXml().
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/spatial/Spatial.h"

namespace sinew::model {

class Component;

using Vec3 = sinew::Vec3;
using Vec6 = Eigen::Matrix<double, 6, 1>;

enum class PropertyKind { Bool, Int, Double, String, Vec3, Vec6, DoubleList, StringList, Object, ObjectList };
/// "bool", "int", "double", "string", "Vec3", "Vec6", "list of doubles", ...
const char* propertyKindName(PropertyKind kind);

enum class XmlForm { Element, InlineObject, NamedObject, Set };

/// The value of a non-object property.
using PropertyValue = std::variant<bool, int, double, std::string, Vec3, Vec6,
                                   std::vector<double>, std::vector<std::string>>;

class Property {
 public:
  // Construction (by the component classes) --------------------------------------
  static Property makeBool(std::string name, bool defaultValue, std::string comment = {});
  static Property makeInt(std::string name, int defaultValue, std::string comment = {});
  static Property makeDouble(std::string name, double defaultValue, std::string comment = {});
  static Property makeString(std::string name, std::string defaultValue, std::string comment = {});
  static Property makeVec3(std::string name, const Vec3& defaultValue, std::string comment = {});
  static Property makeVec6(std::string name, const Vec6& defaultValue, std::string comment = {});
  /// `fixedSize` >= 0 requires exactly that many values (e.g. `range`: 2).
  static Property makeDoubleList(std::string name, std::vector<double> defaultValue,
                                 std::string comment = {}, int fixedSize = -1);
  static Property makeStringList(std::string name, std::vector<std::string> defaultValue,
                                 std::string comment = {});
  /// One owned component of `category` ("Function", "Geometry", ...; "" for any).
  /// Optional objects may be absent (hasObject() false).
  static Property makeObject(std::string name, std::string category, bool optional,
                             std::string comment = {}, XmlForm form = XmlForm::Element);
  /// Owned components of `category`; `setTypeName` non-empty makes it XmlForm::Set.
  static Property makeObjectList(std::string name, std::string category,
                                 std::string comment = {}, std::string setTypeName = {});

  Property(const Property& other);  ///< deep copy: owned components are cloned
  Property& operator=(const Property& other);
  Property(Property&&) noexcept;
  Property& operator=(Property&&) noexcept;
  ~Property();

  // Description --------------------------------------------------------------------
  const std::string& getName() const { return name_; }
  PropertyKind getKind() const { return kind_; }
  const char* getKindName() const { return propertyKindName(kind_); }
  const std::string& getComment() const { return comment_; }
  XmlForm getXmlForm() const { return form_; }
  const std::string& getSetTypeName() const { return setTypeName_; }
  /// Object / ObjectList: the category items must have ("" = any).
  const std::string& getCategory() const { return category_; }
  bool isOptional() const { return optional_; }
  /// DoubleList: the required size, or -1.
  int getFixedSize() const { return fixedSize_; }
  bool isObjectKind() const { return kind_ == PropertyKind::Object || kind_ == PropertyKind::ObjectList; }

  /// True once a setter or a reader assigned the value (even to the default).
  bool isSet() const { return isSet_; }
  void setIsSet(bool isSet) { isSet_ = isSet; }
  /// Value kinds: the value equals the default. Object kinds: nothing owned.
  bool isDefault() const;
  /// Restores the default (objects and lists emptied) and clears isSet().
  void resetToDefault();

  // Values (each throws std::logic_error naming the property when the kind differs) --
  bool getBool() const;
  int getInt() const;
  double getDouble() const;
  const std::string& getString() const;
  const Vec3& getVec3() const;
  const Vec6& getVec6() const;
  const std::vector<double>& getDoubleList() const;
  const std::vector<std::string>& getStringList() const;
  void setBool(bool v);
  void setInt(int v);
  void setDouble(double v);
  void setString(std::string v);
  void setVec3(const Vec3& v);
  void setVec6(const Vec6& v);
  void setDoubleList(std::vector<double> v);  ///< checks getFixedSize()
  void setStringList(std::vector<std::string> v);
  /// Value kinds: the value and the default as a variant.
  const PropertyValue& getValue() const;
  const PropertyValue& getDefaultValue() const;

  // Text (what sits between the tags) ---------------------------------------------
  /// Parses per kind: bools true/false (also yes/no, 1/0); numbers with Inf, -Inf,
  /// infinity, NaN; lists whitespace-separated; surrounding blanks ignored. Throws
  /// std::invalid_argument "property 'mass': cannot read 'abc' as double".
  /// Not for object kinds.
  void fromText(std::string_view text);
  /// Shortest round-trip numbers (Inf / -Inf / NaN), space-separated lists.
  std::string toText() const;

  // Object --------------------------------------------------------------------------
  bool hasObject() const;
  const Component& getObject() const;  ///< throws when absent
  Component& updObject();
  /// Takes ownership; throws std::invalid_argument when the category differs.
  void setObject(std::unique_ptr<Component> object);
  std::unique_ptr<Component> releaseObject();

  // ObjectList ------------------------------------------------------------------------
  int getListSize() const;
  const Component& getListItem(int i) const;  ///< throws when out of range
  Component& updListItem(int i);
  /// Takes ownership; throws when the category differs. Returns the stored item.
  Component& appendToList(std::unique_ptr<Component> item);
  void insertIntoList(int i, std::unique_ptr<Component> item);
  std::unique_ptr<Component> removeFromList(int i);
  void clearList();
  /// The item named `name`, or null.
  const Component* findListItem(std::string_view name) const;
  Component* updFindListItem(std::string_view name);

  /// Unknown XML kept verbatim for the round trip (a Set's <groups>, ...).
  const std::vector<std::string>& getExtraXml() const { return extraXml_; }
  std::vector<std::string>& updExtraXml() { return extraXml_; }

 private:
  Property(std::string name, PropertyKind kind, std::string comment);
  void requireKind(PropertyKind kind, const char* caller) const;
  void requireCategory(const Component& item) const;
  void copyFrom(const Property& other);

  std::string name_;
  PropertyKind kind_;
  std::string comment_;
  XmlForm form_ = XmlForm::Element;
  std::string setTypeName_;
  std::string category_;
  bool optional_ = false;
  int fixedSize_ = -1;
  bool isSet_ = false;
  PropertyValue value_, default_;
  std::unique_ptr<Component> object_;
  std::vector<std::unique_ptr<Component>> list_;
  std::vector<std::string> extraXml_;
};

}  // namespace sinew::model
