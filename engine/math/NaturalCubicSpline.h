#pragma once
// Natural cubic interpolating spline (s'' = 0 at both end knots).
#include <vector>

#include "engine/math/Function.h"
#include "engine/math/PiecewiseCubic.h"

namespace sinew {

/// C2 cubic spline through (x_i, y_i) with s''(x_0) = s''(x_{n-1}) = 0; beyond
/// the ends it continues along the end tangents (linear extrapolation, as SIMM
/// and OpenSim splines do), which keeps it C2 everywhere. Two points give the
/// straight line. Derivatives up to 3; higher orders are 0.
///
/// Note: OpenSim 4 reads an XML <NaturalCubicSpline> as a SimmSpline (its old
/// class of that name was SIMM's spline, see RegisterTypes_osimCommon), so a
/// model loader must build SimmSpline for that tag to reproduce OpenSim.
/// Properties: `x`, `y`.
class NaturalCubicSpline final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument unless x, y have the same size >= 2, are
  /// finite and x is strictly increasing.
  NaturalCubicSpline(std::vector<double> x, std::vector<double> y);

  const std::vector<double>& x() const { return pieces_.x(); }
  const std::vector<double>& y() const { return pieces_.y(); }

  int maxDerivativeOrder() const override { return 3; }
  double value(double x) const override { return pieces_.value(x); }
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "NaturalCubicSpline"; }

 private:
  PiecewiseCubic pieces_;
};

}  // namespace sinew
