// Tests for engine/math/NaturalCubicSpline. References are hand-solved cases,
// exact reproduction of linear data, and the spline's defining conditions.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/NaturalCubicSpline.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

namespace {

const std::vector<double> kX{-1.0, -0.4, 0.3, 0.5, 1.4, 2.0, 3.1};
const std::vector<double> kY{0.2, -0.5, 0.7, 0.9, -0.1, 0.4, 0.0};

}  // namespace

TEST_CASE("NaturalCubicSpline: hand-solved three-point case") {
  // Through (0,0), (1,1), (2,0): M_1 = 6 (-1 - 1) / (2 (1 + 1)) = -3, so on
  // [0, 1] s = 1.5 t - 0.5 t^3 and the end slopes are +-1.5.
  const NaturalCubicSpline s({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  CHECK(s.value(0.5) == doctest::Approx(0.6875));
  CHECK(s.value(1.5) == doctest::Approx(0.6875));
  CHECK(s.derivative(1, 0.0) == doctest::Approx(1.5));
  CHECK(s.derivative(2, 1.0) == doctest::Approx(-3.0));
  CHECK(s.derivative(3, 0.5) == doctest::Approx(-3.0));
  CHECK(s.value(-1.0) == doctest::Approx(-1.5));
  CHECK(s.value(3.0) == doctest::Approx(-1.5));
}

TEST_CASE("NaturalCubicSpline: interpolates, natural ends, C2 at the knots") {
  const NaturalCubicSpline s(kX, kY);
  for (std::size_t i = 0; i < kX.size(); ++i) CHECK(s.value(kX[i]) == doctest::Approx(kY[i]));
  CHECK(s.derivative(2, kX.front()) == doctest::Approx(0.0));
  CHECK(s.derivative(2, kX.back()) == doctest::Approx(0.0));
  const double e = 1e-9;
  for (std::size_t i = 1; i + 1 < kX.size(); ++i)
    for (int k = 1; k <= 2; ++k)
      CHECK(s.derivative(k, kX[i] - e) == doctest::Approx(s.derivative(k, kX[i] + e)).epsilon(1e-6));
  CHECK(s.derivative(4, 0.0) == 0.0);
  CHECK(s.maxDerivativeOrder() == 3);
}

TEST_CASE("NaturalCubicSpline: linear extrapolation along the end tangents") {
  const NaturalCubicSpline s(kX, kY);
  const double slope0 = s.derivative(1, kX.front()), slopeN = s.derivative(1, kX.back());
  CHECK(s.value(-3.0) == doctest::Approx(kY.front() + (-3.0 - kX.front()) * slope0));
  CHECK(s.value(5.0) == doctest::Approx(kY.back() + (5.0 - kX.back()) * slopeN));
  CHECK(s.derivative(1, -3.0) == doctest::Approx(slope0));
  CHECK(s.derivative(2, -3.0) == 0.0);
  CHECK(s.derivative(3, 5.0) == 0.0);
}

TEST_CASE("NaturalCubicSpline: reproduces a linear function") {
  std::vector<double> y;
  for (double x : kX) y.push_back(0.7 * x - 0.2);
  const NaturalCubicSpline s(kX, y);
  for (double x : {-2.0, -0.9, 0.0, 0.41, 1.9, 4.0}) {
    CHECK(s.value(x) == doctest::Approx(0.7 * x - 0.2));
    CHECK(s.derivative(1, x) == doctest::Approx(0.7));
    CHECK(s.derivative(2, x) == doctest::Approx(0.0));
  }
  const NaturalCubicSpline two({0.0, 2.0}, {1.0, 2.0});
  CHECK(two.value(1.0) == doctest::Approx(1.5));
  CHECK(two.value(-2.0) == doctest::Approx(0.0));
}

TEST_CASE("NaturalCubicSpline: derivatives match finite differences") {
  const NaturalCubicSpline s(kX, kY);
  const std::array<double, 9> points{-2.0, -0.99, -0.7, -0.4001, 0.31, 0.45, 1.0, 3.09, 4.5};
  test::checkFiniteDifferences(s, points, 3, 1e-6);
}

TEST_CASE("NaturalCubicSpline: errors") {
  CHECK_THROWS_WITH_AS(NaturalCubicSpline({0.0}, {0.0}),
                       doctest::Contains("NaturalCubicSpline: too few points; got 1, expected at least 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(NaturalCubicSpline({0.0, 1.0, 2.0}, {0.0, 1.0}),
                       doctest::Contains("NaturalCubicSpline: x and y must have the same size"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(NaturalCubicSpline({0.0, 1.0, 0.5}, {0.0, 1.0, 2.0}),
                       doctest::Contains("x must be strictly increasing; got x[2] = 0.5 after x[1] = 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(NaturalCubicSpline({0.0, NAN}, {0.0, 1.0}),
                       doctest::Contains("x must be finite"), std::invalid_argument);
  const NaturalCubicSpline s({0.0, 1.0}, {0.0, 1.0});
  CHECK_THROWS_WITH_AS(s.derivative(0, 0.5), doctest::Contains("NaturalCubicSpline: derivative order"),
                       std::invalid_argument);
}

TEST_CASE("NaturalCubicSpline: clone is an independent deep copy") {
  auto original = std::make_unique<NaturalCubicSpline>(kX, kY);
  const double expected = original->value(0.9);
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 0.9) == doctest::Approx(expected));
  CHECK(test::derivativeAt(*copy, 2, 0.9) != 0.0);
}
