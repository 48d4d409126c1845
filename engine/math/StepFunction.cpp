#include "engine/math/StepFunction.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/math/PolynomialEval.h"

namespace sinew {
namespace {

// stepUp(u) = 10u^3 - 15u^4 + 6u^5, ascending coefficients.
constexpr std::array<double, 6> kStepUp = {0.0, 0.0, 0.0, 10.0, -15.0, 6.0};

}  // namespace

StepFunction::StepFunction(double transitionStartTime, double transitionEndTime,
                           double startValue, double endValue)
    : t0_(transitionStartTime), t1_(transitionEndTime), v0_(startValue), v1_(endValue) {
  requireFinite("StepFunction", "transition_start_time", t0_);
  requireFinite("StepFunction", "transition_end_time", t1_);
  requireFinite("StepFunction", "start_value", v0_);
  requireFinite("StepFunction", "end_value", v1_);
  if (t0_ == t1_) {
    std::ostringstream msg;
    msg << "StepFunction: the transition has zero length; got transition_start_time = "
        << "transition_end_time = " << t0_
        << ", expected different times; widen the transition";
    throw std::invalid_argument(msg.str());
  }
}

double StepFunction::value(double x) const {
  const double u = (x - t0_) / (t1_ - t0_);
  if (u <= 0.0) return v0_;
  if (u >= 1.0) return v1_;
  return v0_ + (v1_ - v0_) * evalPolynomial(kStepUp, 0, u);
}

// d^k f/dx^k = (v1 - v0) stepUp^(k)(u) / (t1 - t0)^k inside the transition.
double StepFunction::derivative(int order, double x) const {
  requireDerivativeOrder("StepFunction", order);
  const double u = (x - t0_) / (t1_ - t0_);
  if (u <= 0.0 || u >= 1.0 || order >= static_cast<int>(kStepUp.size())) return 0.0;
  return (v1_ - v0_) * evalPolynomial(kStepUp, order, u) / std::pow(t1_ - t0_, order);
}

std::unique_ptr<Function> StepFunction::clone() const {
  return std::make_unique<StepFunction>(*this);
}

}  // namespace sinew
