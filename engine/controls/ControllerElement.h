#pragma once
// A controller (guide 2.15, 4.1): computes controls from the State. At the end
// of the Velocity stage the System starts every control at its element's own
// value, lets each controller add its contribution, then clamps each control to
// its element's range (engine/controls/ControlledElement.h). A controller sees
// time, q, u and every force element's Velocity-stage cache (a PD law).
//
// Like force elements, controllers are immutable once the System is built; what
// varies lives in the State.
#include <string>

#include "engine/state/State.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {

class ControllerElement {
 public:
  explicit ControllerElement(std::string name) : name_(std::move(name)) {}
  virtual ~ControllerElement() = default;
  const std::string& getName() const { return name_; }

  /// Topology: reserve this controller's variables and cache entries.
  virtual void allocate(StateLayout&) {}
  /// Adds this controller's contribution to `controls` (indexed by
  /// ControlledElement::getControlIndex()). s is realized to Velocity.
  virtual void addInControls(const MultibodyTree& tree, const State& s, Vector& controls) const = 0;

 private:
  std::string name_;
};

}  // namespace sinew
