#pragma once
// Ball (coincident points; Simbody's Constraint::Ball): station a fixed on body
// A and station b fixed on body B are kept at the same place. Three holonomic
// equations, in G:
//   perr = p_b - p_a
//   verr = v_b - v_a
//   aerr = a_b - a_a
// (station kinematics in ConstraintKinematics.h). G^T lambda is the force
// lambda at b on B and -lambda at a on A; the constraint applies the opposite:
// +lambda on A at a, -lambda on B at b.
#include "engine/constraints/Constraint.h"

namespace sinew {

class BallConstraint final : public Constraint {
 public:
  /// p_AA: station on A (in A); p_BB: station on B (in B). A != B.
  BallConstraint(std::string name, BodyIndex bodyA, const Vec3& p_AA, BodyIndex bodyB,
                 const Vec3& p_BB);
  const char* kindName() const override { return "Ball"; }

  void calcPositionErrors(const ConstraintContext& c, std::span<double> perr) const override;
  void calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec> V_GB,
                          std::span<const double> u, std::span<double> verr) const override;
  void calcAccelerationErrors(const ConstraintContext& c, std::span<const SpatialVec> A_GB,
                              std::span<const double> udot,
                              std::span<double> aerr) const override;
  void calcGTransposeLambda(const ConstraintContext& c, std::span<const double> lambda,
                            std::span<SpatialVec> F_GB, std::span<double> f) const override;
  const char* positionErrorUnit(int) const override { return "m"; }

 private:
  void bindToTree(const MultibodyTree& tree) override;

  BodyIndex a_, b_;
  Vec3 p_AA_, p_BB_;
  int slotA_ = 0, slotB_ = 0;
};

}  // namespace sinew
