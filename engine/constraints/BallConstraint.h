#pragma once
// Ball (coincident points; Simbody's Constraint::Ball): station a fixed on body
// A and station b fixed on body B are kept at the same place. Three holonomic
// equations, in G, with C the point of A coincident with b (r_C = p_b - o_A):
//   perr = p_b - p_a
//   verr = v_b - v_C   = d/dt perr - w_A x perr
//   aerr = a_b - a_C   (a_C: the acceleration of A's material point at r_C)
// (station kinematics in ConstraintKinematics.h). As in Simbody, the force acts
// at b's location on both bodies, so action and reaction share a line even when
// the points are apart: G^T lambda is lambda at b on B and -lambda at C on A;
// the constraint applies the opposite. On the manifold (perr = 0) these are
// the plain derivatives; off it (inside a step, before projection) this form
// gives Simbody's accelerations, hence Simbody's error estimates and steps.
// (Simbody writes the rows in the bodies' common ancestor frame; when that is
// not ground its rows are these rotated, and its aerr differs by a term in verr.)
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
  /// r_C = p_b - o_A (in G) for b's offset r_b from Bo.
  Vec3 coincidentOffset(const ConstraintContext& c, const Vec3& r_b) const;

  BodyIndex a_, b_;
  Vec3 p_AA_, p_BB_;
  int slotA_ = 0, slotB_ = 0;
};

}  // namespace sinew
