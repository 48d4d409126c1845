#include "engine/math/PiecewiseLinearFunction.h"

namespace sinew {

PiecewiseLinearFunction::PiecewiseLinearFunction(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  requireKnots("PiecewiseLinearFunction", x_, y_, 2);
  slope_.resize(x_.size() - 1);
  for (std::size_t k = 0; k + 1 < x_.size(); ++k)
    slope_[k] = (y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]);
}

// Segment k also serves the extrapolation on its side, so one formula covers all x.
double PiecewiseLinearFunction::value(double x) const {
  const auto k = static_cast<std::size_t>(findInterval(x_, x));
  return y_[k] + (x - x_[k]) * slope_[k];
}

double PiecewiseLinearFunction::derivative(int order, double x) const {
  requireDerivativeOrder("PiecewiseLinearFunction", order);
  if (order > 1) return 0.0;
  return slope_[static_cast<std::size_t>(findInterval(x_, x))];
}

std::unique_ptr<Function> PiecewiseLinearFunction::clone() const {
  return std::make_unique<PiecewiseLinearFunction>(*this);
}

}  // namespace sinew
