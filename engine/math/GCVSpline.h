#pragma once
// OpenSim's GCVSpline (Woltring 1986, GCVSPL, as SimTK::SplineFitter calls it):
// a natural spline of odd degree 2m-1, m = half_order.
#include <vector>

#include "engine/math/Function.h"

namespace sinew {

/// The natural interpolating spline of degree 2m-1 through (x_i, y_i): a
/// polynomial of degree 2m-1 on each [x_k, x_{k+1}), C^(2m-2) at the knots,
/// with s^(j)(x_0) = s^(j)(x_{n-1}) = 0 for j = m..2m-2. Beyond the ends it
/// is the natural continuation, the polynomial of degree m-1 matching s and
/// its first m-1 derivatives at the end knot (m = 3: quadratic; m = 2: the
/// tangent line, the natural cubic spline; m = 1: constant). At x >= x_{n-1}
/// the continuation is used, as GCVSPL's SPLDER does. Derivatives up to 2m-1
/// (piecewise constant); higher orders are 0.
///
/// Supported: half_order 1..4 and error_variance == 0, which OpenSim maps to
/// SplineFitter::fitFromErrorVariance(degree, x, y, 0). GCVSPL then shrinks
/// the smoothing parameter to its floor (p el = 1e-15), i.e. it interpolates to
/// rounding; that is what OpenSim's models and control files use. Smoothing
/// (error_variance > 0) and GCV mode (error_variance < 0) throw
/// std::invalid_argument. `weights` are validated but, like OpenSim (whose
/// SplineFitter passes unit weights), do not change the interpolating spline.
/// The stored `coefficients` property is not read: the spline is refitted.
/// Properties: `half_order`, `error_variance`, `x`, `y`, `weights`.
class GCVSpline final : public ScalarFunction {
 public:
  static constexpr int kDefaultHalfOrder = 3;  // quintic

  /// Throws std::invalid_argument for half_order outside 1..4, fewer than
  /// 2 half_order points, x, y (or weights, if given) of different sizes,
  /// non-finite data, x not strictly increasing, non-positive weights or a
  /// non-zero error_variance. Empty weights mean all 1.
  GCVSpline(int halfOrder, std::vector<double> x, std::vector<double> y,
            std::vector<double> weights = {}, double errorVariance = 0.0);
  /// Quintic (half_order 3), unit weights, error_variance 0.
  GCVSpline(std::vector<double> x, std::vector<double> y);

  int halfOrder() const { return m_; }
  int degree() const { return 2 * m_ - 1; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& weights() const { return w_; }
  double errorVariance() const { return errorVariance_; }

  int maxDerivativeOrder() const override { return 2 * m_ - 1; }
  double value(double x) const override;
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "GCVSpline"; }

 private:
  void validate() const;
  void fit();
  double evaluate(int order, double t) const;

  int m_;
  std::vector<double> x_, y_, w_;
  double errorVariance_;
  // Piece k is sum_j a_[2m k + j] u^j with u = (t - x_k) / h_k.
  std::vector<double> a_;
  std::vector<double> invH_;  // 1 / h_k
  // Continuations: sum_j c[j] (t - x_end)^j, j < m.
  std::vector<double> before_, after_;
};

}  // namespace sinew
