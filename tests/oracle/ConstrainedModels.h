#pragma once
// Constrained models described once for both engines: a ModelSpec plus a
// ConstraintList that adds each constraint to a Sinew System and describes it
// as a plain PeerConstraint for Simbody (tests/oracle/simbody/
// SimbodyConstrainedPeer.h). Sinew side (C++20); shared by the constrained
// oracle tests and by bench/bench_integrators.cpp. Nothing here links Simbody.
//
// The integration models (ConstrainedModel: spec, constraints and an assembled
// initial state):
//   fourBar()         planar four-bar closed by a Ball (one redundant row)
//   blockOnLine()     a free block whose corner slides on a horizontal line
//   weldedPendulum()  a free body welded to the tip of a pendulum
//   coupledPendulums() two pendulums with q2 = f(q1) (CoordinateCoupler)
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/constraints/AllConstraints.h"
#include "engine/math/PolynomialFunction.h"
#include "tests/models/TestModels.h"
#include "tests/oracle/SimbodyModels.h"
#include "tests/oracle/simbody/SimbodyConstrainedPeer.h"

namespace sinew::testing {

/// Adds each constraint to both sides; named "c0", "c1", ... in order.
class ConstraintList {
 public:
  using PeerConstraint = oracle::PeerConstraint;
  using Kind = oracle::PeerConstraintKind;

  void ball(int a, const Vec3& pa, int b, const Vec3& pb) {
    PeerConstraint c = twoBody(Kind::Ball, a, pa, b, pb);
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<BallConstraint>(n, BodyIndex(a), pa, BodyIndex(b), pb);
    });
  }
  void rod(int a, const Vec3& pa, int b, const Vec3& pb, double length) {
    PeerConstraint c = twoBody(Kind::Rod, a, pa, b, pb);
    c.value = length;
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<RodConstraint>(n, BodyIndex(a), pa, BodyIndex(b), pb, length);
    });
  }
  void plane(int a, const Vec3& normal, double height, int b, const Vec3& pb) {
    PeerConstraint c = twoBody(Kind::PointInPlane, a, Vec3::Zero(), b, pb);
    c.direction = normal.normalized();
    c.value = height;
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<PointInPlaneConstraint>(n, BodyIndex(a), normal, height, BodyIndex(b), pb);
    });
  }
  void line(int a, const Vec3& direction, const Vec3& point, int b, const Vec3& pb) {
    PeerConstraint c = twoBody(Kind::PointOnLine, a, point, b, pb);
    c.direction = direction.normalized();
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<PointOnLineConstraint>(n, BodyIndex(a), direction, point, BodyIndex(b), pb);
    });
  }
  void weld(int a, const Transform& X_AF, int b, const Transform& X_BM) {
    PeerConstraint c = twoBody(Kind::Weld, a, Vec3::Zero(), b, Vec3::Zero());
    c.frame1 = toPeerFrame(X_AF);
    c.frame2 = toPeerFrame(X_BM);
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<WeldConstraint>(n, BodyIndex(a), X_AF, BodyIndex(b), X_BM);
    });
  }
  void noSlip(int caseBody, const Vec3& p, const Vec3& d, int b0, int b1) {
    PeerConstraint c = twoBody(Kind::NoSlip1D, caseBody, p, b0, Vec3::Zero());
    c.body3 = b1;
    c.direction = d.normalized();
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<NoSlip1DConstraint>(n, BodyIndex(caseBody), p, d, BodyIndex(b0),
                                          BodyIndex(b1));
    });
  }
  void speed(int body, int whichU, double value) {
    PeerConstraint c;
    c.kind = Kind::ConstantSpeed;
    c.body1 = body;
    c.which = whichU;
    c.value = value;
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<ConstantSpeedConstraint>(n, BodyIndex(body), whichU, value);
    });
  }
  /// q(dependentBody, 0) = f(q(independentBody, 0)).
  void coupler(std::shared_ptr<const Function> f, int independentBody, int dependentBody) {
    PeerConstraint c;
    c.kind = Kind::CoordinateCoupler;
    c.coordinateBodies = {independentBody, dependentBody};
    c.coordinateQs = {0, 0};
    c.function = std::make_shared<SinewPeerFunction>(f);
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<CoordinateCouplerConstraint>(
          n, f, std::vector<CoordinateId>{{BodyIndex(independentBody), 0}},
          CoordinateId{BodyIndex(dependentBody), 0});
    });
  }
  void prescribed(std::shared_ptr<const Function> f, int body) {
    PeerConstraint c;
    c.kind = Kind::PrescribedMotion;
    c.body1 = body;
    c.which = 0;
    c.function = std::make_shared<SinewPeerFunction>(f);
    add(c, [=](System& s, const std::string& n) {
      s.addConstraint<PrescribedMotionConstraint>(n, f, BodyIndex(body), 0);
    });
  }

  /// The spec's bodies and gravity with these constraints, built.
  std::unique_ptr<System> buildSinew(const ModelSpec& spec) const {
    auto system = std::make_unique<System>();
    for (const BodySpec& b : spec.bodies)
      system->updTree().addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM,
                                b.massProperties);
    if (spec.gravity.norm() > 0) system->addForce<Gravity>(spec.gravity);
    for (size_t i = 0; i < adders_.size(); ++i) {
      std::string name = std::to_string(i);
      name.insert(name.begin(), 'c');  // (not "c" + ...: GCC 12's false -Wrestrict)
      adders_[i](*system, name);
    }
    system->buildSystem();
    return system;
  }
  const std::vector<PeerConstraint>& peers() const { return peers_; }

 private:
  using Adder = std::function<void(System&, const std::string&)>;
  void add(const PeerConstraint& c, Adder adder) {
    peers_.push_back(c);
    adders_.push_back(std::move(adder));
  }
  static PeerConstraint twoBody(Kind kind, int a, const Vec3& pa, int b, const Vec3& pb) {
    PeerConstraint c;
    c.kind = kind;
    c.body1 = a;
    c.body2 = b;
    c.point1 = pa;
    c.point2 = pb;
    return c;
  }
  std::vector<PeerConstraint> peers_;
  std::vector<Adder> adders_;
};

/// A constrained model with an assembled initial state (q on the position
/// constraints to 1e-12, u on the velocity constraints), built for Sinew.
struct ConstrainedModel {
  ModelSpec spec;
  ConstraintList constraints;
  std::unique_ptr<System> system;
  Vector q0, u0;

  /// Builds the system and assembles (qGuess, uGuess) onto the constraints.
  void assemble(const Vector& qGuess, const Vector& uGuess) {
    system = constraints.buildSinew(spec);
    State s = system->makeState();
    s.updQ() = qGuess;
    s.updU() = uGuess;
    system->assemble(s, 1e-12);
    q0 = s.getQ();
    u0 = s.getU();
  }
  State makeInitialState() const {
    State s = system->makeState();
    s.updQ() = q0;
    s.updU() = u0;
    return s;
  }
  oracle::PeerModel peerModel() const { return toPeerModel(spec, *system); }
};

/// A uniform slender rod of length L and mass m along +x from Bo.
inline MassProperties rodAlongX(double mass, double length) {
  const double I = mass * length * length / 12;
  return MassProperties(mass, Vec3(length / 2, 0, 0), Inertia(1e-4 * mass, I, I));
}

/// The four-bar of Integrate/fourbar_* and the oracle trajectory tests. Planar,
/// in the xy plane of ground, gravity -9.80665 y:
///   ground pivots A = (0, 0, 0) and D = (2, 0, 0)   (ground link 2.0 m)
///   crank   AB: 1.0 m, 1.0 kg  (Pin at A about z)
///   coupler BC: 2.2 m, 1.3 kg  (Pin at B)
///   rocker  CD: 1.8 m, 1.6 kg  (Pin at C); its tip joined to D by a Ball
/// Uniform slender rods (rodAlongX). Grashof crank-rocker (1 + 2.2 < 2 + 1.8):
/// the crank turns fully and |BD| stays in [1, 3], away from the singular 0.4
/// and 4.0, so the loop never loses rank. The Ball's out-of-plane row is
/// redundant throughout (3 equations of rank 2). Initial state: crank at 1 rad,
/// the upper assembly branch (guess (1, -0.6, -2.3) assembled to 1e-12),
/// crank speed 2 rad/s projected onto the velocity constraints.
inline ConstrainedModel fourBar() {
  ConstrainedModel m;
  m.spec.name = "fourbar";
  const double lengths[3] = {1.0, 2.2, 1.8};
  const double masses[3] = {1.0, 1.3, 1.6};
  const char* names[3] = {"crank", "coupler", "rocker"};
  for (int i = 0; i < 3; ++i) {
    BodySpec b;
    b.name = names[i];
    b.parent = i;
    b.mobilizer = PinMobilizer{};
    b.X_PF = i == 0 ? Transform() : Transform(Vec3(lengths[i - 1], 0, 0));
    b.massProperties = rodAlongX(masses[i], lengths[i]);
    m.spec.bodies.push_back(b);
  }
  m.constraints.ball(3, Vec3(lengths[2], 0, 0), 0, Vec3(2.0, 0, 0));
  m.assemble((Vector(3) << 1.0, -0.6, -2.3).finished(), (Vector(3) << 2.0, 0, 0).finished());
  return m;
}

/// A 0.4 x 0.2 x 0.1 m, 2 kg box on a Free mobilizer (quaternion) whose corner
/// (0.2, 0.1, 0.05) slides on the ground's x axis: 4 dof (slide, 3 rotations),
/// a cart-pendulum in 3D. Starts hanging tilted, spinning, sliding at 0.5 m/s.
inline ConstrainedModel blockOnLine() {
  ConstrainedModel m;
  m.spec.name = "blockOnLine";
  const Vec3 corner(0.2, 0.1, 0.05);
  BodySpec b;
  b.name = "block";
  b.parent = 0;
  b.mobilizer = FreeMobilizer{};
  b.massProperties = boxBody(2.0, Vec3(0.2, 0.1, 0.05), Vec3::Zero());
  m.spec.bodies.push_back(b);
  m.constraints.line(0, Vec3::UnitX(), Vec3::Zero(), 1, corner);
  const Rotation R = Rotation::aboutDirection(Vec3(1, 2, 0.5), 0.3);
  const Quaternion q = R.toQuaternion();
  const Vec3 p = -(R.matrix() * corner);
  Vector q0(7), u0(6);
  q0 << q, p;
  u0 << 0.4, -1.0, 2.5, 0.5, 0, 0;
  m.assemble(q0, u0);
  return m;
}

/// A pendulum (Pin, 1.2 m, 1 kg) with a free 0.5 kg body welded at its tip,
/// offset and rotated: one dof in all, 6 Weld equations on a Free mobilizer.
inline ConstrainedModel weldedPendulum() {
  ConstrainedModel m;
  m.spec.name = "weldedPendulum";
  BodySpec arm;
  arm.name = "arm";
  arm.parent = 0;
  arm.mobilizer = PinMobilizer{};
  arm.massProperties = rodAlongX(1.0, 1.2);
  BodySpec load;
  load.name = "load";
  load.parent = 0;
  load.mobilizer = FreeMobilizer{};
  load.massProperties = boxBody(0.5, Vec3(0.1, 0.15, 0.05), Vec3(0.02, 0, 0));
  m.spec.bodies = {arm, load};
  const Transform X_AF(Rotation::aboutAxis(Axis::Z, 0.4), Vec3(1.2, 0, 0));
  const Transform X_BM(Rotation::aboutAxis(Axis::X, 0.2), Vec3(0.05, -0.1, 0));
  m.constraints.weld(1, X_AF, 2, X_BM);
  // Guess: the load near its welded pose for arm angle 0.3.
  const Transform X_GB = Transform(Rotation::aboutAxis(Axis::Z, 0.3), Vec3::Zero()) * X_AF *
                         X_BM.inverse();
  Vector q0(8), u0(7);
  q0 << 0.3, X_GB.R().toQuaternion(), X_GB.p();
  u0 << 1.5, 0, 0, 0, 0, 0, 0;
  m.assemble(q0, u0);
  return m;
}

/// Two pendulums (Pin, 1 m rods of 1 kg and 0.7 kg) hanging from ground 1.5 m
/// apart, coupled by q2 = 0.3 q1^3 - 0.2 q1^2 + 0.8 q1 + 0.1 (CoordinateCoupler).
inline ConstrainedModel coupledPendulums() {
  ConstrainedModel m;
  m.spec.name = "coupledPendulums";
  for (int i = 0; i < 2; ++i) {
    BodySpec b;
    b.name = i == 0 ? "left" : "right";
    b.parent = 0;
    b.mobilizer = PinMobilizer{};
    b.X_PF = Transform(Rotation::aboutAxis(Axis::Z, -kPi / 2), Vec3(1.5 * i, 0, 0));
    b.massProperties = rodAlongX(i == 0 ? 1.0 : 0.7, 1.0);
    m.spec.bodies.push_back(b);
  }
  m.constraints.coupler(std::make_shared<PolynomialFunction>(std::vector<double>{0.3, -0.2, 0.8, 0.1}),
                        1, 2);
  m.assemble((Vector(2) << 0.6, 0.5).finished(), (Vector(2) << 0.8, 0.0).finished());
  return m;
}

}  // namespace sinew::testing
