#pragma once
// A force element driven by one control (an actuator or a muscle's excitation).
//
// Controls are a Velocity-stage quantity: after the tree and the force elements
// have realized Velocity, the System computes every control once,
//   control = clamp(own + sum of every controller's contribution, min, max),
// where `own` is the element's discrete variable "<name>/control" (default 0; set
// it with setOwnControl, e.g. a constant excitation; changing it backs the State
// up to Position) and the controllers are the System's ControllerElements
// (engine/controls/ControllerElement.h). getControl() reads the result.
#include <limits>

#include "engine/system/ForceElement.h"

namespace sinew {

/// The closed interval a control is clamped to.
struct ControlRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

/// Where the System keeps every State's controls (one entry per controlled element).
struct ControlsCache {
  Vector values;
};

class ControlledElement : public ForceElement {
 public:
  /// Throws std::invalid_argument naming the element when range.min > range.max.
  ControlledElement(std::string name, ControlRange range = {});
  void allocate(StateLayout& layout) override;

  const ControlRange& getControlRange() const { return range_; }
  /// Index of this element's control among the System's controls (after buildSystem).
  int getControlIndex() const { return controlIndex_; }
  /// The discrete variable holding the element's own control.
  int getControlVariable() const { return controlVariable_; }

  double getOwnControl(const State& s) const { return s.getDiscreteVariable(controlVariable_)[0]; }
  /// Backs s up to Position (a discrete variable). Throws for a non-finite value.
  void setOwnControl(State& s, double control) const;
  /// The clamped total control (Velocity stage).
  double getControl(const State& s) const {
    s.requireStage(Stage::Velocity, "ControlledElement::getControl");
    return s.getCacheEntry(cache_).values[controlIndex_];
  }

  /// Called by System::buildSystem once the controls cache exists.
  void bindControl(int controlIndex, CacheIndex<ControlsCache> cache);

 private:
  ControlRange range_;
  int controlVariable_ = -1;
  int controlIndex_ = -1;
  CacheIndex<ControlsCache> cache_;
};

}  // namespace sinew
