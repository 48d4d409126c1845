// Tests for engine/math/StepFunction.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "engine/math/StepFunction.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("StepFunction: quintic smooth step between the transition times") {
  const StepFunction f(1.0, 3.0, -2.0, 4.0);
  CHECK(f.value(0.0) == -2.0);
  CHECK(f.value(1.0) == -2.0);
  CHECK(f.value(3.0) == 4.0);
  CHECK(f.value(10.0) == 4.0);
  CHECK(f.value(2.0) == doctest::Approx(1.0));  // symmetric midpoint
  const double u = 0.25, s = 10 * u * u * u - 15 * u * u * u * u + 6 * u * u * u * u * u;
  CHECK(f.value(1.5) == doctest::Approx(-2.0 + 6.0 * s));
  // stepUp'(u) = 30u^2 (1 - u)^2, over the transition length 2.
  CHECK(f.derivative(1, 1.5) == doctest::Approx(6.0 * 30 * u * u * (1 - u) * (1 - u) / 2.0));
  CHECK(f.derivative(1, 0.5) == 0.0);
  CHECK(f.derivative(2, 3.5) == 0.0);
  CHECK(f.derivative(6, 2.0) == 0.0);
  // Zero slope and curvature at both ends of the transition.
  CHECK(std::abs(f.derivative(1, 1.0 + 1e-4)) < 1e-6);
  CHECK(std::abs(f.derivative(2, 3.0 - 1e-6)) < 1e-3);
  const std::array<double, 5> points{1.05, 1.5, 2.0, 2.7, 2.95};
  test::checkFiniteDifferences(f, points, 4, 1e-5, 1e-5);
  const std::array<double, 2> outside{0.5, 3.5};
  test::checkFiniteDifferences(f, outside, 3);
}

TEST_CASE("StepFunction: OpenSim defaults and reversed transition") {
  const StepFunction d;
  CHECK(d.transitionStartTime() == 0.99);
  CHECK(d.transitionEndTime() == 1.01);
  CHECK(d.value(0.0) == 0.0);
  CHECK(d.value(1.0) == doctest::Approx(0.5));
  CHECK(d.value(2.0) == 1.0);

  const StepFunction down(2.0, 1.0, 0.0, 1.0);  // start value for x >= 2
  CHECK(down.value(3.0) == 0.0);
  CHECK(down.value(0.0) == 1.0);
  CHECK(down.value(1.5) == doctest::Approx(0.5));
  const std::array<double, 3> points{1.2, 1.5, 1.9};
  test::checkFiniteDifferences(down, points, 3);
}

TEST_CASE("StepFunction: errors") {
  CHECK_THROWS_WITH_AS(StepFunction(1.0, 1.0, 0.0, 1.0),
                       doctest::Contains("StepFunction: the transition has zero length"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(StepFunction(0.0, 1.0, NAN, 1.0),
                       doctest::Contains("StepFunction: start_value must be finite"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(StepFunction().derivative(0, 1.0), doctest::Contains("got 0"),
                       std::invalid_argument);
}

TEST_CASE("StepFunction: clone is an independent deep copy") {
  auto original = std::make_unique<StepFunction>(0.0, 1.0, 2.0, 3.0);
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 0.5) == doctest::Approx(2.5));
}
