#pragma once
// ConstantSpeed (Simbody's Constraint::ConstantSpeed): one generalized speed is
// held at a constant value s, u_i = s. One nonholonomic equation (it
// constrains u, not q; a coordinate with u = qdot then moves at rate s):
//   verr = u_i - s
//   aerr = udot_i
// G is the unit row e_i; G^T lambda is the generalized force lambda on u_i.
#include "engine/constraints/Constraint.h"

namespace sinew {

class ConstantSpeedConstraint final : public Constraint {
 public:
  /// Speed `whichU` of `body`'s mobilizer.
  ConstantSpeedConstraint(std::string name, BodyIndex body, int whichU, double speed);
  const char* kindName() const override { return "ConstantSpeed"; }
  double getSpeed() const { return speed_; }

  void calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec> V_GB,
                          std::span<const double> u, std::span<double> verr) const override;
  void calcAccelerationErrors(const ConstraintContext& c, std::span<const SpatialVec> A_GB,
                              std::span<const double> udot,
                              std::span<double> aerr) const override;
  void calcGTransposeLambda(const ConstraintContext& c, std::span<const double> lambda,
                            std::span<SpatialVec> F_GB, std::span<double> f) const override;

 private:
  void bindToTree(const MultibodyTree& tree) override;

  BodyIndex body_;
  int whichU_;
  double speed_;
  int uIndex_ = 0;
};

}  // namespace sinew
