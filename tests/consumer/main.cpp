// Uses an installed Sinew: headers from <prefix>/include/sinew, the static
// library from <prefix>/lib. Returns 0 when a rotation about z comes out right.
#include <cmath>
#include <cstdio>

#include "engine/spatial/Rotation.h"

int main() {
  const double angle = 0.5;
  const sinew::Rotation R = sinew::Rotation::aboutAxis(sinew::Axis::Z, angle);
  const double got = R.matrix()(0, 0);
  const double expected = std::cos(angle);
  std::printf("Rotation::aboutAxis(Z, %.2f): R(0,0) = %.17g, cos = %.17g\n", angle, got,
              expected);
  return std::abs(got - expected) <= 1e-15 ? 0 : 1;
}
