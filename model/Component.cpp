#include "model/Component.h"

#include <utility>
#include <cmath>
#include <stdexcept>

namespace sinew::model {

bool Component::isA(std::string_view c) const { return c == category(); }

const Property& Component::getProperty(int i) const {
  if (i < 0 || i >= getNumProperties())
    throw std::out_of_range(describe() + ": property index " + std::to_string(i) +
                            " out of range; it has " + std::to_string(getNumProperties()));
  return properties_[i];
}
Property& Component::updProperty(int i) { return const_cast<Property&>(std::as_const(*this).getProperty(i)); }

const Property* Component::findProperty(std::string_view name) const {
  for (const auto& p : properties_)
    if (p.getName() == name) return &p;
  return nullptr;
}
Property* Component::updFindProperty(std::string_view name) {
  return const_cast<Property*>(std::as_const(*this).findProperty(name));
}

const Property& Component::getProperty(std::string_view name) const {
  if (const Property* p = findProperty(name)) return *p;
  std::string known;
  for (const auto& p : properties_) known += (known.empty() ? "" : ", ") + p.getName();
  throw std::invalid_argument(describe() + " has no property '" + std::string(name) +
                              "'; its properties: " + (known.empty() ? "none" : known));
}
Property& Component::updProperty(std::string_view name) {
  return const_cast<Property&>(std::as_const(*this).getProperty(name));
}

void Component::validateTree() const {
  validate();
  for (const auto& p : properties_) {
    if (p.getKind() == PropertyKind::Object && p.hasObject()) p.getObject().validateTree();
    if (p.getKind() == PropertyKind::ObjectList)
      for (int i = 0; i < p.getListSize(); ++i) p.getListItem(i).validateTree();
  }
}

std::string Component::describe() const {
  return std::string(typeName()) + (name_.empty() ? std::string(" (unnamed)") : " '" + name_ + "'");
}

void Component::failProperty(std::string_view property, std::string_view why) const {
  std::string value = "?";
  if (const Property* p = findProperty(property); p && !p->isObjectKind()) value = p->toText();
  if (value.empty()) value = "''";
  throw std::invalid_argument(describe() + ": property '" + std::string(property) + "' = " +
                              value + ": " + std::string(why));
}

void Component::fail(std::string_view what) const {
  throw std::invalid_argument(describe() + ": " + std::string(what));
}

int Component::addProperty(Property p) {
  if (findProperty(p.getName()))
    throw std::logic_error(describe() + ": duplicate property '" + p.getName() + "'");
  properties_.push_back(std::move(p));
  return static_cast<int>(properties_.size()) - 1;
}

void Component::requireFinite(int i) const {
  const Property& p = properties_[i];
  bool finite = true;
  switch (p.getKind()) {
    case PropertyKind::Double: finite = std::isfinite(p.getDouble()); break;
    case PropertyKind::Vec3: finite = p.getVec3().allFinite(); break;
    case PropertyKind::Vec6: finite = p.getVec6().allFinite(); break;
    case PropertyKind::DoubleList:
      for (double v : p.getDoubleList()) finite = finite && std::isfinite(v);
      break;
    default: break;
  }
  if (!finite) failProperty(p.getName(), "must be finite");
}

void Component::requireNonNegative(int i) const {
  requireFinite(i);
  if (properties_[i].getDouble() < 0) failProperty(properties_[i].getName(), "must be >= 0");
}

void Component::requirePositive(int i) const {
  requireFinite(i);
  if (properties_[i].getDouble() <= 0) failProperty(properties_[i].getName(), "must be > 0");
}

void Component::requireNonZeroVec3(int i) const {
  requireFinite(i);
  if (properties_[i].getVec3().norm() == 0) failProperty(properties_[i].getName(), "must be non-zero");
}

}  // namespace sinew::model
