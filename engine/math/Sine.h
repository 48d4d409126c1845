#pragma once
// OpenSim's Sine: f(x) = amplitude sin(omega x + phase) + offset.
#include "engine/math/Function.h"

namespace sinew {

/// Properties `amplitude`, `omega`, `phase`, `offset` (OpenSim defaults 1, 1, 0, 0).
/// Derivatives of every order.
class Sine final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument if any value is not finite.
  explicit Sine(double amplitude = 1.0, double omega = 1.0, double phase = 0.0,
                double offset = 0.0);

  double amplitude() const { return amplitude_; }
  double omega() const { return omega_; }
  double phase() const { return phase_; }
  double offset() const { return offset_; }

  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double x) const override;
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "Sine"; }

 private:
  double amplitude_, omega_, phase_, offset_;
};

}  // namespace sinew
