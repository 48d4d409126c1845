#include "model/Property.h"

#include <utility>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "model/Component.h"

namespace sinew::model {
namespace {

std::string formatNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> splitWhitespace(std::string_view text) {
  std::vector<std::string> tokens;
  std::string current;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!current.empty()) tokens.push_back(std::move(current)), current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) tokens.push_back(std::move(current));
  return tokens;
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

const char* propertyKindName(PropertyKind kind) {
  switch (kind) {
    case PropertyKind::Bool: return "bool";
    case PropertyKind::Int: return "int";
    case PropertyKind::Double: return "double";
    case PropertyKind::String: return "string";
    case PropertyKind::Vec3: return "Vec3";
    case PropertyKind::Vec6: return "Vec6";
    case PropertyKind::DoubleList: return "list of doubles";
    case PropertyKind::StringList: return "list of strings";
    case PropertyKind::Object: return "object";
    case PropertyKind::ObjectList: return "list of objects";
  }
  return "?";
}

Property::Property(std::string name, PropertyKind kind, std::string comment)
    : name_(std::move(name)), kind_(kind), comment_(std::move(comment)) {}

Property::~Property() = default;
Property::Property(Property&&) noexcept = default;
Property& Property::operator=(Property&&) noexcept = default;

Property::Property(const Property& other) { copyFrom(other); }

Property& Property::operator=(const Property& other) {
  if (this != &other) copyFrom(other);
  return *this;
}

void Property::copyFrom(const Property& other) {
  name_ = other.name_;
  kind_ = other.kind_;
  comment_ = other.comment_;
  form_ = other.form_;
  setTypeName_ = other.setTypeName_;
  category_ = other.category_;
  optional_ = other.optional_;
  fixedSize_ = other.fixedSize_;
  isSet_ = other.isSet_;
  value_ = other.value_;
  default_ = other.default_;
  object_ = other.object_ ? other.object_->clone() : nullptr;
  list_.clear();
  list_.reserve(other.list_.size());
  for (const auto& item : other.list_) list_.push_back(item->clone());
  extraXml_ = other.extraXml_;
}

#define SINEW_MAKE_VALUE(Function, Kind, Type)                                     \
  Property Property::Function(std::string name, Type defaultValue, std::string comment) { \
    Property p(std::move(name), PropertyKind::Kind, std::move(comment));          \
    p.value_ = p.default_ = PropertyValue(std::move(defaultValue));                \
    return p;                                                                      \
  }
SINEW_MAKE_VALUE(makeBool, Bool, bool)
SINEW_MAKE_VALUE(makeInt, Int, int)
SINEW_MAKE_VALUE(makeDouble, Double, double)
SINEW_MAKE_VALUE(makeString, String, std::string)
SINEW_MAKE_VALUE(makeVec3, Vec3, const Vec3&)
SINEW_MAKE_VALUE(makeVec6, Vec6, const Vec6&)
SINEW_MAKE_VALUE(makeStringList, StringList, std::vector<std::string>)
#undef SINEW_MAKE_VALUE

Property Property::makeDoubleList(std::string name, std::vector<double> defaultValue,
                                  std::string comment, int fixedSize) {
  Property p(std::move(name), PropertyKind::DoubleList, std::move(comment));
  p.value_ = p.default_ = PropertyValue(std::move(defaultValue));
  p.fixedSize_ = fixedSize;
  return p;
}

Property Property::makeObject(std::string name, std::string category, bool optional,
                              std::string comment, XmlForm form) {
  Property p(std::move(name), PropertyKind::Object, std::move(comment));
  p.category_ = std::move(category);
  p.optional_ = optional;
  p.form_ = form;
  return p;
}

Property Property::makeObjectList(std::string name, std::string category, std::string comment,
                                  std::string setTypeName) {
  Property p(std::move(name), PropertyKind::ObjectList, std::move(comment));
  p.category_ = std::move(category);
  if (!setTypeName.empty()) p.form_ = XmlForm::Set;
  p.setTypeName_ = std::move(setTypeName);
  return p;
}

void Property::requireKind(PropertyKind kind, const char* caller) const {
  if (kind_ != kind)
    throw std::logic_error(std::string("Property::") + caller + ": property '" + name_ + "' is a " +
                           propertyKindName(kind_) + ", not a " + propertyKindName(kind));
}

bool Property::isDefault() const {
  if (kind_ == PropertyKind::Object) return object_ == nullptr;
  if (kind_ == PropertyKind::ObjectList) return list_.empty();
  return value_ == default_;
}

void Property::resetToDefault() {
  value_ = default_;
  object_.reset();
  list_.clear();
  isSet_ = false;
}

bool Property::getBool() const { requireKind(PropertyKind::Bool, "getBool"); return std::get<bool>(value_); }
int Property::getInt() const { requireKind(PropertyKind::Int, "getInt"); return std::get<int>(value_); }
double Property::getDouble() const { requireKind(PropertyKind::Double, "getDouble"); return std::get<double>(value_); }
const std::string& Property::getString() const {
  requireKind(PropertyKind::String, "getString");
  return std::get<std::string>(value_);
}
const Vec3& Property::getVec3() const { requireKind(PropertyKind::Vec3, "getVec3"); return std::get<Vec3>(value_); }
const Vec6& Property::getVec6() const { requireKind(PropertyKind::Vec6, "getVec6"); return std::get<Vec6>(value_); }
const std::vector<double>& Property::getDoubleList() const {
  requireKind(PropertyKind::DoubleList, "getDoubleList");
  return std::get<std::vector<double>>(value_);
}
const std::vector<std::string>& Property::getStringList() const {
  requireKind(PropertyKind::StringList, "getStringList");
  return std::get<std::vector<std::string>>(value_);
}

void Property::setBool(bool v) { requireKind(PropertyKind::Bool, "setBool"); value_ = v; isSet_ = true; }
void Property::setInt(int v) { requireKind(PropertyKind::Int, "setInt"); value_ = v; isSet_ = true; }
void Property::setDouble(double v) { requireKind(PropertyKind::Double, "setDouble"); value_ = v; isSet_ = true; }
void Property::setString(std::string v) {
  requireKind(PropertyKind::String, "setString");
  value_ = std::move(v);
  isSet_ = true;
}
void Property::setVec3(const Vec3& v) { requireKind(PropertyKind::Vec3, "setVec3"); value_ = v; isSet_ = true; }
void Property::setVec6(const Vec6& v) { requireKind(PropertyKind::Vec6, "setVec6"); value_ = v; isSet_ = true; }
void Property::setDoubleList(std::vector<double> v) {
  requireKind(PropertyKind::DoubleList, "setDoubleList");
  if (fixedSize_ >= 0 && static_cast<int>(v.size()) != fixedSize_)
    throw std::invalid_argument("property '" + name_ + "': got " + std::to_string(v.size()) +
                                " values, expected " + std::to_string(fixedSize_));
  value_ = std::move(v);
  isSet_ = true;
}
void Property::setStringList(std::vector<std::string> v) {
  requireKind(PropertyKind::StringList, "setStringList");
  value_ = std::move(v);
  isSet_ = true;
}

const PropertyValue& Property::getValue() const {
  if (isObjectKind()) requireKind(PropertyKind::Double, "getValue");
  return value_;
}
const PropertyValue& Property::getDefaultValue() const {
  if (isObjectKind()) requireKind(PropertyKind::Double, "getDefaultValue");
  return default_;
}

namespace {

double parseDouble(const std::string& token, const std::string& property) {
  const std::string t = lower(token);
  if (t == "inf" || t == "+inf" || t == "infinity" || t == "+infinity")
    return std::numeric_limits<double>::infinity();
  if (t == "-inf" || t == "-infinity") return -std::numeric_limits<double>::infinity();
  if (t == "nan" || t == "-nan") return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, v);
  if (result.ec != std::errc() || result.ptr != end)
    throw std::invalid_argument("property '" + property + "': cannot read '" + token +
                                "' as double");
  return v;
}

std::vector<double> parseDoubles(std::string_view text, const std::string& property) {
  std::vector<double> values;
  for (const auto& token : splitWhitespace(text)) values.push_back(parseDouble(token, property));
  return values;
}

template <int N>
Eigen::Matrix<double, N, 1> parseFixed(std::string_view text, const std::string& property) {
  const auto values = parseDoubles(text, property);
  if (static_cast<int>(values.size()) != N)
    throw std::invalid_argument("property '" + property + "': cannot read '" + trim(text) +
                                "' as Vec" + std::to_string(N) + "; got " +
                                std::to_string(values.size()) + " numbers, expected " +
                                std::to_string(N));
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = values[i];
  return v;
}

}  // namespace

void Property::fromText(std::string_view text) {
  const std::string t = trim(text);
  switch (kind_) {
    case PropertyKind::Bool: {
      const std::string l = lower(t);
      if (l == "true" || l == "yes" || l == "1") setBool(true);
      else if (l == "false" || l == "no" || l == "0") setBool(false);
      else throw std::invalid_argument("property '" + name_ + "': cannot read '" + t + "' as bool; expected true or false");
      return;
    }
    case PropertyKind::Int: {
      int v = 0;
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        throw std::invalid_argument("property '" + name_ + "': cannot read '" + t + "' as int");
      setInt(v);
      return;
    }
    case PropertyKind::Double: {
      const auto values = parseDoubles(t, name_);
      if (values.size() != 1)
        throw std::invalid_argument("property '" + name_ + "': cannot read '" + t + "' as double");
      setDouble(values[0]);
      return;
    }
    case PropertyKind::String: setString(t); return;
    case PropertyKind::Vec3: setVec3(parseFixed<3>(t, name_)); return;
    case PropertyKind::Vec6: setVec6(parseFixed<6>(t, name_)); return;
    case PropertyKind::DoubleList: setDoubleList(parseDoubles(t, name_)); return;
    case PropertyKind::StringList: setStringList(splitWhitespace(t)); return;
    case PropertyKind::Object:
    case PropertyKind::ObjectList:
      throw std::logic_error("Property::fromText: property '" + name_ + "' is a " +
                             propertyKindName(kind_) + "; read its components instead");
  }
}

std::string Property::toText() const {
  std::ostringstream out;
  auto list = [&](const auto& values, auto format) {
    for (size_t i = 0; i < values.size(); ++i) out << (i ? " " : "") << format(values[i]);
  };
  switch (kind_) {
    case PropertyKind::Bool: return getBool() ? "true" : "false";
    case PropertyKind::Int: return std::to_string(getInt());
    case PropertyKind::Double: return formatNumber(getDouble());
    case PropertyKind::String: return getString();
    case PropertyKind::Vec3: list(std::vector<double>(getVec3().data(), getVec3().data() + 3), formatNumber); break;
    case PropertyKind::Vec6: list(std::vector<double>(getVec6().data(), getVec6().data() + 6), formatNumber); break;
    case PropertyKind::DoubleList: list(getDoubleList(), formatNumber); break;
    case PropertyKind::StringList: list(getStringList(), [](const std::string& s) { return s; }); break;
    case PropertyKind::Object:
    case PropertyKind::ObjectList:
      throw std::logic_error("Property::toText: property '" + name_ + "' is a " +
                             propertyKindName(kind_) + "; write its components instead");
  }
  return out.str();
}

void Property::requireCategory(const Component& item) const {
  if (!category_.empty() && !item.isA(category_))
    throw std::invalid_argument("property '" + name_ + "' holds a " + category_ + "; got " +
                                item.describe() + " (a " + item.category() + ")");
}

bool Property::hasObject() const {
  requireKind(PropertyKind::Object, "hasObject");
  return object_ != nullptr;
}
const Component& Property::getObject() const {
  requireKind(PropertyKind::Object, "getObject");
  if (!object_) throw std::logic_error("property '" + name_ + "' holds no object; set one first");
  return *object_;
}
Component& Property::updObject() { return const_cast<Component&>(std::as_const(*this).getObject()); }
void Property::setObject(std::unique_ptr<Component> object) {
  requireKind(PropertyKind::Object, "setObject");
  if (object) requireCategory(*object);
  object_ = std::move(object);
  isSet_ = true;
}
std::unique_ptr<Component> Property::releaseObject() {
  requireKind(PropertyKind::Object, "releaseObject");
  return std::move(object_);
}

int Property::getListSize() const {
  requireKind(PropertyKind::ObjectList, "getListSize");
  return static_cast<int>(list_.size());
}
const Component& Property::getListItem(int i) const {
  requireKind(PropertyKind::ObjectList, "getListItem");
  if (i < 0 || i >= static_cast<int>(list_.size()))
    throw std::out_of_range("property '" + name_ + "': item " + std::to_string(i) +
                            " out of range; it has " + std::to_string(list_.size()));
  return *list_[i];
}
Component& Property::updListItem(int i) { return const_cast<Component&>(std::as_const(*this).getListItem(i)); }
Component& Property::appendToList(std::unique_ptr<Component> item) {
  requireKind(PropertyKind::ObjectList, "appendToList");
  if (!item) throw std::invalid_argument("property '" + name_ + "': cannot append a null component");
  requireCategory(*item);
  list_.push_back(std::move(item));
  isSet_ = true;
  return *list_.back();
}
void Property::insertIntoList(int i, std::unique_ptr<Component> item) {
  requireKind(PropertyKind::ObjectList, "insertIntoList");
  if (!item) throw std::invalid_argument("property '" + name_ + "': cannot insert a null component");
  requireCategory(*item);
  if (i < 0 || i > static_cast<int>(list_.size()))
    throw std::out_of_range("property '" + name_ + "': insert position out of range");
  list_.insert(list_.begin() + i, std::move(item));
  isSet_ = true;
}
std::unique_ptr<Component> Property::removeFromList(int i) {
  getListItem(i);
  auto item = std::move(list_[i]);
  list_.erase(list_.begin() + i);
  return item;
}
void Property::clearList() {
  requireKind(PropertyKind::ObjectList, "clearList");
  list_.clear();
}
const Component* Property::findListItem(std::string_view name) const {
  requireKind(PropertyKind::ObjectList, "findListItem");
  for (const auto& item : list_)
    if (item->getName() == name) return item.get();
  return nullptr;
}
Component* Property::updFindListItem(std::string_view name) {
  return const_cast<Component*>(std::as_const(*this).findListItem(name));
}

}  // namespace sinew::model
