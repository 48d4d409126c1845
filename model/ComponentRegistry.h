#pragma once
// ComponentRegistry: type name -> factory. standard() holds every built-in type
// (each with OpenSim's defaults); users add their own (plug-ins) to a copy.
// There is no global registry: a reader takes the registry to use.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/Component.h"

namespace sinew::model {

class ComponentRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Component>()>;

  ComponentRegistry() = default;
  /// Every built-in type (a fresh registry each call; copy it to extend).
  static ComponentRegistry standard();

  /// Throws std::invalid_argument when `typeName` is already registered or the
  /// factory makes a component of another type name.
  void add(const std::string& typeName, Factory factory);
  template <class T>
  void add() {
    add(T().typeName(), [] { return std::make_unique<T>(); });
  }
  bool contains(std::string_view typeName) const;
  /// A new component with default properties. Throws std::invalid_argument
  /// "unknown component type 'X'; known types: ..." when absent.
  std::unique_ptr<Component> create(std::string_view typeName) const;
  /// Null when absent.
  std::unique_ptr<Component> tryCreate(std::string_view typeName) const;
  /// Sorted.
  std::vector<std::string> getTypeNames() const;

 private:
  std::map<std::string, Factory, std::less<>> factories_;
};

}  // namespace sinew::model
