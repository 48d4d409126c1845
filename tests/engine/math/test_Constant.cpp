// Tests for engine/math/Constant.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/math/Constant.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

TEST_CASE("Constant: value for any argument count, all derivatives zero") {
  const Constant one(2.5);
  CHECK(one.argumentSize() == 1);
  CHECK(test::valueAt(one, -7.0) == 2.5);
  CHECK(test::derivativeAt(one, 1, 3.0) == 0.0);
  CHECK(test::derivativeAt(one, 4, 3.0) == 0.0);

  const Constant none(-1.0, 0);
  CHECK(none.calcValue(std::span<const double>()) == -1.0);

  const Constant three(4.0, 3);
  const std::array<double, 3> x{1.0, -2.0, 3.0};
  CHECK(three.argumentSize() == 3);
  CHECK(three.calcValue(x) == 4.0);
  const std::vector<int> mixed{2, 0};
  CHECK(three.calcDerivative(mixed, x) == 0.0);
  CHECK(three.maxDerivativeOrder() >= 2);
}

TEST_CASE("Constant: errors name the class and the bad value") {
  CHECK_THROWS_WITH_AS(Constant(std::nan("")), doctest::Contains("Constant: value must be finite"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Constant(1.0, -1), doctest::Contains("argumentSize must be >= 0; got -1"),
                       std::invalid_argument);
  const Constant c(1.0, 2);
  const std::array<double, 1> one{0.0};
  CHECK_THROWS_WITH_AS(c.calcValue(one), doctest::Contains("got 1, expected 2"),
                       std::invalid_argument);
  const std::array<double, 2> two{0.0, 0.0};
  const std::vector<int> bad{2};
  CHECK_THROWS_WITH_AS(c.calcDerivative(bad, two),
                       doctest::Contains("Constant: derivative component out of range; got 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(c.calcDerivative(std::span<const int>(), two),
                       doctest::Contains("derivative order must be at least 1; got 0"),
                       std::invalid_argument);
}

TEST_CASE("Constant: clone is an independent deep copy") {
  auto original = std::make_unique<Constant>(3.0, 2);
  std::unique_ptr<Function> copy = original->clone();
  CHECK(copy.get() != original.get());
  original.reset();
  const std::array<double, 2> x{5.0, 6.0};
  CHECK(copy->calcValue(x) == 3.0);
  CHECK(copy->argumentSize() == 2);
}
