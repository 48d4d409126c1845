#pragma once
// OpenSim's Constant: f(x) = value for any number of arguments.
#include "engine/math/Function.h"

namespace sinew {

/// f(x_0..x_{n-1}) = value; every derivative is 0. Property: `value`.
class Constant final : public Function {
 public:
  /// Throws std::invalid_argument if value is not finite or argumentSize < 0.
  explicit Constant(double value = 0.0, int argumentSize = 1);

  double value() const { return value_; }

  int argumentSize() const override { return argumentSize_; }
  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double calcValue(std::span<const double> x) const override;
  double calcDerivative(std::span<const int> components,
                        std::span<const double> x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "Constant"; }

 private:
  double value_;
  int argumentSize_;
};

}  // namespace sinew
