#include "engine/math/SimmSpline.h"

namespace sinew {
namespace {

// Third divided difference f[x_i, x_{i+1}, x_{i+2}, x_{i+3}].
double thirdDifference(const std::vector<double>& x, const std::vector<double>& y,
                       std::size_t i) {
  auto slope = [&](std::size_t j) { return (y[j + 1] - y[j]) / (x[j + 1] - x[j]); };
  const double left = (slope(i + 1) - slope(i)) / (x[i + 2] - x[i]);
  const double right = (slope(i + 2) - slope(i + 1)) / (x[i + 3] - x[i + 1]);
  return (right - left) / (x[i + 3] - x[i]);
}

// Knot curvatures M (FMM's sigma times 6). Inside, the C2 conditions
// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (D_i - D_{i-1});
// at the ends, s''' of the end piece = 6 x the third divided difference of the
// four end points (0 when n == 3):
//   -h_0 M_0 + h_0 M_1 = 6 h_0^2 f[x_0..x_3],
//   h_{n-2} M_{n-2} - h_{n-2} M_{n-1} = -6 h_{n-2}^2 f[x_{n-4}..x_{n-1}].
std::vector<double> fmmCurvatures(const std::vector<double>& x, const std::vector<double>& y) {
  requireKnots("SimmSpline", x, y, 2);
  const std::size_t n = x.size();
  std::vector<double> M(n, 0.0);
  if (n == 2) return M;
  std::vector<double> sub(n, 0.0), diag(n), super(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    sub[i] = h0;
    diag[i] = 2.0 * (h0 + h1);
    super[i] = h1;
    M[i] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
  }
  const double hFirst = x[1] - x[0], hLast = x[n - 1] - x[n - 2];
  diag[0] = -hFirst;
  super[0] = hFirst;
  sub[n - 1] = hLast;
  diag[n - 1] = -hLast;
  if (n > 3) {
    M[0] = 6.0 * hFirst * hFirst * thirdDifference(x, y, 0);
    M[n - 1] = -6.0 * hLast * hLast * thirdDifference(x, y, n - 4);
  }
  solveTridiagonal(sub, diag, super, M);
  return M;
}

}  // namespace

SimmSpline::SimmSpline(std::vector<double> x, std::vector<double> y)
    : pieces_(x, y, fmmCurvatures(x, y)) {}

double SimmSpline::derivative(int order, double x) const {
  requireDerivativeOrder("SimmSpline", order);
  return pieces_.derivative(order, x);
}

std::unique_ptr<Function> SimmSpline::clone() const {
  return std::make_unique<SimmSpline>(*this);
}

}  // namespace sinew
