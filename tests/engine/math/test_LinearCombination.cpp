// Tests for engine/math/LinearCombination.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/LinearCombination.h"

using namespace sinew;

namespace {

// Central difference of f along argument c.
double partialByDifference(const Function& f, std::array<double, 3> x, int c, double h) {
  auto at = [&](double delta) {
    std::array<double, 3> xs = x;
    xs[static_cast<std::size_t>(c)] += delta;
    return f.calcValue(xs);
  };
  return (at(h) - at(-h)) / (2.0 * h);
}

}  // namespace

TEST_CASE("LinearCombination: sum of a_i x_i plus offset") {
  const LinearCombination f({2.0, -0.5, 3.0}, 1.25);
  CHECK(f.argumentSize() == 3);
  const std::array<double, 3> x{1.0, 4.0, -2.0};
  CHECK(f.calcValue(x) == doctest::Approx(2.0 - 2.0 - 6.0 + 1.25));
  for (int c = 0; c < 3; ++c) {
    const std::vector<int> comp{c};
    CHECK(f.calcDerivative(comp, x) == doctest::Approx(partialByDifference(f, x, c, 1e-4)));
  }
  const std::vector<int> mixed{0, 2};
  CHECK(f.calcDerivative(mixed, x) == 0.0);
}

TEST_CASE("LinearCombination: errors") {
  CHECK_THROWS_WITH_AS(LinearCombination({}), doctest::Contains("LinearCombination: coefficients must not be empty"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(LinearCombination({1.0, NAN}),
                       doctest::Contains("coefficients must be finite; got coefficients[1] = nan"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(LinearCombination({1.0}, INFINITY), doctest::Contains("offset must be finite"),
                       std::invalid_argument);
  const LinearCombination f({1.0, 1.0});
  const std::array<double, 3> three{1.0, 2.0, 3.0};
  CHECK_THROWS_WITH_AS(f.calcValue(three),
                       doctest::Contains("LinearCombination: wrong number of arguments; got 3, expected 2"),
                       std::invalid_argument);
  const std::array<double, 2> two{1.0, 2.0};
  const std::vector<int> bad{-1};
  CHECK_THROWS_WITH_AS(f.calcDerivative(bad, two), doctest::Contains("got -1, expected 0..1"),
                       std::invalid_argument);
}

TEST_CASE("LinearCombination: clone is an independent deep copy") {
  auto original = std::make_unique<LinearCombination>(std::vector<double>{1.0, 2.0}, 0.5);
  auto copy = original->clone();
  original.reset();
  const std::array<double, 2> x{3.0, 4.0};
  CHECK(copy->calcValue(x) == doctest::Approx(11.5));
}
