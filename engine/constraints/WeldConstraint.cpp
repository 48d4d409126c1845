#include "engine/constraints/WeldConstraint.h"

#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

WeldConstraint::WeldConstraint(std::string name, BodyIndex bodyA, const Transform& X_AF,
                               BodyIndex bodyB, const Transform& X_BM)
    : Constraint(std::move(name)), a_(bodyA), b_(bodyB), X_AF_(X_AF), X_BM_(X_BM) {
  setNumEquations(6, 0);
}

void WeldConstraint::bindToTree(const MultibodyTree& tree) {
  requireBody(tree, a_, "first");
  requireBody(tree, b_, "second");
  if (a_ == b_) fail("connects body '" + tree.getBody(a_).name + "' to itself; use two bodies");
  slotA_ = addConstrainedBody(a_);
  slotB_ = addConstrainedBody(b_);
}

void WeldConstraint::axisPairs(const ConstraintContext& c, Vec3 e[3], Vec3 g[3]) const {
  const Mat33 R_GF = c.X_GB(a_).R().matrix() * X_AF_.R().matrix();
  const Mat33 R_GM = c.X_GB(b_).R().matrix() * X_BM_.R().matrix();
  for (int k = 0; k < 3; ++k) {
    e[k] = R_GF.col(k);
    g[k] = R_GM.col((k + 1) % 3);
  }
}

void WeldConstraint::calcPositionErrors(const ConstraintContext& c,
                                        std::span<double> perr) const {
  Vec3 e[3], g[3];
  axisPairs(c, e, g);
  for (int k = 0; k < 3; ++k) perr[k] = e[k].dot(g[k]);
  Eigen::Map<Vec3>(perr.data() + 3) = c.X_GB(b_) * X_BM_.p() - c.X_GB(a_) * X_AF_.p();
}

void WeldConstraint::calcVelocityErrors(const ConstraintContext& c,
                                        std::span<const SpatialVec> V_GB,
                                        std::span<const double>, std::span<double> verr) const {
  Vec3 e[3], g[3];
  axisPairs(c, e, g);
  const Vec3 dw = angular(V_GB[b_]) - angular(V_GB[a_]);
  for (int k = 0; k < 3; ++k) verr[k] = dw.dot(g[k].cross(e[k]));
  Eigen::Map<Vec3>(verr.data() + 3) =
      stationVelocity(V_GB[b_], stationOffset(c, b_, X_BM_.p())) -
      stationVelocity(V_GB[a_], stationOffset(c, a_, X_AF_.p()));
}

void WeldConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                            std::span<const SpatialVec> A_GB,
                                            std::span<const double>,
                                            std::span<double> aerr) const {
  Vec3 e[3], g[3];
  axisPairs(c, e, g);
  const Vec3 wA = angular(c.V_GB(a_)), wB = angular(c.V_GB(b_));
  const Vec3 dw = wB - wA;
  const Vec3 dalpha = angular(A_GB[b_]) - angular(A_GB[a_]);
  for (int k = 0; k < 3; ++k)
    aerr[k] = dalpha.dot(g[k].cross(e[k])) +
              dw.dot(wB.cross(g[k]).cross(e[k]) + g[k].cross(wA.cross(e[k])));
  Eigen::Map<Vec3>(aerr.data() + 3) =
      stationAcceleration(A_GB[b_], wB, stationOffset(c, b_, X_BM_.p())) -
      stationAcceleration(A_GB[a_], wA, stationOffset(c, a_, X_AF_.p()));
}

void WeldConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                          std::span<const double> lambda,
                                          std::span<SpatialVec> F_GB, std::span<double>) const {
  Vec3 e[3], g[3];
  axisPairs(c, e, g);
  Vec3 torque = Vec3::Zero();
  for (int k = 0; k < 3; ++k) torque += lambda[k] * g[k].cross(e[k]);
  const Eigen::Map<const Vec3> f(lambda.data() + 3);
  F_GB[slotB_] = stationForce(stationOffset(c, b_, X_BM_.p()), f);
  F_GB[slotB_].head<3>() += torque;
  F_GB[slotA_] = stationForce(stationOffset(c, a_, X_AF_.p()), -f);
  F_GB[slotA_].head<3>() -= torque;
}

}  // namespace sinew
