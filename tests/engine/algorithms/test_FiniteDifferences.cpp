// Body velocities are the time derivatives of body poses, and body
// accelerations those of body velocities, along a trajectory with constant
// udot, for trees that use every mobilizer kind.
#include <doctest/doctest.h>

#include "tests/models/RandomTree.h"

using namespace sinew;
using namespace sinew::testing;

namespace {

// q(t) for u(t) = u0 + t udot, integrated from 0 with small RK4 steps.
Vector integrateQ(const System& system, const State& start, const Vector& udot, double t) {
  const MultibodyTree& tree = system.getTree();
  State s = start;
  const int steps = 40;
  const double h = t / steps;
  Vector q = start.getQ(), k1(q.size()), k2(q.size()), k3(q.size()), k4(q.size());
  auto rate = [&](const Vector& qq, double time, Vector& out) {
    s.updQ() = qq;
    tree.calcQDot(s, start.getU() + time * udot, out);
  };
  for (int i = 0; i < steps; ++i) {
    const double t0 = i * h;
    rate(q, t0, k1);
    rate(q + 0.5 * h * k1, t0 + 0.5 * h, k2);
    rate(q + 0.5 * h * k2, t0 + 0.5 * h, k3);
    rate(q + h * k3, t0 + h, k4);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return q;
}

SpatialVec poseDerivative(const Transform& Xm, const Transform& Xp, double h) {
  const Mat33 Rdot = (Xp.R().matrix() - Xm.R().matrix()) / (2 * h);
  const Mat33 R = 0.5 * (Xp.R().matrix() + Xm.R().matrix());
  const Mat33 W = Rdot * R.transpose();  // [w]x
  return spatialVec(Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2,
                    (Xp.p() - Xm.p()) / (2 * h));
}

}  // namespace

TEST_CASE("body velocity and acceleration are finite differences of pose and velocity") {
  for (unsigned seed = 1; seed <= kNumMobilizerKinds + 5; ++seed) {
    // Then three with a welded base and body frames M at the body origins, and
    // two with Pins about their origins on Ground and on the welded base.
    const ModelSpec spec = seed <= kNumMobilizerKinds       ? randomMixedTree(seed, 8)
                           : seed <= kNumMobilizerKinds + 3 ? weldedBaseTree(seed, 10)
                                                            : pinsOnWeldedBase(seed, 10);
    CAPTURE(spec.name);
    const auto system = buildSystem(spec);
    const MultibodyTree& tree = system->getTree();
    State s = system->makeState();
    randomizeState(*system, s, seed + 100);
    system->realize(s, Stage::Acceleration);
    const Vector udot = s.getUDot();
    const double h = 1e-5;
    State minus = s, plus = s;
    minus.setTime(-h);
    minus.updQ() = integrateQ(*system, s, udot, -h);
    minus.updU() = s.getU() - h * udot;
    plus.updQ() = integrateQ(*system, s, udot, h);
    plus.updU() = s.getU() + h * udot;
    system->realize(minus, Stage::Velocity);
    system->realize(plus, Stage::Velocity);
    for (int b = 1; b < tree.getNumBodies(); ++b) {
      CAPTURE(b);
      const BodyIndex body(b);
      const SpatialVec V_fd =
          poseDerivative(tree.getBodyTransform(minus, body), tree.getBodyTransform(plus, body), h);
      const SpatialVec& V = tree.getBodyVelocity(s, body);
      CHECK((V_fd - V).norm() <= 1e-7 * (1 + V.norm()));
      const SpatialVec A_fd =
          (tree.getBodyVelocity(plus, body) - tree.getBodyVelocity(minus, body)) / (2 * h);
      const SpatialVec& A = tree.getBodyAcceleration(s, body);
      CHECK((A_fd - A).norm() <= 1e-6 * (1 + A.norm()));
    }
  }
}
