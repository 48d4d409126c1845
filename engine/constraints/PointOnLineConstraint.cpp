#include "engine/constraints/PointOnLineConstraint.h"

#include <sstream>

namespace sinew {

PointOnLineConstraint::PointOnLineConstraint(std::string name, BodyIndex lineBody,
                                             const Vec3& direction_A,
                                             const Vec3& pointOnLine_A, BodyIndex followerBody,
                                             const Vec3& p_BB)
    : Constraint(std::move(name)) {
  setNumEquations(2, 0);
  if (!(direction_A.norm() > 0) || !direction_A.allFinite()) {
    std::ostringstream out;
    out << "needs a non-zero, finite line direction; got (" << direction_A.transpose() << ")";
    fail(out.str());
  }
  direction_A_ = direction_A.normalized();
  // e1: the coordinate axis least aligned with the line, made perpendicular.
  Eigen::Index least = 0;
  direction_A_.cwiseAbs().minCoeff(&least);
  const Vec3 e1 = direction_A_.cross(Vec3::Unit(least)).normalized();
  const Vec3 e2 = direction_A_.cross(e1);
  for (int k = 0; k < 2; ++k) {
    rows_[k].a = lineBody;
    rows_[k].b = followerBody;
    rows_[k].n_A = k == 0 ? e1 : e2;
    rows_[k].p_AC = pointOnLine_A;
    rows_[k].p_BB = p_BB;
  }
}

void PointOnLineConstraint::bindToTree(const MultibodyTree& tree) {
  const BodyIndex a = rows_[0].a, b = rows_[0].b;
  requireBody(tree, a, "line");
  requireBody(tree, b, "follower");
  if (a == b)
    fail("has the same line and follower body '" + tree.getBody(a).name + "'; use two bodies");
  slotA_ = addConstrainedBody(a);
  slotB_ = addConstrainedBody(b);
}

void PointOnLineConstraint::calcPositionErrors(const ConstraintContext& c,
                                               std::span<double> perr) const {
  for (int k = 0; k < 2; ++k) perr[k] = rows_[k].perr(c);
}

void PointOnLineConstraint::calcVelocityErrors(const ConstraintContext& c,
                                               std::span<const SpatialVec> V_GB,
                                               std::span<const double>,
                                               std::span<double> verr) const {
  for (int k = 0; k < 2; ++k) verr[k] = rows_[k].verr(c, V_GB);
}

void PointOnLineConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                                   std::span<const SpatialVec> A_GB,
                                                   std::span<const double>,
                                                   std::span<double> aerr) const {
  for (int k = 0; k < 2; ++k) aerr[k] = rows_[k].aerr(c, A_GB);
}

void PointOnLineConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                                 std::span<const double> lambda,
                                                 std::span<SpatialVec> F_GB,
                                                 std::span<double>) const {
  F_GB[slotA_].setZero();
  F_GB[slotB_].setZero();
  for (int k = 0; k < 2; ++k) rows_[k].addInForces(c, lambda[k], F_GB[slotA_], F_GB[slotB_]);
}

}  // namespace sinew
