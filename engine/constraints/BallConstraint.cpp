#include "engine/constraints/BallConstraint.h"

#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

BallConstraint::BallConstraint(std::string name, BodyIndex bodyA, const Vec3& p_AA,
                               BodyIndex bodyB, const Vec3& p_BB)
    : Constraint(std::move(name)), a_(bodyA), b_(bodyB), p_AA_(p_AA), p_BB_(p_BB) {
  setNumEquations(3, 0);
}

void BallConstraint::bindToTree(const MultibodyTree& tree) {
  requireBody(tree, a_, "first");
  requireBody(tree, b_, "second");
  if (a_ == b_) fail("connects body '" + tree.getBody(a_).name + "' to itself; use two bodies");
  slotA_ = addConstrainedBody(a_);
  slotB_ = addConstrainedBody(b_);
}

void BallConstraint::calcPositionErrors(const ConstraintContext& c,
                                        std::span<double> perr) const {
  Eigen::Map<Vec3>(perr.data()) = c.X_GB(b_) * p_BB_ - c.X_GB(a_) * p_AA_;
}

void BallConstraint::calcVelocityErrors(const ConstraintContext& c,
                                        std::span<const SpatialVec> V_GB,
                                        std::span<const double>, std::span<double> verr) const {
  const Vec3 r_b = stationOffset(c, b_, p_BB_);
  Eigen::Map<Vec3>(verr.data()) = stationVelocity(V_GB[b_], r_b) -
                                  stationVelocity(V_GB[a_], coincidentOffset(c, r_b));
}

void BallConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                            std::span<const SpatialVec> A_GB,
                                            std::span<const double>,
                                            std::span<double> aerr) const {
  const Vec3 r_b = stationOffset(c, b_, p_BB_);
  const Vec3 aB = stationAcceleration(A_GB[b_], angular(c.V_GB(b_)), r_b);
  const Vec3 aC = stationAcceleration(A_GB[a_], angular(c.V_GB(a_)), coincidentOffset(c, r_b));
  Eigen::Map<Vec3>(aerr.data()) = aB - aC;
}

void BallConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                          std::span<const double> lambda,
                                          std::span<SpatialVec> F_GB, std::span<double>) const {
  const Eigen::Map<const Vec3> f(lambda.data());
  const Vec3 r_b = stationOffset(c, b_, p_BB_);
  F_GB[slotB_] = stationForce(r_b, f);
  F_GB[slotA_] = stationForce(coincidentOffset(c, r_b), -f);
}

Vec3 BallConstraint::coincidentOffset(const ConstraintContext& c, const Vec3& r_b) const {
  return c.X_GB(b_).p() + r_b - c.X_GB(a_).p();
}

}  // namespace sinew
