#pragma once
// Rod (constant distance; Simbody's Constraint::Rod): station a on body A and
// station b on body B stay a distance L > 0 apart. One holonomic equation, in
// G, with d = p_b - p_a and n = d / |d|:
//   perr = |d| - L                                        (m)
//   verr = n . (v_b - v_a)
//   aerr = n . (a_b - a_a) + (|v_b - v_a|^2 - (n . (v_b - v_a))^2) / |d|
// (Simbody writes (d.d - L^2)/2 instead; the distance itself keeps the error in
// metres like the other station constraints.) Undefined at d = 0, where the row
// is taken as zero. G^T lambda: lambda n at b on B, -lambda n at a on A.
#include "engine/constraints/Constraint.h"

namespace sinew {

class RodConstraint final : public Constraint {
 public:
  RodConstraint(std::string name, BodyIndex bodyA, const Vec3& p_AA, BodyIndex bodyB,
                const Vec3& p_BB, double length);
  const char* kindName() const override { return "Rod"; }
  double getLength() const { return length_; }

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
  /// d = p_b - p_a, in G.
  Vec3 separation(const ConstraintContext& c) const;

  BodyIndex a_, b_;
  Vec3 p_AA_, p_BB_;
  double length_;
  int slotA_ = 0, slotB_ = 0;
};

}  // namespace sinew
