// Tests for engine/math/LinearFunction.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/LinearFunction.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("LinearFunction: slope x + intercept and its derivatives") {
  const LinearFunction f(-1.5, 0.25);
  CHECK(test::valueAt(f, 2.0) == doctest::Approx(-2.75));
  CHECK(f.value(-4.0) == doctest::Approx(6.25));
  CHECK(test::derivativeAt(f, 1, 10.0) == -1.5);
  CHECK(test::derivativeAt(f, 2, 10.0) == 0.0);
  CHECK(test::derivativeAt(f, 7, 10.0) == 0.0);
  const std::array<double, 4> points{-3.0, 0.0, 0.1, 8.0};
  test::checkFiniteDifferences(f, points, 2);

  const LinearFunction identity;  // OpenSim's default coefficients 1 0
  CHECK(identity.value(0.7) == doctest::Approx(0.7));
}

TEST_CASE("LinearFunction: from OpenSim coefficients") {
  const std::vector<double> c{2.0, -1.0};
  const LinearFunction f(c);
  CHECK(f.slope() == 2.0);
  CHECK(f.intercept() == -1.0);
  CHECK(f.value(3.0) == doctest::Approx(5.0));
}

TEST_CASE("LinearFunction: errors") {
  const std::vector<double> three{1.0, 2.0, 3.0};
  CHECK_THROWS_WITH_AS(LinearFunction{std::span<const double>(three)},
                       doctest::Contains("LinearFunction: coefficients must be slope and intercept; got 3"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(LinearFunction(INFINITY, 0.0),
                       doctest::Contains("LinearFunction: slope must be finite"),
                       std::invalid_argument);
  const LinearFunction f(1.0, 0.0);
  const std::array<double, 2> two{1.0, 2.0};
  CHECK_THROWS_WITH_AS(f.calcValue(two),
                       doctest::Contains("LinearFunction: wrong number of arguments; got 2, expected 1"),
                       std::invalid_argument);
  const std::array<double, 1> one{1.0};
  const std::vector<int> component1{1};
  CHECK_THROWS_WITH_AS(f.calcDerivative(component1, one),
                       doctest::Contains("LinearFunction: derivative component out of range; got 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(f.derivative(0, 1.0),
                       doctest::Contains("LinearFunction: derivative order must be at least 1; got 0"),
                       std::invalid_argument);
}

TEST_CASE("LinearFunction: clone is an independent deep copy") {
  auto original = std::make_unique<LinearFunction>(3.0, 1.0);
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, 2.0) == doctest::Approx(7.0));
  CHECK(std::string(copy->typeName()) == "LinearFunction");
}
