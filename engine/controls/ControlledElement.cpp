#include "engine/controls/ControlledElement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinew {

ControlledElement::ControlledElement(std::string name, ControlRange range)
    : ForceElement(std::move(name)), range_(range) {
  if (std::isnan(range.min) || std::isnan(range.max) || range.min > range.max)
    throw std::invalid_argument("controlled element '" + getName() + "': control range [" +
                                std::to_string(range.min) + ", " + std::to_string(range.max) +
                                "] is empty");
}

void ControlledElement::allocate(StateLayout& layout) {
  controlVariable_ =
      layout.addDiscreteVariable({getName() + "/control", Stage::Velocity, Vector::Zero(1)});
}

void ControlledElement::setOwnControl(State& s, double control) const {
  if (!std::isfinite(control))
    throw std::invalid_argument("controlled element '" + getName() +
                                "': control must be finite, got " + std::to_string(control));
  s.updDiscreteVariable(controlVariable_)[0] = control;
}

void ControlledElement::bindControl(int controlIndex, CacheIndex<ControlsCache> cache) {
  controlIndex_ = controlIndex;
  cache_ = cache;
}

}  // namespace sinew
