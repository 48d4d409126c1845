#pragma once
// Horner evaluation of a polynomial or one of its derivatives from ascending
// coefficients; shared by PolynomialFunction, StepFunction and GCVSpline.
#include <cstddef>
#include <span>

namespace sinew {

/// k (k-1) ... (k-r+1), the factor d^r/dt^r t^k = fallingFactorial(k, r) t^(k-r).
inline double fallingFactorial(int k, int r) {
  double f = 1.0;
  for (int i = 0; i < r; ++i) f *= k - i;
  return f;
}

/// d^order/dt^order of sum_k c[k] t^k, order >= 0; 0 when order >= c.size().
inline double evalPolynomial(std::span<const double> c, int order, double t) {
  double acc = 0.0;
  for (int k = static_cast<int>(c.size()) - 1; k >= order; --k)
    acc = acc * t + c[static_cast<std::size_t>(k)] * fallingFactorial(k, order);
  return acc;
}

}  // namespace sinew
