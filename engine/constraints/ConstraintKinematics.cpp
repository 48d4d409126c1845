#include "engine/constraints/ConstraintKinematics.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace sinew {
namespace {

// Kinds whose coordinates are their speeds (N = 1).
template <class Mob>
constexpr bool qdotIsU() {
  if constexpr (std::is_same_v<Mob, FunctionBasedMobilizer>) {
    return true;
  } else {
    return std::is_base_of_v<QDotEqualsU<Mob::kNq>, Mob>;
  }
}

constexpr int kMaxQ = 7;

}  // namespace

double PointPlaneRow::perr(const ConstraintContext& c) const {
  const Vec3 n = c.X_GB(a).rotate(n_A);
  return n.dot(c.X_GB(b) * p_BB - c.X_GB(a) * p_AC);
}

double PointPlaneRow::verr(const ConstraintContext& c, std::span<const SpatialVec> V_GB) const {
  const Transform& X_GA = c.X_GB(a);
  const Vec3 n = X_GA.rotate(n_A);
  const Vec3 p_b = c.X_GB(b) * p_BB;
  const Vec3 v_b = stationVelocity(V_GB[b], p_b - c.X_GB(b).p());
  const Vec3 v_C = stationVelocity(V_GB[a], p_b - X_GA.p());
  return n.dot(v_b - v_C);
}

double PointPlaneRow::aerr(const ConstraintContext& c, std::span<const SpatialVec> A_GB) const {
  const Transform& X_GA = c.X_GB(a);
  const Vec3 n = X_GA.rotate(n_A);
  const Vec3 r_b = stationOffset(c, b, p_BB), r_c = stationOffset(c, a, p_AC);
  const Vec3 d = (c.X_GB(b).p() + r_b) - (X_GA.p() + r_c);
  const SpatialVec& V_A = c.V_GB(a);
  const SpatialVec& V_B = c.V_GB(b);
  const Vec3 wA = angular(V_A);
  const Vec3 ndot = wA.cross(n);
  const Vec3 dv = stationVelocity(V_B, r_b) - stationVelocity(V_A, r_c);
  const Vec3 da = stationAcceleration(A_GB[b], angular(V_B), r_b) -
                  stationAcceleration(A_GB[a], wA, r_c);
  return (angular(A_GB[a]).cross(n) + wA.cross(ndot)).dot(d) + 2 * ndot.dot(dv) + n.dot(da);
}

void PointPlaneRow::addInForces(const ConstraintContext& c, double lambda, SpatialVec& F_A,
                                SpatialVec& F_B) const {
  const Vec3 f = lambda * c.X_GB(a).rotate(n_A);
  const Vec3 r_b = stationOffset(c, b, p_BB);
  F_B += stationForce(r_b, f);
  F_A += stationForce(c.X_GB(b).p() + r_b - c.X_GB(a).p(), -f);
}

CoordinateRef bindCoordinate(const MultibodyTree& tree, BodyIndex body, int whichQ,
                             const std::string& owner, const char* kind) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(std::string(kind) + " constraint '" + owner + "' " + what);
  };
  if (body.value <= 0 || body.value >= tree.getNumBodies()) {
    std::ostringstream out;
    out << "has an unknown coordinate body index " << body.value << "; expected 1 to "
        << tree.getNumBodies() - 1 << " (ground has no coordinates)";
    fail(out.str());
  }
  const Body& b = tree.getBody(body);
  if (whichQ < 0 || whichQ >= b.nq) {
    std::ostringstream out;
    out << "refers to coordinate " << whichQ << " of body '" << b.name << "', whose "
        << mobilizerKindName(b.mobilizer) << " mobilizer has " << b.nq
        << " coordinates; expected 0 to " << b.nq - 1;
    fail(out.str());
  }
  if (b.nq != b.nu && whichQ < 4) {
    std::ostringstream out;
    out << "refers to coordinate " << whichQ << " of body '" << b.name
        << "', a quaternion component of its " << mobilizerKindName(b.mobilizer)
        << " mobilizer; constrain the orientation with a Weld, or use the Euler-angle kind";
    fail(out.str());
  }
  CoordinateRef r;
  r.body = body;
  r.whichQ = whichQ;
  r.qIndex = b.qStart + whichQ;
  r.uStart = b.uStart;
  r.nu = b.nu;
  r.qdotIsU = std::visit([](const auto& m) { return qdotIsU<std::decay_t<decltype(m)>>(); },
                         b.mobilizer);
  return r;
}

double coordinateRate(const ConstraintContext& c, const CoordinateRef& r,
                      std::span<const double> u) {
  if (r.qdotIsU) return u[r.uStart + r.whichQ];
  const Body& b = c.tree().getBody(r.body);
  double qdot[kMaxQ];
  std::visit([&](const auto& m) {
    m.calcQDot(c.state().getQ().data() + b.qStart, u.data() + b.uStart, qdot);
  }, b.mobilizer);
  return qdot[r.whichQ];
}

double coordinateSecondRate(const ConstraintContext& c, const CoordinateRef& r,
                            std::span<const double> udot) {
  if (r.qdotIsU) return udot[r.uStart + r.whichQ];
  const Body& b = c.tree().getBody(r.body);
  double qdotdot[kMaxQ];
  std::visit([&](const auto& m) {
    m.calcQDotDot(c.state().getQ().data() + b.qStart, c.state().getU().data() + b.uStart,
                  udot.data() + b.uStart, qdotdot);
  }, b.mobilizer);
  return qdotdot[r.whichQ];
}

void coordinateNRow(const ConstraintContext& c, const CoordinateRef& r, double* row) {
  std::fill(row, row + r.nu, 0.0);
  if (r.qdotIsU) {
    row[r.whichQ] = 1;
    return;
  }
  // One unit speed at a time (nu <= 6 calls of the mobilizer's N).
  const Body& b = c.tree().getBody(r.body);
  const double* q = c.state().getQ().data() + b.qStart;
  double unit[kMaxMobilities] = {};
  double qdot[kMaxQ];
  std::visit([&](const auto& m) {
    for (int k = 0; k < r.nu; ++k) {
      unit[k] = 1;
      m.calcQDot(q, unit, qdot);
      unit[k] = 0;
      row[k] = qdot[r.whichQ];
    }
  }, b.mobilizer);
}

void addInCoordinateForce(const ConstraintContext& c, const CoordinateRef& r, double lambda,
                          std::span<double> f) {
  if (r.qdotIsU) {
    f[r.slot + r.whichQ] += lambda;
    return;
  }
  double row[kMaxMobilities];
  coordinateNRow(c, r, row);
  for (int k = 0; k < r.nu; ++k) f[r.slot + k] += row[k] * lambda;
}

void calcBodyVelocitiesFromU(const MultibodyTree& tree, const State& s,
                             std::span<const double> v, std::span<SpatialVec> V_GB) {
  s.requireStage(Stage::Position, "calcBodyVelocitiesFromU");
  const TreeCache& c = tree.getCache(s);
  V_GB[0].setZero();
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const Body& body = tree.getBody(BodyIndex(b));
    const BodyPositionCache& pc = c.position[b];
    SpatialVec V = shiftVelocity(V_GB[body.parent], pc.p_PoBo_G);
    for (int j = 0; j < body.nu; ++j) V += pc.H_GB.col(j) * v[body.uStart + j];
    V_GB[b] = V;
  }
}

void calcBodyAccelerationsFromUDot(const MultibodyTree& tree, const State& s,
                                   std::span<const double> udot, std::span<SpatialVec> A_GB) {
  s.requireStage(Stage::Velocity, "calcBodyAccelerationsFromUDot");
  const TreeCache& c = tree.getCache(s);
  A_GB[0].setZero();
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const Body& body = tree.getBody(BodyIndex(b));
    const BodyPositionCache& pc = c.position[b];
    SpatialVec A = shiftVelocity(A_GB[body.parent], pc.p_PoBo_G) + c.velocity[b].coriolis_G;
    for (int j = 0; j < body.nu; ++j) A += pc.H_GB.col(j) * udot[body.uStart + j];
    A_GB[b] = A;
  }
}

}  // namespace sinew
