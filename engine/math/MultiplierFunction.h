#pragma once
// OpenSim's MultiplierFunction: f(x) = scale g(x) (written by model scaling
// around translation functions).
#include "engine/math/Function.h"

namespace sinew {

/// scale * g for a nested Function g. Properties: `function`, `scale` (default 1).
/// Copies (and clone) deep-copy g.
class MultiplierFunction final : public Function {
 public:
  /// Throws std::invalid_argument if function is null or scale is not finite.
  explicit MultiplierFunction(std::unique_ptr<Function> function, double scale = 1.0);
  MultiplierFunction(const MultiplierFunction& other);
  MultiplierFunction& operator=(const MultiplierFunction& other);
  MultiplierFunction(MultiplierFunction&&) noexcept = default;
  MultiplierFunction& operator=(MultiplierFunction&&) noexcept = default;
  ~MultiplierFunction() override = default;

  const Function& function() const { return *f_; }
  double scale() const { return scale_; }

  int argumentSize() const override { return f_->argumentSize(); }
  int maxDerivativeOrder() const override { return f_->maxDerivativeOrder(); }
  double calcValue(std::span<const double> x) const override;
  double calcDerivative(std::span<const int> components,
                        std::span<const double> x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "MultiplierFunction"; }

 private:
  std::unique_ptr<Function> f_;
  double scale_;
};

}  // namespace sinew
