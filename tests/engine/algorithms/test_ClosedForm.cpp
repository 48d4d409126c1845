// Textbook cases: the small-angle pendulum period and the double pendulum's
// closed-form equations of motion.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/integrators/FixedStepIntegrator.h"
#include "tests/models/TestModels.h"

using namespace sinew;
using namespace sinew::testing;

TEST_CASE("small-angle rod pendulum has period 2 pi sqrt(I_pivot / (m g d))") {
  const auto system = buildSystem(rodChain(1));
  State s = system->makeState();
  s.updQ()[0] = 1e-3;
  FixedStepIntegrator rk4(*system, FixedStepMethod::RungeKutta4);
  // Find successive downward zero crossings of q, interpolated linearly.
  const double h = 1e-4;
  std::vector<double> crossings;
  double previousQ = s.getQ()[0];
  while (s.getTime() < 10 && crossings.size() < 4) {
    rk4.step(s, h);
    const double q = s.getQ()[0];
    if (previousQ > 0 && q <= 0)
      crossings.push_back(s.getTime() - h * q / (q - previousQ));
    previousQ = q;
  }
  REQUIRE(crossings.size() == 4);
  const double measured = (crossings[3] - crossings[0]) / 3;
  const double I_pivot = 1.0 / 12 + 0.25;  // central inertia + m d^2
  const double expected = 2 * kPi * std::sqrt(I_pivot / (kStandardGravity * 0.5));
  CHECK(measured == doctest::Approx(expected).epsilon(1e-6));
}

namespace {

// Lagrange's equations of two uniform rods (m = 1, L = 1, I_c = 1/12) in
// relative angles: M(q) qddot + c(q, qdot) + g(q) = 0.
Eigen::Vector2d doublePendulumAccelerations(double q1, double q2, double u1, double u2) {
  const double m = 1, L = 1, I = m * L * L / 12, g = kStandardGravity;
  const double c2 = std::cos(q2), s2 = std::sin(q2);
  Eigen::Matrix2d M;
  M(0, 0) = 2 * I + m * L * L / 4 + m * (5 * L * L / 4 + L * L * c2);
  M(0, 1) = M(1, 0) = I + m * (L * L / 4 + L * L * c2 / 2);
  M(1, 1) = I + m * L * L / 4;
  const Eigen::Vector2d coriolis(-m * L * L * s2 * u1 * u2 - m * L * L / 2 * s2 * u2 * u2,
                                 m * L * L / 2 * s2 * u1 * u1);
  const Eigen::Vector2d gravity(
      m * g * (1.5 * L * std::sin(q1) + L / 2 * std::sin(q1 + q2)),
      m * g * L / 2 * std::sin(q1 + q2));
  return M.ldlt().solve(-(coriolis + gravity));
}

}  // namespace

TEST_CASE("double pendulum accelerations match its closed-form equations of motion") {
  ModelSpec spec = rodChain(2);
  for (BodySpec& b : spec.bodies)
    b.massProperties = MassProperties(1, Vec3(0, -0.5, 0), Inertia::thinRod(1, 1, Axis::Y));
  const auto system = buildSystem(spec);
  State s = system->makeState();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    randomizeState(*system, s, seed);
    s.updQ() *= 3.0;
    s.updU() *= 4.0;
    system->realize(s, Stage::Acceleration);
    const Eigen::Vector2d expected = doublePendulumAccelerations(s.getQ()[0], s.getQ()[1],
                                                                 s.getU()[0], s.getU()[1]);
    CHECK((s.getUDot() - expected).norm() <= 1e-12 * (1 + expected.norm()));
  }
}
