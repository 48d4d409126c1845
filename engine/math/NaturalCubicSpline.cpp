#include "engine/math/NaturalCubicSpline.h"

namespace sinew {
namespace {

// Knot curvatures M of the natural spline: M_0 = M_{n-1} = 0 and, inside,
// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (D_i - D_{i-1}),
// D_i the slope of segment i (de Boor, ch. IV).
std::vector<double> naturalCurvatures(const std::vector<double>& x,
                                      const std::vector<double>& y) {
  requireKnots("NaturalCubicSpline", x, y, 2);
  const std::size_t n = x.size();
  std::vector<double> sub(n, 0.0), diag(n, 1.0), super(n, 0.0), M(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    sub[i] = h0;
    diag[i] = 2.0 * (h0 + h1);
    super[i] = h1;
    M[i] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
  }
  solveTridiagonal(sub, diag, super, M);
  return M;
}

}  // namespace

NaturalCubicSpline::NaturalCubicSpline(std::vector<double> x, std::vector<double> y)
    : pieces_(x, y, naturalCurvatures(x, y)) {}

double NaturalCubicSpline::derivative(int order, double x) const {
  requireDerivativeOrder("NaturalCubicSpline", order);
  return pieces_.derivative(order, x);
}

std::unique_ptr<Function> NaturalCubicSpline::clone() const {
  return std::make_unique<NaturalCubicSpline>(*this);
}

}  // namespace sinew
