// Tests for engine/math/SimmSpline. The reference is an independent dense
// solve of the spline's defining conditions (interpolation, C1 and C2 at the
// knots, end-piece third derivatives equal to 6 x the third divided
// differences of the four end points), plus exact reproduction of cubics.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "engine/math/SimmSpline.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

namespace {

// f[x_i..x_{i+k}] by the divided-difference table.
double dividedDifference(const std::vector<double>& x, const std::vector<double>& y,
                         std::size_t i, std::size_t k) {
  if (k == 0) return y[i];
  return (dividedDifference(x, y, i + 1, k - 1) - dividedDifference(x, y, i, k - 1)) /
         (x[i + k] - x[i]);
}

// Pieces c0 + c1 dt + c2 dt^2 + c3 dt^3 (dt = t - x_k) solved as one dense system.
struct DenseSpline {
  std::vector<double> x;
  Eigen::VectorXd c;

  DenseSpline(const std::vector<double>& xs, const std::vector<double>& ys) : x(xs) {
    const int n = static_cast<int>(xs.size()), p = n - 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4 * p, 4 * p);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(4 * p);
    int row = 0;
    for (int k = 0; k < p; ++k) {
      const double h = xs[k + 1] - xs[k];
      A(row, 4 * k) = 1;
      b(row++) = ys[k];
      for (int j = 0; j < 4; ++j) A(row, 4 * k + j) = std::pow(h, j);
      b(row++) = ys[k + 1];
      if (k + 1 < p) {  // C1 and C2 with piece k + 1
        for (int j = 1; j < 4; ++j) A(row, 4 * k + j) = j * std::pow(h, j - 1);
        A(row++, 4 * (k + 1) + 1) = -1;
        for (int j = 2; j < 4; ++j) A(row, 4 * k + j) = j * (j - 1) * std::pow(h, j - 2);
        A(row++, 4 * (k + 1) + 2) = -2;
      }
    }
    A(row, 3) = 1;
    b(row++) = dividedDifference(xs, ys, 0, 3);
    A(row, 4 * (p - 1) + 3) = 1;
    b(row++) = dividedDifference(xs, ys, static_cast<std::size_t>(n - 4), 3);
    c = A.fullPivLu().solve(b);
  }

  // Inside [x_0, x_{n-1}] only.
  double derivative(int order, double t) const {
    std::size_t k = 0;
    while (k + 2 < x.size() && t >= x[k + 1]) ++k;
    const double dt = t - x[k];
    double sum = 0;
    for (int j = order; j < 4; ++j) {
      double f = 1;
      for (int i = 0; i < order; ++i) f *= j - i;
      sum += f * c(static_cast<int>(4 * k) + j) * std::pow(dt, j - order);
    }
    return sum;
  }
};

const std::vector<double> kX{-1.0, -0.4, 0.3, 0.5, 1.4, 2.0, 3.1};
const std::vector<double> kY{0.2, -0.5, 0.7, 0.9, -0.1, 0.4, 0.0};

double cubic(double x) { return 2 * x * x * x - x * x + 3 * x - 1; }
double cubic1(double x) { return 6 * x * x - 2 * x + 3; }
double cubic2(double x) { return 12 * x - 2; }

}  // namespace

TEST_CASE("SimmSpline: matches a dense solve of its defining conditions") {
  const SimmSpline s(kX, kY);
  const DenseSpline ref(kX, kY);
  for (double t : {-1.0, -0.8, -0.41, 0.0, 0.3, 0.45, 0.9, 1.4, 1.7, 2.5, 3.1})
    for (int k = 0; k <= 3; ++k) {
      INFO("t = ", t, ", order ", k);
      const double got = k == 0 ? s.value(t) : s.derivative(k, t);
      CHECK(got == doctest::Approx(ref.derivative(k, t)).epsilon(1e-9));
    }
  for (std::size_t i = 0; i < kX.size(); ++i) CHECK(s.value(kX[i]) == doctest::Approx(kY[i]));
}

TEST_CASE("SimmSpline: reproduces a cubic exactly on uneven knots") {
  const std::vector<double> x{-1.0, -0.3, 0.4, 1.5, 2.0, 3.1};
  std::vector<double> y;
  for (double xi : x) y.push_back(cubic(xi));
  const SimmSpline s(x, y);
  for (double t : {-1.0, -0.65, 0.0, 0.4, 1.0, 1.9, 2.6, 3.1}) {
    CHECK(s.value(t) == doctest::Approx(cubic(t)));
    CHECK(s.derivative(1, t) == doctest::Approx(cubic1(t)));
    CHECK(s.derivative(2, t) == doctest::Approx(cubic2(t)));
    CHECK(s.derivative(3, t) == doctest::Approx(12.0));
  }
  // Beyond the ends: the tangent line at the end knot; s'' = 0 there.
  CHECK(s.value(-2.0) == doctest::Approx(cubic(-1.0) - cubic1(-1.0)));
  CHECK(s.value(4.0) == doctest::Approx(cubic(3.1) + 0.9 * cubic1(3.1)));
  CHECK(s.derivative(1, -2.0) == doctest::Approx(cubic1(-1.0)));
  CHECK(s.derivative(2, -2.0) == 0.0);
  CHECK(s.derivative(2, 4.0) == 0.0);
  CHECK(s.derivative(3, 4.0) == 0.0);
  CHECK(s.derivative(4, 1.0) == 0.0);
}

TEST_CASE("SimmSpline: three points give the parabola, two the line") {
  auto parabola = [](double x) { return 0.5 * x * x - 2 * x + 1; };
  const SimmSpline three({-1.0, 0.5, 2.0}, {parabola(-1.0), parabola(0.5), parabola(2.0)});
  for (double t : {-1.0, -0.2, 0.5, 1.3, 2.0}) {
    CHECK(three.value(t) == doctest::Approx(parabola(t)));
    CHECK(three.derivative(2, t) == doctest::Approx(1.0));
  }
  const double slopeAt2 = 2.0 - 2.0;  // parabola'(x) = x - 2
  CHECK(three.value(3.0) == doctest::Approx(parabola(2.0) + 1.0 * slopeAt2));
  CHECK(three.value(-2.0) == doctest::Approx(parabola(-1.0) - 1.0 * (-1.0 - 2.0)));
  const SimmSpline two({1.0, 3.0}, {2.0, 1.0});
  CHECK(two.value(2.0) == doctest::Approx(1.5));
  CHECK(two.value(5.0) == doctest::Approx(0.0));
  CHECK(two.derivative(1, 0.0) == doctest::Approx(-0.5));
  CHECK(two.derivative(2, 2.0) == 0.0);
}

TEST_CASE("SimmSpline: derivatives match finite differences, also beyond the ends") {
  // Knee translation of gait10dof18musc_subject01.osim (knee_angle_r -> x), radians.
  const SimmSpline knee({-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533,
                         0.197344, 0.337395, 0.490178, 1.52146, 2.0944},
                        {-0.0032, 0.00179, 0.00411, 0.00410, 0.00212, -0.0010, -0.0031,
                         -0.005227, -0.005435, -0.005574, -0.005435, -0.00525});
  const std::array<double, 9> points{-2.5, -2.09, -1.9, -1.0, -0.2, 0.0, 0.34, 2.09, 3.0};
  test::checkFiniteDifferences(knee, points, 3, 1e-6);
  const SimmSpline s(kX, kY);
  const std::array<double, 6> more{-1.5, -0.99, 0.31, 0.49, 3.09, 3.5};
  test::checkFiniteDifferences(s, more, 3, 1e-6);
}

TEST_CASE("SimmSpline: errors") {
  CHECK_THROWS_WITH_AS(SimmSpline({0.0}, {0.0}),
                       doctest::Contains("SimmSpline: too few points; got 1, expected at least 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(SimmSpline({0.0, 1.0}, {0.0, 1.0, 2.0}),
                       doctest::Contains("SimmSpline: x and y must have the same size; got 2 x values and 3 y values"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(SimmSpline({0.0, 1.0, 1.0, 2.0}, {0.0, 1.0, 2.0, 3.0}),
                       doctest::Contains("SimmSpline: x must be strictly increasing; got x[2] = 1 after x[1] = 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(SimmSpline({0.0, 1.0}, {0.0, INFINITY}),
                       doctest::Contains("SimmSpline: y must be finite; got y[1] = inf"),
                       std::invalid_argument);
  const SimmSpline s({0.0, 1.0}, {0.0, 1.0});
  const std::array<double, 2> two{0.0, 1.0};
  CHECK_THROWS_WITH_AS(s.calcValue(two), doctest::Contains("SimmSpline: wrong number of arguments; got 2"),
                       std::invalid_argument);
  const std::array<double, 1> one{0.5};
  CHECK_THROWS_WITH_AS(s.calcDerivative(std::span<const int>(), one),
                       doctest::Contains("SimmSpline: derivative order must be at least 1; got 0"),
                       std::invalid_argument);
}

TEST_CASE("SimmSpline: clone is an independent deep copy") {
  auto original = std::make_unique<SimmSpline>(kX, kY);
  const double v = original->value(1.1), d2 = original->derivative(2, 1.1);
  auto copy = original->clone();
  CHECK(copy.get() != original.get());
  original.reset();
  CHECK(test::valueAt(*copy, 1.1) == doctest::Approx(v));
  CHECK(test::derivativeAt(*copy, 2, 1.1) == doctest::Approx(d2));
}
