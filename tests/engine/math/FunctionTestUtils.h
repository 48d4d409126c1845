#pragma once
// Helpers shared by the engine/math tests: one-argument calls through the
// generic Function interface and central finite differences.
#include <doctest/doctest.h>

#include <array>
#include <span>
#include <vector>

#include "engine/math/Function.h"

namespace sinew::test {

inline double valueAt(const Function& f, double x) {
  const std::array<double, 1> arg{x};
  return f.calcValue(arg);
}

inline double derivativeAt(const Function& f, int order, double x) {
  const std::vector<int> components(static_cast<std::size_t>(order), 0);
  const std::array<double, 1> arg{x};
  return f.calcDerivative(components, arg);
}

/// Central difference of the (order-1)-th derivative (of the value for order 1).
inline double centralDifference(const Function& f, int order, double x, double h) {
  auto g = [&](double t) { return order == 1 ? valueAt(f, t) : derivativeAt(f, order - 1, t); };
  return (g(x + h) - g(x - h)) / (2.0 * h);
}

/// Derivative orders 1..maxOrder at every point against central differences,
/// |exact - fd| <= tol (1 + max(|exact|, |fd|)). Points must stay farther than
/// h from any kink of the (order-1)-th derivative.
inline void checkFiniteDifferences(const Function& f, std::span<const double> points,
                                   int maxOrder, double h = 1e-5, double tol = 1e-6) {
  for (double x : points)
    for (int k = 1; k <= maxOrder; ++k) {
      INFO(f.typeName(), ": derivative order ", k, " at x = ", x);
      CHECK(derivativeAt(f, k, x) == doctest::Approx(centralDifference(f, k, x, h)).epsilon(tol));
    }
}

}  // namespace sinew::test
