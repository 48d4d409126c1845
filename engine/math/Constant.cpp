#include "engine/math/Constant.h"

#include <stdexcept>
#include <string>

namespace sinew {

Constant::Constant(double value, int argumentSize)
    : value_(value), argumentSize_(argumentSize) {
  requireFinite("Constant", "value", value);
  if (argumentSize < 0)
    throw std::invalid_argument("Constant: argumentSize must be >= 0; got " +
                                std::to_string(argumentSize) +
                                "; use 0 for a function of no arguments");
}

double Constant::calcValue(std::span<const double> x) const {
  requireArgumentCount("Constant", x.size(), argumentSize_);
  return value_;
}

double Constant::calcDerivative(std::span<const int> components,
                                std::span<const double> x) const {
  requireArgumentCount("Constant", x.size(), argumentSize_);
  requireComponents("Constant", components, argumentSize_);
  return 0.0;
}

std::unique_ptr<Function> Constant::clone() const { return std::make_unique<Constant>(*this); }

}  // namespace sinew
