#pragma once
// Constrained test models: the four-bar linkage, a random tree carrying one
// constraint of every kind, the rolling wheel, and dense reference solutions
// (KKT system, pseudo-inverse) for the O(n) machinery to be checked against.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "engine/constraints/AllConstraints.h"
#include "engine/math/LinearCombination.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/Sine.h"
#include "tests/models/RandomTree.h"

namespace sinew::testing {

/// A uniform rod of length L and mass m along +x of its body frame.
inline MassProperties rodAlongX(double mass, double length) {
  return MassProperties(mass, Vec3(length / 2, 0, 0),
                        Inertia(1e-4 * mass, mass * length * length / 12,
                                mass * length * length / 12));
}

/// A planar four-bar: ground pivots O1 = 0 and O2 = (ground, 0, 0), crank,
/// coupler and rocker pinned in a chain (Pin about z), the rocker's tip held at
/// O2 by the Ball constraint "loop". `tilt` turns the whole mechanism (so the
/// Ball's out-of-plane row is only numerically redundant). Gravity -y.
struct FourBar {
  static constexpr double kGround = 2.0, kCrank = 1.0, kCoupler = 2.2, kRocker = 1.8;
  std::unique_ptr<System> system;
  BodyIndex crank, coupler, rocker;
  const BallConstraint* loop = nullptr;

  /// Joint angles closing the loop for crank angle `theta` (elbow up).
  static Vec3 closedAngles(double theta) {
    const Vec3 B(kCrank * std::cos(theta), kCrank * std::sin(theta), 0), D(kGround, 0, 0);
    const Vec3 BD = D - B;
    const double d = BD.norm();
    const double a = (kCoupler * kCoupler - kRocker * kRocker + d * d) / (2 * d);
    const double h = std::sqrt(kCoupler * kCoupler - a * a);
    const Vec3 e = BD / d, perp(-e.y(), e.x(), 0);
    const Vec3 C = B + a * e + h * perp;
    const double abs2 = std::atan2(C.y() - B.y(), C.x() - B.x());
    const double abs3 = std::atan2(D.y() - C.y(), D.x() - C.x());
    return Vec3(theta, abs2 - theta, abs3 - abs2);
  }
};

inline FourBar makeFourBar(const Rotation& tilt = Rotation(), bool withGravity = true) {
  FourBar m;
  m.system = std::make_unique<System>();
  MultibodyTree& tree = m.system->updTree();
  m.crank = tree.addBody("crank", kGround, Transform(tilt, Vec3::Zero()), PinMobilizer{},
                         Transform(), rodAlongX(1.0, FourBar::kCrank));
  m.coupler = tree.addBody("coupler", m.crank, Transform(Vec3(FourBar::kCrank, 0, 0)),
                           PinMobilizer{}, Transform(), rodAlongX(1.5, FourBar::kCoupler));
  m.rocker = tree.addBody("rocker", m.coupler, Transform(Vec3(FourBar::kCoupler, 0, 0)),
                          PinMobilizer{}, Transform(), rodAlongX(1.2, FourBar::kRocker));
  m.loop = &m.system->addConstraint<BallConstraint>(
      "loop", m.rocker, Vec3(FourBar::kRocker, 0, 0), kGround, tilt * Vec3(FourBar::kGround, 0, 0));
  if (withGravity) m.system->addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  m.system->buildSystem();
  return m;
}

/// Sets the four-bar's q on the loop for crank angle theta, u = 0.
inline void setClosed(State& s, double theta) {
  const Vec3 q = FourBar::closedAngles(theta);
  for (int i = 0; i < 3; ++i) s.updQ()[i] = q[i];
  s.updU().setZero();
}

/// First body of the tree whose coordinate 0 is not a quaternion component,
/// at or after `from` (the random trees hold every kind).
inline BodyIndex bodyWithPlainCoordinate(const MultibodyTree& tree, int from) {
  for (int k = 0; k < tree.getNumBodies() - 1; ++k) {
    const int b = 1 + (from - 1 + k) % (tree.getNumBodies() - 1);
    const Body& body = tree.getBody(BodyIndex(b));
    if (body.nq > 0 && body.nq == body.nu) return BodyIndex(b);
  }
  return BodyIndex(-1);
}

/// A random tree (every mobilizer kind) with one constraint of every kind
/// with equations (holonomic, rheonomic and nonholonomic), between random
/// bodies and stations. Not assembled: for acceleration-level identities.
/// `rheonomic` = false leaves out PrescribedMotion and ConstantSpeed.
inline std::unique_ptr<System> randomConstrainedSystem(unsigned seed, int nBodies = 14,
                                                       bool rheonomic = true) {
  const ModelSpec spec = randomTree(seed, nBodies);
  auto system = std::make_unique<System>();
  MultibodyTree& tree = system->updTree();
  for (const BodySpec& b : spec.bodies)
    tree.addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM, b.massProperties);
  system->addForce<Gravity>(spec.gravity);
  std::mt19937 rng(seed * 7 + 1);
  const int n = tree.getNumBodies();
  auto body = [&] { return BodyIndex(std::uniform_int_distribution<int>(1, n - 1)(rng)); };
  auto other = [&](BodyIndex a) {
    BodyIndex b = body();
    while (b == a) b = BodyIndex(std::uniform_int_distribution<int>(0, n - 1)(rng));
    return b;
  };
  auto station = [&] { return randomVec3(rng, 0.5); };
  BodyIndex a = body();
  system->addConstraint<BallConstraint>("ball", a, station(), other(a), station());
  a = body();
  system->addConstraint<RodConstraint>("rod", a, station(), other(a), station(), 1.3);
  a = body();
  system->addConstraint<PointInPlaneConstraint>("plane", a, randomVec3(rng, 1.0), 0.2, other(a),
                                                station());
  a = body();
  system->addConstraint<PointOnLineConstraint>("line", a, randomVec3(rng, 1.0), station(),
                                               other(a), station());
  a = body();
  system->addConstraint<WeldConstraint>("weld", a, Transform(randomRotation(rng), station()),
                                        other(a), Transform(randomRotation(rng), station()));
  a = body();
  const BodyIndex b0 = other(a);
  system->addConstraint<NoSlip1DConstraint>("noslip", a, station(), randomVec3(rng, 1.0), b0,
                                            other(b0));
  const BodyIndex c1 = bodyWithPlainCoordinate(tree, 3);
  const BodyIndex c2 = bodyWithPlainCoordinate(tree, c1 + 1);
  const BodyIndex c3 = bodyWithPlainCoordinate(tree, c2 + 1);
  system->addConstraint<CoordinateCouplerConstraint>(
      "coupler", std::make_shared<PolynomialFunction>(std::vector<double>{0.3, -0.2, 0.7, 0.1}),
      std::vector<CoordinateId>{{c1, 0}}, CoordinateId{c2, 0});
  system->addConstraint<CoordinateLock>("lock", c3, 0, 0.25, true);
  if (rheonomic) {
    const BodyIndex c4 = bodyWithPlainCoordinate(tree, c3 + 1);
    system->addConstraint<PrescribedMotionConstraint>(
        "prescribed", std::make_shared<Sine>(0.4, 1.7, 0.3, 0.1), c4, 0);
    system->addConstraint<ConstantSpeedConstraint>("speed", bodyWithPlainCoordinate(tree, c4 + 1),
                                                   0, 0.6);
  }
  system->buildSystem();
  return system;
}

/// G by differences of the velocity errors (verr is affine in u): independent
/// of the constraints' force (G^T lambda) code.
inline Matrix jacobianFromVelocityErrors(const System& system, const State& s) {
  State t = s;
  const int nu = t.nu();
  t.updU().setZero();
  system.realize(t, Stage::Velocity);
  Vector v0, v;
  system.getConstraints().calcVelocityErrors(t, v0);
  Matrix G(v0.size(), nu);
  for (int k = 0; k < nu; ++k) {
    t.updU().setZero();
    t.updU()[k] = 1;
    system.realize(t, Stage::Velocity);
    system.getConstraints().calcVelocityErrors(t, v);
    G.col(k) = v - v0;
  }
  return G;
}

/// Dense KKT solution [M G^T; G 0] [udot; lambda] = [f - c; b] for the state's
/// applied forces; G from velocity differences, b = -aerr(udot = 0). Rows of G
/// listed in `dropRows` are left out (redundant equations).
inline void solveKkt(const System& system, const State& s, Vector& udot, Vector& lambda,
                     const std::vector<int>& dropRows = {}) {
  const MultibodyTree& tree = system.getTree();
  system.realize(s, Stage::Dynamics);
  const int nu = s.nu();
  Matrix M;
  tree.calcM(s, M);
  const Matrix Gfull = jacobianFromVelocityErrors(system, s);
  Vector bfull;
  system.getConstraints().calcAccelerationBias(s, bfull);
  std::vector<int> rows;
  for (int r = 0; r < Gfull.rows(); ++r)
    if (std::find(dropRows.begin(), dropRows.end(), r) == dropRows.end()) rows.push_back(r);
  const int m = static_cast<int>(rows.size());
  Matrix G(m, nu);
  Vector b(m);
  for (int r = 0; r < m; ++r) {
    G.row(r) = Gfull.row(rows[r]);
    b[r] = bfull[rows[r]];
  }
  const AppliedForcesCache& applied = system.getAppliedForces(s);
  Vector residual0;
  tree.calcResidualForce(s, Vector::Zero(nu), applied.mobilityForces, applied.bodyForces_G,
                         residual0);
  Matrix K = Matrix::Zero(nu + m, nu + m);
  K.topLeftCorner(nu, nu) = M;
  K.topRightCorner(nu, m) = G.transpose();
  K.bottomLeftCorner(m, nu) = G;
  Vector rhs(nu + m);
  rhs << -residual0, b;
  const Vector x = K.fullPivLu().solve(rhs);
  udot = x.head(nu);
  lambda = Vector::Zero(Gfull.rows());
  for (int r = 0; r < m; ++r) lambda[rows[r]] = x[nu + r];
}

/// The rolling wheel: an axle body sliding down an incline (Slider along the
/// incline, angle `slope` below horizontal), a wheel pinned to it (Pin about
/// z), and NoSlip1D at the contact point one radius below the axle.
struct RollingWheel {
  static constexpr double kRadius = 0.3, kWheelMass = 2.0, kAxleMass = 0.5;
  std::unique_ptr<System> system;
  BodyIndex axle, wheel;
  double slope = 0;
  /// Wheel inertia about its axle (a uniform disk).
  static double wheelInertia() { return 0.5 * kWheelMass * kRadius * kRadius; }
  /// Downhill acceleration of the axle when rolling without slip.
  double expectedAcceleration() const {
    const double m = kWheelMass + kAxleMass;
    return m * kStandardGravity * std::sin(slope) /
           (m + wheelInertia() / (kRadius * kRadius));
  }
};

inline RollingWheel makeRollingWheel(double slope) {
  RollingWheel w;
  w.slope = slope;
  w.system = std::make_unique<System>();
  MultibodyTree& tree = w.system->updTree();
  const Rotation incline = Rotation::aboutAxis(Axis::Z, -slope);
  w.axle = tree.addBody("axle", kGround,
                        Transform(incline, incline * Vec3(0, RollingWheel::kRadius, 0)),
                        SliderMobilizer{}, Transform(),
                        MassProperties(RollingWheel::kAxleMass, Vec3::Zero(),
                                       Inertia(0.01, 0.01, 0.01)));
  const double I = RollingWheel::wheelInertia();
  w.wheel = tree.addBody("wheel", w.axle, Transform(), PinMobilizer{}, Transform(),
                         MassProperties(RollingWheel::kWheelMass, Vec3::Zero(),
                                        Inertia(I / 2, I / 2, I)));
  w.system->addConstraint<NoSlip1DConstraint>("rolling", w.axle,
                                              Vec3(0, -RollingWheel::kRadius, 0),
                                              Vec3(1, 0, 0), kGround, w.wheel);
  w.system->addForce<Gravity>(Vec3(0, -kStandardGravity, 0));
  w.system->buildSystem();
  return w;
}

/// qddot = N udot + Ndot u for every body (the mobilizers' own formulas).
inline Vector calcQDotDot(const MultibodyTree& tree, const State& s, const Vector& udot) {
  Vector qdd(s.nq());
  for (int b = 0; b < tree.getNumBodies(); ++b) {
    const Body& body = tree.getBody(BodyIndex(b));
    std::visit([&](const auto& m) {
      m.calcQDotDot(s.getQ().data() + body.qStart, s.getU().data() + body.uStart,
                    udot.data() + body.uStart, qdd.data() + body.qStart);
    }, body.mobilizer);
  }
  return qdd;
}

}  // namespace sinew::testing
