#pragma once
// OpenSim's PiecewiseLinearFunction: linear interpolation through (x_i, y_i).
#include <vector>

#include "engine/math/Function.h"

namespace sinew {

/// Linear interpolation between knots; beyond the ends, linear extrapolation
/// with the first and last segments' slopes. f' is the slope of the segment
/// [x_k, x_{k+1}) holding x (the end segments' slopes outside, the last
/// segment's at x_{n-1}); higher derivatives are 0. Properties: `x`, `y`.
class PiecewiseLinearFunction final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument unless x, y have the same size >= 2, are
  /// finite and x is strictly increasing.
  PiecewiseLinearFunction(std::vector<double> x, std::vector<double> y);

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double x) const override;
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "PiecewiseLinearFunction"; }

 private:
  std::vector<double> x_, y_;
  std::vector<double> slope_;  // slope_[k] of segment k, n-1 entries
};

}  // namespace sinew
