#include "engine/math/PolynomialFunction.h"

#include <algorithm>
#include <stdexcept>

#include "engine/math/PolynomialEval.h"

namespace sinew {

PolynomialFunction::PolynomialFunction(std::vector<double> coefficients)
    : ascending_(std::move(coefficients)) {
  if (ascending_.empty())
    throw std::invalid_argument(
        "PolynomialFunction: coefficients must not be empty; got 0, expected at least 1; "
        "list them highest order first");
  requireAllFinite("PolynomialFunction", "coefficients", ascending_);
  std::reverse(ascending_.begin(), ascending_.end());
}

std::vector<double> PolynomialFunction::coefficients() const {
  return {ascending_.rbegin(), ascending_.rend()};
}

double PolynomialFunction::value(double x) const { return evalPolynomial(ascending_, 0, x); }

double PolynomialFunction::derivative(int order, double x) const {
  requireDerivativeOrder("PolynomialFunction", order);
  return evalPolynomial(ascending_, order, x);
}

std::unique_ptr<Function> PolynomialFunction::clone() const {
  return std::make_unique<PolynomialFunction>(*this);
}

}  // namespace sinew
