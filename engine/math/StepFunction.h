#pragma once
// OpenSim's StepFunction: a smooth (quintic) step, as SimTK::Function::Step.
#include "engine/math/Function.h"

namespace sinew {

/// With u = (x - t0) / (t1 - t0): f = v0 for u <= 0, v1 for u >= 1 and
/// v0 + (v1 - v0) (10u^3 - 15u^4 + 6u^5) between (SimTK::stepUp), which has zero
/// slope and curvature at both ends. t0 > t1 is allowed (then the step runs
/// toward smaller x), as in SimTK. Derivatives of every order (0 outside the
/// transition). Properties: `transition_start_time` t0, `transition_end_time` t1,
/// `start_value` v0, `end_value` v1 (OpenSim defaults 0.99, 1.01, 0, 1).
class StepFunction final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument if a value is not finite or t0 == t1.
  explicit StepFunction(double transitionStartTime = 0.99, double transitionEndTime = 1.01,
                        double startValue = 0.0, double endValue = 1.0);

  double transitionStartTime() const { return t0_; }
  double transitionEndTime() const { return t1_; }
  double startValue() const { return v0_; }
  double endValue() const { return v1_; }

  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double value(double x) const override;
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "StepFunction"; }

 private:
  double t0_, t1_, v0_, v1_;
};

}  // namespace sinew
