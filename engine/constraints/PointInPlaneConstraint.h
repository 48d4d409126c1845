#pragma once
// PointInPlane (Simbody's Constraint::PointInPlane): a station b of the
// follower body B stays in a plane fixed on body A, the plane {x : n . x = h}
// in A's frame (n a unit normal, h the height of the plane above Ao along n).
// One holonomic equation (PointPlaneRow in ConstraintKinematics.h, c = h n):
//   perr = n . (p_b - p_c)       (m; positive on the side n points to)
//   verr = n . (v_b - v_C),  C the point of A coincident with b
//   aerr = d/dt verr
// G^T lambda: lambda n at b on B, -lambda n on A at C.
#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

class PointInPlaneConstraint final : public Constraint {
 public:
  /// `normal_A` must be non-zero (it is normalized).
  PointInPlaneConstraint(std::string name, BodyIndex planeBody, const Vec3& normal_A,
                         double height, BodyIndex followerBody, const Vec3& p_BB);
  const char* kindName() const override { return "PointInPlane"; }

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

  PointPlaneRow row_;
  int slotA_ = 0, slotB_ = 0;
};

}  // namespace sinew
