#include "engine/constraints/NoSlip1DConstraint.h"

#include <sstream>

#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

NoSlip1DConstraint::NoSlip1DConstraint(std::string name, BodyIndex caseBody, const Vec3& p_CP,
                                       const Vec3& direction_C, BodyIndex body0,
                                       BodyIndex body1)
    : Constraint(std::move(name)), case_(caseBody), b0_(body0), b1_(body1), p_CP_(p_CP) {
  setNumEquations(0, 1);
  if (!(direction_C.norm() > 0) || !direction_C.allFinite()) {
    std::ostringstream out;
    out << "needs a non-zero, finite no-slip direction; got (" << direction_C.transpose() << ")";
    fail(out.str());
  }
  d_C_ = direction_C.normalized();
}

void NoSlip1DConstraint::bindToTree(const MultibodyTree& tree) {
  requireBody(tree, case_, "case");
  requireBody(tree, b0_, "first contacting");
  requireBody(tree, b1_, "second contacting");
  if (b0_ == b1_)
    fail("has body '" + tree.getBody(b0_).name + "' on both sides of the contact; use two bodies");
  slot0_ = addConstrainedBody(b0_);
  slot1_ = addConstrainedBody(b1_);
}

void NoSlip1DConstraint::calcVelocityErrors(const ConstraintContext& c,
                                            std::span<const SpatialVec> V_GB,
                                            std::span<const double>,
                                            std::span<double> verr) const {
  const Transform& X_GC = c.X_GB(case_);
  const Vec3 p_P = X_GC * p_CP_;
  const Vec3 d = X_GC.rotate(d_C_);
  verr[0] = d.dot(stationVelocity(V_GB[b1_], p_P - c.X_GB(b1_).p()) -
                  stationVelocity(V_GB[b0_], p_P - c.X_GB(b0_).p()));
}

void NoSlip1DConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                                std::span<const SpatialVec> A_GB,
                                                std::span<const double>,
                                                std::span<double> aerr) const {
  const Transform& X_GC = c.X_GB(case_);
  const Vec3 r_CP = X_GC.rotate(p_CP_);
  const Vec3 p_P = X_GC.p() + r_CP;
  const Vec3 d = X_GC.rotate(d_C_);
  const SpatialVec& V_C = c.V_GB(case_);
  const Vec3 v_P = stationVelocity(V_C, r_CP);
  auto pointTerms = [&](BodyIndex b, Vec3& velocity, Vec3& acceleration) {
    const Vec3 r = p_P - c.X_GB(b).p();
    const SpatialVec& V = c.V_GB(b);
    velocity = stationVelocity(V, r);
    acceleration = linear(A_GB[b]) + angular(A_GB[b]).cross(r) +
                   angular(V).cross(v_P - linear(V));
  };
  Vec3 v0, a0, v1, a1;
  pointTerms(b0_, v0, a0);
  pointTerms(b1_, v1, a1);
  aerr[0] = angular(V_C).cross(d).dot(v1 - v0) + d.dot(a1 - a0);
}

void NoSlip1DConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                              std::span<const double> lambda,
                                              std::span<SpatialVec> F_GB,
                                              std::span<double>) const {
  const Transform& X_GC = c.X_GB(case_);
  const Vec3 p_P = X_GC * p_CP_;
  const Vec3 f = lambda[0] * X_GC.rotate(d_C_);
  F_GB[slot1_] = stationForce(p_P - c.X_GB(b1_).p(), f);
  F_GB[slot0_] = stationForce(p_P - c.X_GB(b0_).p(), -f);
}

}  // namespace sinew
