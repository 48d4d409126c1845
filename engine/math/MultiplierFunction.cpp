#include "engine/math/MultiplierFunction.h"

#include <stdexcept>

namespace sinew {

MultiplierFunction::MultiplierFunction(std::unique_ptr<Function> function, double scale)
    : f_(std::move(function)), scale_(scale) {
  if (!f_)
    throw std::invalid_argument(
        "MultiplierFunction: function must not be null; got nullptr, expected a Function; "
        "pass the function to scale");
  requireFinite("MultiplierFunction", "scale", scale);
}

MultiplierFunction::MultiplierFunction(const MultiplierFunction& other)
    : f_(other.f_->clone()), scale_(other.scale_) {}

MultiplierFunction& MultiplierFunction::operator=(const MultiplierFunction& other) {
  if (this != &other) {
    f_ = other.f_->clone();
    scale_ = other.scale_;
  }
  return *this;
}

double MultiplierFunction::calcValue(std::span<const double> x) const {
  requireArgumentCount("MultiplierFunction", x.size(), argumentSize());
  return scale_ * f_->calcValue(x);
}

double MultiplierFunction::calcDerivative(std::span<const int> components,
                                          std::span<const double> x) const {
  requireArgumentCount("MultiplierFunction", x.size(), argumentSize());
  return scale_ * f_->calcDerivative(components, x);
}

std::unique_ptr<Function> MultiplierFunction::clone() const {
  return std::make_unique<MultiplierFunction>(*this);
}

}  // namespace sinew
