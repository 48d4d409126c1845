#include "engine/math/PiecewiseCubic.h"

#include "engine/math/FunctionChecks.h"

namespace sinew {

// Piece k from its end curvatures M_k, M_{k+1} (de Boor, A Practical Guide to
// Splines, ch. IV): c = M_k / 2, d = (M_{k+1} - M_k) / (6h),
// b = (y_{k+1} - y_k)/h - h (2 M_k + M_{k+1}) / 6.
PiecewiseCubic::PiecewiseCubic(std::span<const double> x, std::span<const double> y,
                               std::span<const double> M)
    : x_(x.begin(), x.end()), y_(y.begin(), y.end()) {
  const std::size_t pieces = x_.size() - 1;
  b_.resize(pieces);
  c_.resize(pieces);
  d_.resize(pieces);
  for (std::size_t k = 0; k < pieces; ++k) {
    const double h = x_[k + 1] - x_[k];
    b_[k] = (y_[k + 1] - y_[k]) / h - h * (2.0 * M[k] + M[k + 1]) / 6.0;
    c_[k] = 0.5 * M[k];
    d_[k] = (M[k + 1] - M[k]) / (6.0 * h);
  }
  const std::size_t last = pieces - 1;
  const double h = x_[last + 1] - x_[last];
  slopeFirst_ = b_[0];
  slopeLast_ = b_[last] + h * (2.0 * c_[last] + 3.0 * h * d_[last]);
}

double PiecewiseCubic::value(double t) const {
  if (t < x_.front()) return y_.front() + (t - x_.front()) * slopeFirst_;
  if (t > x_.back()) return y_.back() + (t - x_.back()) * slopeLast_;
  const auto k = static_cast<std::size_t>(findInterval(x_, t));
  const double dt = t - x_[k];
  return y_[k] + dt * (b_[k] + dt * (c_[k] + dt * d_[k]));
}

double PiecewiseCubic::derivative(int order, double t) const {
  if (t < x_.front()) return order == 1 ? slopeFirst_ : 0.0;
  if (t > x_.back()) return order == 1 ? slopeLast_ : 0.0;
  const auto k = static_cast<std::size_t>(findInterval(x_, t));
  const double dt = t - x_[k];
  switch (order) {
    case 1: return b_[k] + dt * (2.0 * c_[k] + 3.0 * dt * d_[k]);
    case 2: return 2.0 * c_[k] + 6.0 * dt * d_[k];
    case 3: return 6.0 * d_[k];
    default: return 0.0;
  }
}

void solveTridiagonal(std::span<const double> sub, std::span<double> diag,
                      std::span<const double> super, std::span<double> rhs) {
  const std::size_t n = diag.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * super[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  rhs[n - 1] /= diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) rhs[i] = (rhs[i] - super[i] * rhs[i + 1]) / diag[i];
}

}  // namespace sinew
