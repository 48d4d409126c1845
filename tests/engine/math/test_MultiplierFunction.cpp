// Tests for engine/math/MultiplierFunction.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/LinearCombination.h"
#include "engine/math/MultiplierFunction.h"
#include "engine/math/SimmSpline.h"
#include "tests/engine/math/FunctionTestUtils.h"

using namespace sinew;

namespace {

std::unique_ptr<Function> kneeLikeSpline() {
  return std::make_unique<SimmSpline>(std::vector<double>{-2.0, -1.2, -0.5, 0.0, 0.6},
                                      std::vector<double>{-0.003, 0.0015, 0.0041, 0.0039, 0.002});
}

}  // namespace

TEST_CASE("MultiplierFunction: scale times the nested function") {
  const SimmSpline inner({-2.0, -1.2, -0.5, 0.0, 0.6}, {-0.003, 0.0015, 0.0041, 0.0039, 0.002});
  const MultiplierFunction f(kneeLikeSpline(), 1.3);
  CHECK(f.argumentSize() == 1);
  CHECK(f.maxDerivativeOrder() == inner.maxDerivativeOrder());
  for (double x : {-3.0, -1.7, -0.2, 0.6, 1.0})
    for (int k = 1; k <= 3; ++k) {
      CHECK(test::valueAt(f, x) == doctest::Approx(1.3 * inner.value(x)));
      CHECK(test::derivativeAt(f, k, x) == doctest::Approx(1.3 * inner.derivative(k, x)));
    }
  const std::array<double, 3> points{-1.6, -0.3, 0.4};
  test::checkFiniteDifferences(f, points, 2);

  const MultiplierFunction sum(std::make_unique<LinearCombination>(std::vector<double>{1.0, 2.0}), -2.0);
  const std::array<double, 2> x{3.0, 4.0};
  const std::vector<int> c1{1};
  CHECK(sum.argumentSize() == 2);
  CHECK(sum.calcValue(x) == doctest::Approx(-22.0));
  CHECK(sum.calcDerivative(c1, x) == doctest::Approx(-4.0));
}

TEST_CASE("MultiplierFunction: errors") {
  CHECK_THROWS_WITH_AS(MultiplierFunction(nullptr, 2.0),
                       doctest::Contains("MultiplierFunction: function must not be null"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(MultiplierFunction(kneeLikeSpline(), NAN),
                       doctest::Contains("MultiplierFunction: scale must be finite"),
                       std::invalid_argument);
  const MultiplierFunction f(kneeLikeSpline(), 2.0);
  const std::array<double, 2> two{0.0, 0.0};
  CHECK_THROWS_WITH_AS(f.calcValue(two),
                       doctest::Contains("MultiplierFunction: wrong number of arguments; got 2, expected 1"),
                       std::invalid_argument);
}

TEST_CASE("MultiplierFunction: clone and copies deep-copy the nested function") {
  auto original = std::make_unique<MultiplierFunction>(kneeLikeSpline(), 0.5);
  const double expected = test::valueAt(*original, -0.7);
  std::unique_ptr<Function> copy = original->clone();
  const auto& typed = dynamic_cast<const MultiplierFunction&>(*copy);
  CHECK(&typed.function() != &original->function());
  MultiplierFunction assigned(std::make_unique<LinearCombination>(std::vector<double>{1.0}), 1.0);
  assigned = *original;
  CHECK(&assigned.function() != &original->function());
  original.reset();
  CHECK(test::valueAt(*copy, -0.7) == doctest::Approx(expected));
  CHECK(test::valueAt(assigned, -0.7) == doctest::Approx(expected));
  CHECK(typed.scale() == 0.5);
}
