#include "engine/constraints/PointInPlaneConstraint.h"

#include <sstream>

namespace sinew {

PointInPlaneConstraint::PointInPlaneConstraint(std::string name, BodyIndex planeBody,
                                               const Vec3& normal_A, double height,
                                               BodyIndex followerBody, const Vec3& p_BB)
    : Constraint(std::move(name)) {
  setNumEquations(1, 0);
  if (!(normal_A.norm() > 0) || !normal_A.allFinite()) {
    std::ostringstream out;
    out << "needs a non-zero, finite plane normal; got (" << normal_A.transpose() << ")";
    fail(out.str());
  }
  row_.a = planeBody;
  row_.b = followerBody;
  row_.n_A = normal_A.normalized();
  row_.p_AC = height * row_.n_A;
  row_.p_BB = p_BB;
}

void PointInPlaneConstraint::bindToTree(const MultibodyTree& tree) {
  requireBody(tree, row_.a, "plane");
  requireBody(tree, row_.b, "follower");
  if (row_.a == row_.b)
    fail("has the same plane and follower body '" + tree.getBody(row_.a).name +
         "'; use two bodies");
  slotA_ = addConstrainedBody(row_.a);
  slotB_ = addConstrainedBody(row_.b);
}

void PointInPlaneConstraint::calcPositionErrors(const ConstraintContext& c,
                                                std::span<double> perr) const {
  perr[0] = row_.perr(c);
}

void PointInPlaneConstraint::calcVelocityErrors(const ConstraintContext& c,
                                                std::span<const SpatialVec> V_GB,
                                                std::span<const double>,
                                                std::span<double> verr) const {
  verr[0] = row_.verr(c, V_GB);
}

void PointInPlaneConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                                    std::span<const SpatialVec> A_GB,
                                                    std::span<const double>,
                                                    std::span<double> aerr) const {
  aerr[0] = row_.aerr(c, A_GB);
}

void PointInPlaneConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                                  std::span<const double> lambda,
                                                  std::span<SpatialVec> F_GB,
                                                  std::span<double>) const {
  F_GB[slotA_].setZero();
  F_GB[slotB_].setZero();
  row_.addInForces(c, lambda[0], F_GB[slotA_], F_GB[slotB_]);
}

}  // namespace sinew
