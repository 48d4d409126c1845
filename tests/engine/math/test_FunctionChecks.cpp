// Tests for engine/math/FunctionChecks: knot lookup and validation messages.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/math/FunctionChecks.h"

using namespace sinew;

TEST_CASE("FunctionChecks: findInterval picks the knot interval x_k <= x < x_k+1 and clamps at the ends") {
  const std::vector<double> x{0.0, 1.0, 2.0, 4.0};
  CHECK(findInterval(x, -5.0) == 0);
  CHECK(findInterval(x, 0.0) == 0);
  CHECK(findInterval(x, 0.5) == 0);
  CHECK(findInterval(x, 1.0) == 1);
  CHECK(findInterval(x, 3.9) == 2);
  CHECK(findInterval(x, 4.0) == 2);
  CHECK(findInterval(x, 50.0) == 2);
  const std::vector<double> two{1.0, 2.0};
  CHECK(findInterval(two, 0.0) == 0);
  CHECK(findInterval(two, 3.0) == 0);
}

TEST_CASE("FunctionChecks: messages say what is wrong, the value and what to do") {
  const std::vector<double> x{0.0, 1.0}, y{0.0, 1.0};
  CHECK_NOTHROW(requireKnots("Demo", x, y, 2));
  CHECK_THROWS_WITH_AS(requireKnots("Demo", x, y, 3),
                       "Demo: too few points; got 2, expected at least 3; add points",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(requireFinite("Demo", "scale", NAN),
                       "Demo: scale must be finite; got nan; check the model file",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(requireArgumentCount("Demo", 3, 1),
                       "Demo: wrong number of arguments; got 3, expected 1; pass one value per argument",
                       std::invalid_argument);
}
