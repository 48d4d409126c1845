#pragma once
// f(x) = sum_i a_i x_i + offset: a mobilizer axis driven by several coordinates.
#include <vector>

#include "engine/math/Function.h"

namespace sinew {

/// f(x_0..x_{n-1}) = a_0 x_0 + ... + a_{n-1} x_{n-1} + offset, n = coefficients.size().
/// df/dx_i = a_i; higher derivatives are 0.
class LinearCombination final : public Function {
 public:
  /// Throws std::invalid_argument if coefficients is empty or anything is not finite.
  explicit LinearCombination(std::vector<double> coefficients, double offset = 0.0);

  const std::vector<double>& coefficients() const { return a_; }
  double offset() const { return offset_; }

  int argumentSize() const override { return static_cast<int>(a_.size()); }
  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double calcValue(std::span<const double> x) const override;
  double calcDerivative(std::span<const int> components,
                        std::span<const double> x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "LinearCombination"; }

 private:
  std::vector<double> a_;
  double offset_;
};

}  // namespace sinew
