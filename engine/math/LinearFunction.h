#pragma once
// OpenSim's LinearFunction: f(x) = slope x + intercept.
#include "engine/math/Function.h"

namespace sinew {

/// f(x) = slope x + intercept. Property: `coefficients` = slope, intercept
/// (OpenSim's default is 1 0, the identity used by CustomJoint axes).
class LinearFunction final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument if either value is not finite.
  explicit LinearFunction(double slope = 1.0, double intercept = 0.0);
  /// From OpenSim's `coefficients` {slope, intercept}; throws unless exactly 2.
  explicit LinearFunction(std::span<const double> coefficients);

  double slope() const { return slope_; }
  double intercept() const { return intercept_; }

  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double x) const override { return slope_ * x + intercept_; }
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "LinearFunction"; }

 private:
  double slope_;
  double intercept_;
};

}  // namespace sinew
