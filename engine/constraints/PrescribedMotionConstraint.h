#pragma once
// PrescribedMotion (Simbody's Constraint::PrescribedMotion; how OpenSim
// prescribes and locks coordinates): a coordinate follows a function of time,
// q_i = f(t). One holonomic, rheonomic equation; qdot_i and qddot_i through
// N(q) (ConstraintKinematics.h):
//   perr = q_i - f(t)
//   verr = qdot_i - f'(t)
//   aerr = qddot_i - f''(t)
// G^T lambda = N_i^T lambda on the coordinate's body. f is a one-argument
// Function (engine/math) with derivatives to order 2.
#include <memory>

#include "engine/constraints/ConstraintKinematics.h"
#include "engine/math/Function.h"

namespace sinew {

class PrescribedMotionConstraint final : public Constraint {
 public:
  PrescribedMotionConstraint(std::string name, std::shared_ptr<const Function> f, BodyIndex body,
                             int whichQ);
  const char* kindName() const override { return "PrescribedMotion"; }

  void calcPositionErrors(const ConstraintContext& c, std::span<double> perr) const override;
  void calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec> V_GB,
                          std::span<const double> u, std::span<double> verr) const override;
  void calcAccelerationErrors(const ConstraintContext& c, std::span<const SpatialVec> A_GB,
                              std::span<const double> udot,
                              std::span<double> aerr) const override;
  void calcGTransposeLambda(const ConstraintContext& c, std::span<const double> lambda,
                            std::span<SpatialVec> F_GB, std::span<double> f) const override;

 private:
  void bindToTree(const MultibodyTree& tree) override;
  double derivative(int order, double t) const;

  std::shared_ptr<const Function> f_;
  BodyIndex body_;
  int whichQ_;
  CoordinateRef coordinate_;
};

}  // namespace sinew
