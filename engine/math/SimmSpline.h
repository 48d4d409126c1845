#pragma once
// OpenSim's SimmSpline: SIMM's cubic interpolating spline (the spline routine
// of Forsythe, Malcolm & Moler, Computer Methods for Mathematical
// Computations, 1977), used by CustomJoint knee translations and path points.
#include <vector>

#include "engine/math/Function.h"
#include "engine/math/PiecewiseCubic.h"

namespace sinew {

/// C2 cubic spline through (x_i, y_i) whose third derivative in the first and
/// last pieces equals that of the cubic through the first (last) four points,
/// so cubics are reproduced exactly. Three points give the parabola through
/// them, two the straight line. Beyond the ends: linear extrapolation along
/// the end tangents (s'' = 0 there; at the end knots themselves s'' is the end
/// piece's value, as in OpenSim). Derivatives up to 3 (OpenSim stops at 2);
/// higher orders are 0. Properties: `x`, `y`.
class SimmSpline final : public ScalarFunction {
 public:
  /// Throws std::invalid_argument unless x, y have the same size >= 2, are
  /// finite and x is strictly increasing.
  SimmSpline(std::vector<double> x, std::vector<double> y);

  const std::vector<double>& x() const { return pieces_.x(); }
  const std::vector<double>& y() const { return pieces_.y(); }

  int maxDerivativeOrder() const override { return 3; }
  double value(double x) const override { return pieces_.value(x); }
  double derivative(int order, double x) const override;
  std::unique_ptr<Function> clone() const override;
  const char* typeName() const override { return "SimmSpline"; }

 private:
  PiecewiseCubic pieces_;
};

}  // namespace sinew
