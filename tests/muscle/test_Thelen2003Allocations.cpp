// Thelen 2003 hot paths allocate nothing. The muscle suite has no allocation
// counter of its own, so this file compiles the engine suite's one (it replaces
// the global operator new for this executable).
#include "tests/engine/AllocationCounter.cpp"  // NOLINT(bugprone-suspicious-include)

#include <doctest/doctest.h>

#include "muscle/Thelen2003Model.h"
#include "tests/engine/AllocationCounter.h"
#include "tests/muscle/Thelen2003TestModels.h"

namespace sinew {
namespace {

TEST_CASE("Thelen2003 calc and calcEquilibrium allocate nothing") {
  for (Thelen2003Variant variant : {Thelen2003Variant::Current, Thelen2003Variant::Deprecated}) {
    const Thelen2003Model m(testing::triLong(), variant, "a muscle name longer than any SSO buffer");
    Thelen2003Result r;
    double sum = 0;
    testing::startCountingAllocations();
    for (int i = 0; i < 10; ++i) {
      const double lMT = 0.25 + 0.01 * i, vMT = 0.02 * i;
      m.calc(0.3, 0.13, lMT, vMT, r);
      sum += r.tendonForce + m.calcActivationRate(0.5, 0.3);
      sum += m.calcEquilibrium(0.1 * i, lMT, vMT).fiberLength;
      sum += m.calcForceVelocityInverse(0.5, 0.9, -0.2);
    }
    const long allocations = testing::stopCountingAllocations();
    CHECK(std::isfinite(sum));
    CHECK(allocations == 0);
  }
}

}  // namespace
}  // namespace sinew
