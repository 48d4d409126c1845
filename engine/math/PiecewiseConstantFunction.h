#pragma once
// OpenSim's PiecewiseConstantFunction: a staircase through (x_i, y_i).
#include <vector>

#include "engine/math/Function.h"

namespace sinew {

/// f(x) = y_k on [x_k, x_{k+1}): each knot's value holds until the next knot
/// (OpenSim's convention; OpenSim leaves the value exactly at an interior knot
/// to its binary search, here it is the right-hand one). f = y_0 for x < x_0 and
/// y_{n-1} for x >= x_{n-1}. Every derivative is 0. Properties: `x`, `y`.
class PiecewiseConstantFunction final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument unless x, y have the same size >= 1, are
  /// finite and x is strictly increasing.
  PiecewiseConstantFunction(std::vector<double> x, std::vector<double> y);

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double x) const override;
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "PiecewiseConstantFunction"; }

 private:
  std::vector<double> x_, y_;
};

}  // namespace sinew
