#include "engine/math/PiecewiseConstantFunction.h"

#include <algorithm>

namespace sinew {

PiecewiseConstantFunction::PiecewiseConstantFunction(std::vector<double> x,
                                                     std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  requireKnots("PiecewiseConstantFunction", x_, y_, 1);
}

double PiecewiseConstantFunction::value(double x) const {
  const auto past = std::upper_bound(x_.begin(), x_.end(), x) - x_.begin();
  return y_[static_cast<std::size_t>(std::max<std::ptrdiff_t>(past - 1, 0))];
}

double PiecewiseConstantFunction::derivative(int order, double) const {
  requireDerivativeOrder("PiecewiseConstantFunction", order);
  return 0.0;
}

std::unique_ptr<Function> PiecewiseConstantFunction::clone() const {
  return std::make_unique<PiecewiseConstantFunction>(*this);
}

}  // namespace sinew
