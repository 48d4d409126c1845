// Chapter-2 style models built in C++ against analytic results.
#include <doctest/doctest.h>

#include <cmath>

#include <Eigen/Dense>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using namespace sinew::model::testing;

namespace {

}  // namespace

TEST_CASE("Pendulum: small-angle period 2 pi sqrt(I_O / (m g L))") {
  const double mass = 2.0, length = 0.7, Izz = 0.05, theta0 = 0.01;
  Model m = pendulum(mass, length, Izz);
  sinew::State s = m.initSystem();
  const Coordinate& theta = m.getCoordinate("theta");
  theta.setValue(s, theta0);
  const double period = 2 * M_PI * std::sqrt((Izz + mass * length * length) / (mass * kG * length));
  // The amplitude correction (1 + theta0^2 / 16) shifts the period by 6e-6 relative.
  const sinew::State quarter = integrate(m, s, period / 4);
  CHECK(std::abs(theta.getValue(quarter)) < 2e-4 * theta0);
  const sinew::State half = integrate(m, s, period / 2);
  CHECK(theta.getValue(half) == doctest::Approx(-theta0).epsilon(1e-4));
  // The speed at the bottom is theta0 * omega.
  CHECK(std::abs(theta.getSpeedValue(quarter)) == doctest::Approx(theta0 * 2 * M_PI / period).epsilon(1e-4));
}

TEST_CASE("Double pendulum: accelerations equal the point-mass equations of motion") {
  const double m1 = 1.0, m2 = 0.5, l1 = 1.0, l2 = 0.8;
  Model m = doublePendulum(m1, m2, l1, l2);
  for (int i = 0; i < 2; ++i) m.updBody(i).setInertia(sinew::Inertia());
  sinew::State s = m.initSystem();
  const double q1 = 0.4, q2 = -0.7, u1 = 1.3, u2 = -0.6;
  m.getCoordinate("q1").setValue(s, q1);
  m.getCoordinate("q2").setValue(s, q2);
  m.getCoordinate("q1").setSpeedValue(s, u1);
  m.getCoordinate("q2").setSpeedValue(s, u2);
  // Absolute angles p1 = q1, p2 = q1 + q2 from the downward vertical:
  //   (m1+m2) l1 p1'' + m2 l2 c p2'' = -m2 l2 p2'^2 s - (m1+m2) g sin p1
  //   l1 c p1'' + l2 p2''            =  l1 p1'^2 s - g sin p2,   c, s of p1 - p2.
  const double p1 = q1, p2 = q1 + q2, w1 = u1, w2 = u1 + u2;
  const double c = std::cos(p1 - p2), sn = std::sin(p1 - p2);
  Eigen::Matrix2d A;
  A << (m1 + m2) * l1, m2 * l2 * c, l1 * c, l2;
  const Eigen::Vector2d b(-m2 * l2 * w2 * w2 * sn - (m1 + m2) * kG * std::sin(p1),
                          l1 * w1 * w1 * sn - kG * std::sin(p2));
  const Eigen::Vector2d pdd = A.partialPivLu().solve(b);
  CHECK(m.getCoordinate("q1").getAccelerationValue(s) == doctest::Approx(pdd[0]).epsilon(1e-10));
  CHECK(m.getCoordinate("q2").getAccelerationValue(s) == doctest::Approx(pdd[1] - pdd[0]).epsilon(1e-10));

  // Energy is conserved without damping.
  m.getSystem().realize(s, sinew::Stage::Velocity);
  const double e0 = m.getSystem().calcEnergy(s);
  const sinew::State later = integrate(m, s, 2.0);
  m.getSystem().realize(later, sinew::Stage::Velocity);
  CHECK(m.getSystem().calcEnergy(later) == doctest::Approx(e0).epsilon(1e-7));
}

TEST_CASE("Block on a slider hangs from a spring at its static equilibrium") {
  const double mass = 3.0, k = 500.0, rest = 0.2;
  Model m = blockOnSlider(mass);
  m.addForce(std::make_unique<PointToPointSpring>("spring", "/ground", Vec3(0, 1, 0), "/bodyset/block",
                                                  Vec3::Zero(), k, rest));
  sinew::State s = m.initSystem();
  const Coordinate& height = m.getCoordinate("height");
  const double equilibrium = 1 - rest - mass * kG / k;
  height.setValue(s, equilibrium);
  CHECK(std::abs(height.getAccelerationValue(s)) < 1e-10);
  const double h = equilibrium - 0.05;  // stretched further: a net upward pull k 0.05
  height.setValue(s, h);
  CHECK(height.getAccelerationValue(s) == doctest::Approx(k * 0.05 / mass).epsilon(1e-10));
  // The block's frame stays aligned with ground while moving along ground's Y.
  const sinew::BodyIndex b = m.getBodyIndex("block");
  m.getSystem().realize(s, sinew::Stage::Position);
  const auto& X_GB = m.getSystem().getTree().getBodyTransform(s, b);
  CHECK(X_GB.p().isApprox(Vec3(0, h, 0), 1e-12));
  CHECK(X_GB.R().matrix().isApprox(sinew::Mat33::Identity(), 1e-12));
}

TEST_CASE("SpringGeneralizedForce on a pendulum: omega^2 = (m g L + k) / I_O, damping decays") {
  const double mass = 1.5, length = 0.5, Izz = 0.02, k = 7.0;
  Model m = pendulum(mass, length, Izz);
  auto spring = std::make_unique<SpringGeneralizedForce>("theta");
  spring->setName("torsion");
  spring->setStiffness(k);
  spring->setRestLength(0.0);
  m.addForce(std::move(spring));
  sinew::State s = m.initSystem();
  const Coordinate& theta = m.getCoordinate("theta");
  theta.setValue(s, 1e-4);
  const double IO = Izz + mass * length * length;
  CHECK(theta.getAccelerationValue(s) / 1e-4 == doctest::Approx(-(mass * kG * length + k) / IO).epsilon(1e-6));
  // With viscosity the pendulum loses energy.
  Model damped = m;
  static_cast<SpringGeneralizedForce&>(damped.updForce(0)).setViscosity(0.3);
  sinew::State d = damped.initSystem();
  damped.getCoordinate("theta").setValue(d, 0.3);
  damped.getSystem().realize(d, sinew::Stage::Velocity);
  const double e0 = damped.getSystem().calcEnergy(d);
  const sinew::State end = integrate(damped, d, 1.0, 1e-8);
  damped.getSystem().realize(end, sinew::Stage::Velocity);
  CHECK(damped.getSystem().calcEnergy(end) < e0 - 1e-3);
}

TEST_CASE("Tug-of-war skeleton: free block, prescribed force and a point-on-line constraint") {
  Model m = tugOfWarSkeleton();
  const double blockMass = 20.0, finalTime = 3.0;
  auto force = std::make_unique<PrescribedForce>("prescribedForce", "/bodyset/block");
  force->setForceFunctions(std::make_unique<PiecewiseLinearFunction>(std::vector<double>{0, finalTime},
                                                                     std::vector<double>{0, -blockMass * kG * 3.0}),
                           std::make_unique<Constant>(0.0), std::make_unique<Constant>(0.0));
  force->setPointFunctions(std::make_unique<PiecewiseLinearFunction>(std::vector<double>{0, finalTime},
                                                                     std::vector<double>{0, 0.1}),
                           std::make_unique<Constant>(0.0), std::make_unique<Constant>(0.0));
  force->setForceIsGlobal(false);
  m.addForce(std::move(force));
  sinew::State s = m.initSystem();
  CHECK(m.getNumCoordinates() == 6);
  CHECK(m.getCoordinate(3).getName() == "blockToGround_xTranslation");
  // Free fall with the prescribed force along the block's x: at t = 1.5, f = -1.5 m g.
  s.setTime(1.5);
  const auto& x = m.getCoordinate("blockToGround_xTranslation");
  const auto& y = m.getCoordinate("blockToGround_yTranslation");
  CHECK(x.getAccelerationValue(s) == doctest::Approx(-1.5 * kG).epsilon(1e-12));
  CHECK(y.getAccelerationValue(s) == doctest::Approx(-kG).epsilon(1e-12));
  // The point (0.05, 0, 0) of application makes no torque about the block's center
  // for a force along x through it: angular accelerations stay zero.
  CHECK(std::abs(m.getCoordinate("blockToGround_zRotation").getAccelerationValue(s)) < 1e-12);

  // Section 2.20: a point on a line constraint, direction (1, 0, -1).
  Model constrained = m;
  constrained.addConstraint(std::make_unique<PointOnLineConstraint>(
      "lineConstraint", "/ground", Vec3(1, 0, -1), Vec3(1, 0, -1), "/bodyset/block", Vec3(0, -0.05, 0)));
  sinew::State c = constrained.initSystem();  // assembled onto the line
  const sinew::System& system = constrained.getSystem();
  system.realize(c, sinew::Stage::Position);
  const Vec3 p = system.getTree().findStationLocationInGround(c, constrained.getBodyIndex("block"), Vec3(0, -0.05, 0));
  const Vec3 fromLine = p - Vec3(1, 0, -1);
  CHECK(fromLine.cross(Vec3(1, 0, -1).normalized()).norm() < 1e-8);
  // After integrating, the point stays on the line (the integrator projects).
  sinew::State later = integrate(constrained, c, 0.5, 1e-8);
  system.realize(later, sinew::Stage::Position);
  const Vec3 p2 = system.getTree().findStationLocationInGround(later, constrained.getBodyIndex("block"), Vec3(0, -0.05, 0));
  CHECK((p2 - Vec3(1, 0, -1)).cross(Vec3(1, 0, -1).normalized()).norm() < 1e-6);
  CHECK((p2 - p).norm() > 0.1);  // it did fall along the line
}
