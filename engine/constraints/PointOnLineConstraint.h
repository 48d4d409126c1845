#pragma once
// PointOnLine (Simbody's Constraint::PointOnLine, OpenSim's
// PointOnLineConstraint): a station b of the follower body B stays on a line
// fixed on body A, through point p_AL with direction l (both in A). With two
// unit vectors e1, e2 fixed in A, perpendicular to l and to each other, it is
// two PointInPlane rows through p_AL (PointPlaneRow in ConstraintKinematics.h):
//   perr_k = e_k . (p_b - p_L)        k = 1, 2 (m)
//   verr_k = e_k . (v_b - v_C),  C the point of A coincident with b
//   aerr_k = d/dt verr_k
// G^T lambda: lambda_1 e1 + lambda_2 e2 at b on B, the opposite on A at C.
#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

class PointOnLineConstraint final : public Constraint {
 public:
  /// `direction_A` must be non-zero (it is normalized).
  PointOnLineConstraint(std::string name, BodyIndex lineBody, const Vec3& direction_A,
                        const Vec3& pointOnLine_A, BodyIndex followerBody, const Vec3& p_BB);
  const char* kindName() const override { return "PointOnLine"; }
  /// The unit line direction, in A.
  const Vec3& getDirection() const { return direction_A_; }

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

  Vec3 direction_A_;
  PointPlaneRow rows_[2];
  int slotA_ = 0, slotB_ = 0;
};

}  // namespace sinew
