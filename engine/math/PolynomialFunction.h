#pragma once
// OpenSim's PolynomialFunction: f(x) = c_0 x^n + c_1 x^(n-1) + ... + c_n.
#include <vector>

#include "engine/math/Function.h"

namespace sinew {

/// Polynomial with OpenSim's `coefficients`, highest order first. Derivatives of
/// every order; those above the degree are 0.
class PolynomialFunction final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument if coefficients is empty or not finite.
  explicit PolynomialFunction(std::vector<double> coefficients);

  /// Highest order first, as given.
  std::vector<double> coefficients() const;
  int degree() const { return static_cast<int>(ascending_.size()) - 1; }

  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double x) const override;
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "PolynomialFunction"; }

 private:
  std::vector<double> ascending_;  // ascending_[k] multiplies x^k
};

}  // namespace sinew
