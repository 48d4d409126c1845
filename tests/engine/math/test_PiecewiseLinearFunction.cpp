// Tests for engine/math/PiecewiseLinearFunction.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/PiecewiseLinearFunction.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("PiecewiseLinearFunction: interpolation and end-slope extrapolation") {
  const PiecewiseLinearFunction f({0.0, 1.0, 3.0, 4.0}, {1.0, 3.0, 2.0, 2.0});
  CHECK(f.value(0.0) == doctest::Approx(1.0));
  CHECK(f.value(3.0) == doctest::Approx(2.0));
  CHECK(f.value(0.25) == doctest::Approx(1.5));
  CHECK(f.value(2.0) == doctest::Approx(2.5));
  CHECK(f.value(-1.0) == doctest::Approx(-1.0));  // first slope 2
  CHECK(f.value(6.0) == doctest::Approx(2.0));    // last slope 0
  CHECK(f.derivative(1, -5.0) == doctest::Approx(2.0));
  CHECK(f.derivative(1, 2.0) == doctest::Approx(-0.5));
  CHECK(f.derivative(1, 1.0) == doctest::Approx(-0.5));  // right-hand segment at a knot
  CHECK(f.derivative(1, 4.0) == doctest::Approx(0.0));
  CHECK(f.derivative(2, 2.0) == 0.0);
  const std::array<double, 6> points{-2.0, 0.3, 0.999, 1.001, 2.5, 5.0};
  test::checkFiniteDifferences(f, points, 2, 1e-6);
}

TEST_CASE("PiecewiseLinearFunction: errors") {
  CHECK_THROWS_WITH_AS(PiecewiseLinearFunction({0.0, 1.0}, {1.0}),
                       doctest::Contains("PiecewiseLinearFunction: x and y must have the same size; got 2 x values and 1 y values"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PiecewiseLinearFunction({0.0}, {1.0}),
                       doctest::Contains("too few points; got 1, expected at least 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PiecewiseLinearFunction({0.0, 2.0, 2.0}, {1.0, 2.0, 3.0}),
                       doctest::Contains("x must be strictly increasing; got x[2] = 2 after x[1] = 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PiecewiseLinearFunction({0.0, 1.0}, {1.0, NAN}),
                       doctest::Contains("y must be finite; got y[1] = nan"),
                       std::invalid_argument);
}

TEST_CASE("PiecewiseLinearFunction: clone is an independent deep copy") {
  auto original = std::make_unique<PiecewiseLinearFunction>(std::vector<double>{0.0, 1.0},
                                                            std::vector<double>{0.0, 2.0});
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 0.5) == doctest::Approx(1.0));
}
