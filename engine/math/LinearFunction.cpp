#include "engine/math/LinearFunction.h"

#include <stdexcept>
#include <string>

namespace sinew {
namespace {

double coefficient(std::span<const double> c, std::size_t i) {
  if (c.size() != 2)
    throw std::invalid_argument("LinearFunction: coefficients must be slope and intercept; got " +
                                std::to_string(c.size()) +
                                " values, expected 2; write <coefficients>slope intercept"
                                "</coefficients>");
  return c[i];
}

}  // namespace

LinearFunction::LinearFunction(double slope, double intercept)
    : slope_(slope), intercept_(intercept) {
  requireFinite("LinearFunction", "slope", slope);
  requireFinite("LinearFunction", "intercept", intercept);
}

LinearFunction::LinearFunction(std::span<const double> coefficients)
    : LinearFunction(coefficient(coefficients, 0), coefficient(coefficients, 1)) {}

double LinearFunction::derivative(int order, double) const {
  requireDerivativeOrder("LinearFunction", order);
  return order == 1 ? slope_ : 0.0;
}

std::unique_ptr<Function> LinearFunction::clone() const {
  return std::make_unique<LinearFunction>(*this);
}

}  // namespace sinew
