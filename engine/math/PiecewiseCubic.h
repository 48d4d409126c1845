#pragma once
// Storage and evaluation of a C2 cubic spline with SIMM's linear extrapolation,
// shared by SimmSpline and NaturalCubicSpline (which differ only in their end
// conditions).
#include <span>
#include <vector>

namespace sinew {

/// s(t) = y_k + b_k dt + c_k dt^2 + d_k dt^3, dt = t - x_k, on [x_k, x_{k+1})
/// (the last piece also at x_{n-1}); beyond the ends, the tangent line at the
/// end knot, so s'' = s''' = 0 there. No allocation after construction.
class PiecewiseCubic {
 public:
  /// From the knots and the second derivatives M at the knots (sizes equal,
  /// >= 2, x strictly increasing: the caller has checked).
  PiecewiseCubic(std::span<const double> x, std::span<const double> y,
                 std::span<const double> M);

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  double value(double t) const;
  /// d^order s / dt^order, order >= 1 (orders above 3 are 0).
  double derivative(int order, double t) const;

 private:
  std::vector<double> x_, y_, b_, c_, d_;  // b_, c_, d_ per piece (n-1)
  double slopeFirst_ = 0.0;                // s'(x_0)
  double slopeLast_ = 0.0;                 // s'(x_{n-1})
};

/// Solves sub[i] u[i-1] + diag[i] u[i] + super[i] u[i+1] = rhs[i] for u (Thomas
/// algorithm, no pivoting; sub[0] and super[n-1] are ignored). Overwrites diag
/// and returns u in rhs.
void solveTridiagonal(std::span<const double> sub, std::span<double> diag,
                      std::span<const double> super, std::span<double> rhs);

}  // namespace sinew
