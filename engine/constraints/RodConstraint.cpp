#include "engine/constraints/RodConstraint.h"

#include <cmath>
#include <sstream>

#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {
namespace {

Vec3 unitOrZero(const Vec3& d) {
  const double norm = d.norm();
  return norm > 0 ? Vec3(d / norm) : Vec3::Zero();
}

}  // namespace

RodConstraint::RodConstraint(std::string name, BodyIndex bodyA, const Vec3& p_AA,
                             BodyIndex bodyB, const Vec3& p_BB, double length)
    : Constraint(std::move(name)), a_(bodyA), b_(bodyB), p_AA_(p_AA), p_BB_(p_BB),
      length_(length) {
  setNumEquations(1, 0);
  if (!(length > 0) || !std::isfinite(length)) {
    std::ostringstream out;
    out << "needs a positive, finite length; got " << length
        << "; use a Ball constraint for coincident points";
    fail(out.str());
  }
}

void RodConstraint::bindToTree(const MultibodyTree& tree) {
  requireBody(tree, a_, "first");
  requireBody(tree, b_, "second");
  if (a_ == b_) fail("connects body '" + tree.getBody(a_).name + "' to itself; use two bodies");
  slotA_ = addConstrainedBody(a_);
  slotB_ = addConstrainedBody(b_);
}

Vec3 RodConstraint::separation(const ConstraintContext& c) const {
  return c.X_GB(b_) * p_BB_ - c.X_GB(a_) * p_AA_;
}

void RodConstraint::calcPositionErrors(const ConstraintContext& c,
                                       std::span<double> perr) const {
  perr[0] = separation(c).norm() - length_;
}

void RodConstraint::calcVelocityErrors(const ConstraintContext& c,
                                       std::span<const SpatialVec> V_GB,
                                       std::span<const double>, std::span<double> verr) const {
  const Vec3 n = unitOrZero(separation(c));
  verr[0] = n.dot(stationVelocity(V_GB[b_], stationOffset(c, b_, p_BB_)) -
                  stationVelocity(V_GB[a_], stationOffset(c, a_, p_AA_)));
}

void RodConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                           std::span<const SpatialVec> A_GB,
                                           std::span<const double>,
                                           std::span<double> aerr) const {
  const Vec3 d = separation(c);
  const double distance = d.norm();
  if (distance == 0) {
    aerr[0] = 0;
    return;
  }
  const Vec3 n = d / distance;
  const Vec3 rA = stationOffset(c, a_, p_AA_), rB = stationOffset(c, b_, p_BB_);
  const Vec3 dv = stationVelocity(c.V_GB(b_), rB) - stationVelocity(c.V_GB(a_), rA);
  const Vec3 da = stationAcceleration(A_GB[b_], angular(c.V_GB(b_)), rB) -
                  stationAcceleration(A_GB[a_], angular(c.V_GB(a_)), rA);
  const double ndv = n.dot(dv);
  aerr[0] = n.dot(da) + (dv.squaredNorm() - ndv * ndv) / distance;
}

void RodConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                         std::span<const double> lambda,
                                         std::span<SpatialVec> F_GB, std::span<double>) const {
  const Vec3 f = lambda[0] * unitOrZero(separation(c));
  F_GB[slotB_] = stationForce(stationOffset(c, b_, p_BB_), f);
  F_GB[slotA_] = stationForce(stationOffset(c, a_, p_AA_), -f);
}

}  // namespace sinew
