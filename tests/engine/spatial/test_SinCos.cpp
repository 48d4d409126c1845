// sinCos against std::sin and std::cos: within one unit in the last place over
// the angles a mobilizer meets, at the quadrant boundaries, and beyond its
// reduction range (where it hands over to the library).
#include <doctest/doctest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

#include "engine/spatial/SinCos.h"

using namespace sinew;

namespace {

double errorInEpsilons(double angle) {
  const SinCos sc = sinCos(angle);
  return std::max(std::abs(sc.sin - std::sin(angle)), std::abs(sc.cos - std::cos(angle))) /
         DBL_EPSILON;
}

}  // namespace

TEST_CASE("sinCos agrees with std::sin and std::cos to 1 ulp of 1 from 1e-8 to 1e5 rad") {
  std::mt19937 rng(11);
  for (const double scale : {1e-8, 1e-3, 1.0, 3.2, 10.0, 100.0, 1e4, 1e5}) {
    CAPTURE(scale);
    std::uniform_real_distribution<double> angle(-scale, scale);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) worst = std::max(worst, errorInEpsilons(angle(rng)));
    CHECK(worst <= 1.0);
  }
}

TEST_CASE("sinCos is exact enough at multiples of pi/2 and hands large angles to the library") {
  for (int k = -64; k <= 64; ++k) {
    CAPTURE(k);
    CHECK(errorInEpsilons(k * 1.5707963267948966) <= 1.0);
  }
  for (const double big : {1e5 + 0.5, -3e7, 1e300}) {
    const SinCos sc = sinCos(big);
    CHECK(sc.sin == std::sin(big));
    CHECK(sc.cos == std::cos(big));
  }
  const SinCos nan = sinCos(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::isnan(nan.sin));
  CHECK(std::isnan(nan.cos));
}
