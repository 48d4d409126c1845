// Tests for engine/math/GCVSpline. The reference is an independent dense solve
// of the natural spline in the truncated-power basis,
//   s(t) = sum_{k<m} beta_k t^k + sum_i alpha_i (t - x_i)_+^(2m-1),
//   s(x_i) = y_i, sum_i alpha_i x_i^k = 0 (k < m; natural beyond x_{n-1}),
// and, for m = 2, the separately coded NaturalCubicSpline.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "engine/math/GCVSpline.h"
#include "engine/math/NaturalCubicSpline.h"
#include "engine/math/PiecewiseLinearFunction.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

namespace {

double falling(int k, int r) {
  double f = 1;
  for (int i = 0; i < r; ++i) f *= k - i;
  return f;
}

// Solved in long double: the basis is ill-conditioned for m = 4.
struct TruncatedPowerSpline {
  using Real = long double;
  using MatrixR = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorR = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
  int m;
  std::vector<double> x;
  VectorR beta, alpha;

  TruncatedPowerSpline(int halfOrder, const std::vector<double>& xs, const std::vector<double>& ys)
      : m(halfOrder), x(xs) {
    const int n = static_cast<int>(xs.size()), d = 2 * m - 1;
    MatrixR A = MatrixR::Zero(n + m, n + m);
    VectorR b = VectorR::Zero(n + m);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < m; ++k) A(i, k) = std::pow(Real(xs[i]), k);
      for (int j = 0; j < i; ++j) A(i, m + j) = std::pow(Real(xs[i]) - xs[j], d);
      b(i) = ys[i];
    }
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < n; ++j) A(n + k, m + j) = std::pow(Real(xs[j]), k);
    const VectorR sol = A.fullPivLu().solve(b);
    beta = sol.head(m);
    alpha = sol.tail(n);
  }

  double derivative(int r, double t) const {
    const int d = 2 * m - 1;
    Real sum = 0;
    for (int k = r; k < m; ++k) sum += beta(k) * falling(k, r) * std::pow(Real(t), k - r);
    if (r > d) return static_cast<double>(sum);
    for (std::size_t j = 0; j < x.size(); ++j)
      if (t > x[j])
        sum += alpha(static_cast<int>(j)) * falling(d, r) * std::pow(Real(t) - x[j], d - r);
    return static_cast<double>(sum);
  }
};

// OpenSim's own example of a GCVSpline (testJointConstraints.osim, spline_slider).
const std::vector<double> kX{0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1};
const std::vector<double> kY{0.573621, 0.44629, 0.319214, 0.183898, 0.0920755, 0.0407125,
                             -0.0085371, -0.040781, -0.0774591, -0.133466, -0.219896};

// Uneven knots on [0, 1] with a fixed seed.
void unevenData(int n, std::vector<double>& x, std::vector<double>& y) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.5, 2.0), value(-1.0, 1.0);
  x.assign(1, 0.0);
  for (int i = 1; i < n; ++i) x.push_back(x.back() + gap(rng));
  for (double& xi : x) xi /= x.back();
  y.clear();
  for (int i = 0; i < n; ++i) y.push_back(value(rng));
}

}  // namespace

TEST_CASE("GCVSpline: matches the truncated-power natural spline for m = 1..4") {
  std::vector<double> x, y;
  unevenData(10, x, y);
  const std::vector<double> probes{-0.3, -0.01, 0.013, 0.2, 0.37, 0.55, 0.81, 0.999, 1.02, 1.4};
  for (int m = 1; m <= 4; ++m) {
    const GCVSpline s(m, x, y);
    const TruncatedPowerSpline ref(m, x, y);
    CHECK(s.degree() == 2 * m - 1);
    for (int r = 0; r <= 2 * m; ++r) {
      // Errors relative to the derivative's size over the probes: s^(r) has
      // zero crossings where cancellation leaves only absolute accuracy.
      double size = 1.0;
      for (double t : probes) size = std::max(size, std::abs(ref.derivative(r, t)));
      for (double t : probes) {
        INFO("m = ", m, ", t = ", t, ", order ", r);
        const double got = r == 0 ? s.value(t) : s.derivative(r, t);
        CHECK(std::abs(got - ref.derivative(r, t)) <= 1e-9 * size);
      }
    }
  }
}

TEST_CASE("GCVSpline: half order 2 is the natural cubic spline, 1 the broken line") {
  std::vector<double> x, y;
  unevenData(8, x, y);
  const GCVSpline cubic(2, x, y);
  const NaturalCubicSpline natural(x, y);
  const GCVSpline linear(1, x, y);
  const PiecewiseLinearFunction broken(x, y);
  for (double t : {-0.5, 0.0, 0.05, 0.33, 0.6, 0.97, 1.0, 2.0}) {
    CHECK(cubic.value(t) == doctest::Approx(natural.value(t)));
    CHECK(cubic.derivative(1, t) == doctest::Approx(natural.derivative(1, t)));
    CHECK(cubic.derivative(2, t) == doctest::Approx(natural.derivative(2, t)).epsilon(1e-8).scale(1.0));
    if (t >= x.front() && t <= x.back()) CHECK(linear.value(t) == doctest::Approx(broken.value(t)));
  }
  CHECK(linear.value(-1.0) == y.front());  // degree m-1 = 0 continuation
  CHECK(linear.value(3.0) == y.back());
  CHECK(linear.derivative(1, 3.0) == 0.0);
}

TEST_CASE("GCVSpline: quintic interpolates, is natural and C4 at the knots") {
  const GCVSpline s(kX, kY);  // half order 3
  CHECK(s.halfOrder() == 3);
  CHECK(s.maxDerivativeOrder() == 5);
  for (std::size_t i = 0; i < kX.size(); ++i) CHECK(s.value(kX[i]) == doctest::Approx(kY[i]));
  const double e = 1e-9;
  for (int j = 3; j <= 4; ++j) {  // s^(m..2m-2) vanish at the ends
    CHECK(std::abs(s.derivative(j, kX.front())) < 1e-6);
    CHECK(std::abs(s.derivative(j, kX.back() - e)) < 1e-4);
  }
  for (std::size_t i = 1; i + 1 < kX.size(); ++i)
    for (int j = 1; j <= 4; ++j) {
      INFO("knot ", i, ", order ", j);
      CHECK(s.derivative(j, kX[i] - e) ==
            doctest::Approx(s.derivative(j, kX[i] + e)).epsilon(1e-5).scale(1.0));
    }
  CHECK(s.derivative(6, 0.45) == 0.0);
  CHECK(s.derivative(3, 1.5) == 0.0);   // quadratic continuation
  CHECK(s.derivative(2, -0.5) == doctest::Approx(s.derivative(2, 0.0)));
}

TEST_CASE("GCVSpline: reproduces polynomials of degree below m, also beyond the ends") {
  auto q = [](double t) { return 1.5 * t * t - 0.4 * t + 0.2; };
  std::vector<double> x, y;
  unevenData(9, x, y);
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = q(x[i]);
  const GCVSpline s(3, x, y);
  for (double t : {-1.0, 0.0, 0.21, 0.5, 0.77, 1.0, 2.0}) {
    CHECK(s.value(t) == doctest::Approx(q(t)));
    CHECK(s.derivative(1, t) == doctest::Approx(3.0 * t - 0.4));
    CHECK(s.derivative(2, t) == doctest::Approx(3.0));
  }
}

TEST_CASE("GCVSpline: derivatives match finite differences") {
  const GCVSpline s(kX, kY);
  const std::array<double, 8> points{-0.4, 0.001, 0.05, 0.099, 0.101, 0.55, 0.999, 1.3};
  test::checkFiniteDifferences(s, points, 5, 1e-6, 1e-5);
  const GCVSpline heptic(4, kX, kY);
  test::checkFiniteDifferences(heptic, points, 7, 1e-6, 1e-4);
}

TEST_CASE("GCVSpline: scales to long control curves") {
  const int n = 5000;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 0.01 * i;
    y[i] = std::sin(x[i]) + 0.1 * std::cos(7.0 * x[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  const GCVSpline s(x, y);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 2.0);
  for (int i = 0; i < n; i += 397) CHECK(s.value(x[i]) == doctest::Approx(y[i]));
  const double t = 12.345;  // smooth data: the spline tracks the curve between knots
  CHECK(s.value(t) == doctest::Approx(std::sin(t) + 0.1 * std::cos(7.0 * t)).epsilon(1e-8));
  CHECK(s.derivative(1, t) == doctest::Approx(std::cos(t) - 0.7 * std::sin(7.0 * t)).epsilon(1e-6));
}

TEST_CASE("GCVSpline: errors") {
  CHECK_THROWS_WITH_AS(GCVSpline(0, kX, kY), doctest::Contains("GCVSpline: half_order must be 1..4; got 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(5, kX, kY), doctest::Contains("got 5"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(3, {0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 1.0, 2.0, 3.0, 4.0}),
                       doctest::Contains("GCVSpline: too few points; got 5, expected at least 6"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(3, kX, {1.0, 2.0}), doctest::Contains("GCVSpline: x and y must have the same size"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(3, kX, kY, {1.0, 1.0}),
                       doctest::Contains("weights must have one entry per point; got 2, expected 11"),
                       std::invalid_argument);
  std::vector<double> w(kX.size(), 1.0);
  w[4] = 0.0;
  CHECK_THROWS_WITH_AS(GCVSpline(3, kX, kY, w), doctest::Contains("weights must be positive; got weights[4] = 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(3, kX, kY, {}, 0.01),
                       doctest::Contains("GCVSpline: error_variance 0.01 is not supported; got a smoothing fit"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(3, kX, kY, {}, -1.0), doctest::Contains("got a GCV fit"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(GCVSpline(3, kX, kY, {}, NAN), doctest::Contains("error_variance must be finite"),
                       std::invalid_argument);
  std::vector<double> x = kX;
  x[3] = x[2];
  CHECK_THROWS_WITH_AS(GCVSpline(3, x, kY), doctest::Contains("x must be strictly increasing; got x[3]"),
                       std::invalid_argument);
  const GCVSpline s(kX, kY);
  CHECK_THROWS_WITH_AS(s.derivative(0, 0.5), doctest::Contains("GCVSpline: derivative order must be at least 1"),
                       std::invalid_argument);
}

TEST_CASE("GCVSpline: weights are kept, and clone is an independent deep copy") {
  std::vector<double> w(kX.size(), 2.0);
  auto original = std::make_unique<GCVSpline>(3, kX, kY, w, 0.0);
  CHECK(original->weights() == w);
  const double v = original->value(0.55), d3 = original->derivative(3, 0.55);
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 0.55) == doctest::Approx(v));
  CHECK(test::derivativeAt(*copy, 3, 0.55) == doctest::Approx(d3));
}
