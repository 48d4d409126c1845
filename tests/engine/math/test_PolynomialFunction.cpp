// Tests for engine/math/PolynomialFunction.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/PolynomialFunction.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("PolynomialFunction: coefficients highest order first") {
  const PolynomialFunction p({2.0, -3.0, 0.0, 5.0});  // 2x^3 - 3x^2 + 5
  CHECK(p.degree() == 3);
  for (double x : {-2.0, -0.5, 0.0, 1.0, 3.5}) {
    CHECK(p.value(x) == doctest::Approx(2 * x * x * x - 3 * x * x + 5));
    CHECK(p.derivative(1, x) == doctest::Approx(6 * x * x - 6 * x));
    CHECK(p.derivative(2, x) == doctest::Approx(12 * x - 6));
    CHECK(p.derivative(3, x) == doctest::Approx(12.0));
    CHECK(p.derivative(4, x) == 0.0);
  }
  const std::array<double, 4> points{-1.7, 0.2, 0.9, 2.4};
  test::checkFiniteDifferences(p, points, 3);
  CHECK(p.coefficients() == std::vector<double>{2.0, -3.0, 0.0, 5.0});

  const PolynomialFunction c({4.0});
  CHECK(c.value(10.0) == 4.0);
  CHECK(c.derivative(1, 10.0) == 0.0);
}

TEST_CASE("PolynomialFunction: errors") {
  CHECK_THROWS_WITH_AS(PolynomialFunction({}),
                       doctest::Contains("PolynomialFunction: coefficients must not be empty"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PolynomialFunction({1.0, NAN}),
                       doctest::Contains("PolynomialFunction: coefficients must be finite"),
                       std::invalid_argument);
  const PolynomialFunction p({1.0, 0.0});
  CHECK_THROWS_WITH_AS(p.derivative(-1, 0.0), doctest::Contains("got -1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(p.calcValue(std::span<const double>()), doctest::Contains("got 0, expected 1"),
                       std::invalid_argument);
}

TEST_CASE("PolynomialFunction: clone is an independent deep copy") {
  auto original = std::make_unique<PolynomialFunction>(std::vector<double>{1.0, 0.0, -1.0});
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 3.0) == doctest::Approx(8.0));
  CHECK(test::derivativeAt(*copy, 1, 3.0) == doctest::Approx(6.0));
}
