// Tests for engine/math/Sine.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/math/Sine.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("Sine: amplitude sin(omega x + phase) + offset") {
  const Sine f(2.0, 3.0, 0.5, -1.0);
  for (double x : {-1.0, 0.0, 0.3, 2.0}) {
    const double arg = 3.0 * x + 0.5;
    CHECK(f.value(x) == doctest::Approx(2.0 * std::sin(arg) - 1.0));
    CHECK(f.derivative(1, x) == doctest::Approx(6.0 * std::cos(arg)));
    CHECK(f.derivative(2, x) == doctest::Approx(-18.0 * std::sin(arg)));
    CHECK(f.derivative(3, x) == doctest::Approx(-54.0 * std::cos(arg)));
    CHECK(f.derivative(4, x) == doctest::Approx(162.0 * std::sin(arg)));
  }
  const std::array<double, 3> points{-0.8, 0.1, 1.3};
  test::checkFiniteDifferences(f, points, 5, 1e-4, 1e-5);

  const Sine unit;  // OpenSim defaults 1, 1, 0, 0
  CHECK(unit.value(std::numbers::pi / 2) == doctest::Approx(1.0));
}

TEST_CASE("Sine: errors") {
  CHECK_THROWS_WITH_AS(Sine(1.0, NAN), doctest::Contains("Sine: omega must be finite; got nan"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Sine(1.0, 1.0, 0.0, -INFINITY), doctest::Contains("Sine: offset must be finite"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Sine().derivative(0, 1.0), doctest::Contains("Sine: derivative order"),
                       std::invalid_argument);
}

TEST_CASE("Sine: clone is an independent deep copy") {
  auto original = std::make_unique<Sine>(2.0, 1.0, 0.0, 1.0);
  auto copy = original->clone();
  original.reset();
  CHECK(test::valueAt(*copy, std::numbers::pi / 2) == doctest::Approx(3.0));
}
