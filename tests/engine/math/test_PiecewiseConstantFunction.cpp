// Tests for engine/math/PiecewiseConstantFunction.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/PiecewiseConstantFunction.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("PiecewiseConstantFunction: each knot's value holds until the next knot") {
  const PiecewiseConstantFunction f({0.0, 1.0, 2.5}, {5.0, -1.0, 7.0});
  CHECK(f.value(-3.0) == 5.0);
  CHECK(f.value(0.0) == 5.0);
  CHECK(f.value(0.5) == 5.0);
  CHECK(f.value(0.999) == 5.0);
  CHECK(f.value(1.0) == -1.0);
  CHECK(f.value(2.0) == -1.0);
  CHECK(f.value(2.5) == 7.0);
  CHECK(f.value(9.0) == 7.0);
  CHECK(f.derivative(1, 0.5) == 0.0);
  CHECK(f.derivative(3, 2.0) == 0.0);

  const PiecewiseConstantFunction single({1.0}, {3.0});
  CHECK(single.value(-10.0) == 3.0);
  CHECK(single.value(10.0) == 3.0);
}

TEST_CASE("PiecewiseConstantFunction: errors") {
  CHECK_THROWS_WITH_AS(PiecewiseConstantFunction({}, {}),
                       doctest::Contains("PiecewiseConstantFunction: too few points; got 0, expected at least 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PiecewiseConstantFunction({0.0, 1.0}, {1.0, 2.0, 3.0}),
                       doctest::Contains("got 2 x values and 3 y values"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(PiecewiseConstantFunction({1.0, 0.0}, {1.0, 2.0}),
                       doctest::Contains("x must be strictly increasing; got x[1] = 0 after x[0] = 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(PiecewiseConstantFunction({INFINITY}, {1.0}),
                       doctest::Contains("x must be finite"), std::invalid_argument);
  const PiecewiseConstantFunction f({0.0}, {1.0});
  CHECK_THROWS_WITH_AS(f.derivative(0, 0.0), doctest::Contains("derivative order must be at least 1"),
                       std::invalid_argument);
}

TEST_CASE("PiecewiseConstantFunction: clone is an independent deep copy") {
  auto original = std::make_unique<PiecewiseConstantFunction>(std::vector<double>{0.0, 1.0},
                                                              std::vector<double>{4.0, 6.0});
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 0.5) == 4.0);
  CHECK(test::valueAt(*copy, 1.5) == 6.0);
}
