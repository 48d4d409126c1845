#include "engine/math/LinearCombination.h"

#include <stdexcept>

namespace sinew {

LinearCombination::LinearCombination(std::vector<double> coefficients, double offset)
    : a_(std::move(coefficients)), offset_(offset) {
  if (a_.empty())
    throw std::invalid_argument(
        "LinearCombination: coefficients must not be empty; got 0, expected one per "
        "argument; use Constant for a function of no arguments");
  requireAllFinite("LinearCombination", "coefficients", a_);
  requireFinite("LinearCombination", "offset", offset_);
}

double LinearCombination::calcValue(std::span<const double> x) const {
  requireArgumentCount("LinearCombination", x.size(), argumentSize());
  double sum = offset_;
  for (std::size_t i = 0; i < a_.size(); ++i) sum += a_[i] * x[i];
  return sum;
}

double LinearCombination::calcDerivative(std::span<const int> components,
                                         std::span<const double> x) const {
  requireArgumentCount("LinearCombination", x.size(), argumentSize());
  requireComponents("LinearCombination", components, argumentSize());
  return components.size() == 1 ? a_[static_cast<std::size_t>(components[0])] : 0.0;
}

std::unique_ptr<Function> LinearCombination::clone() const {
  return std::make_unique<LinearCombination>(*this);
}

}  // namespace sinew
