#pragma once
// Weld (Simbody's Constraint::Weld): frame F fixed on body A and frame M fixed
// on body B are kept coincident. Six holonomic equations, in G; with x_F.. the
// axes of F and x_M.. those of M (unit vectors in G):
//   rotation (rows 0-2):     perr_k = e_k . g_k  for (e, g) = (x_F, y_M), (y_F, z_M), (z_F, x_M)
//                            verr_k = (w_B - w_A) . (g_k x e_k)
//                            aerr_k = (alpha_B - alpha_A) . (g x e)
//                                     + (w_B - w_A) . ((w_B x g) x e + g x (w_A x e))
//   translation (rows 3-5):  Ball equations between Fo (on A) and Mo (on B).
// The rotational errors vanish when the axes are aligned (and at some flipped
// orientations, as in Simbody: keep the guess within 90 degrees). G^T lambda is
// the torque sum_k lambda_k (g_k x e_k) plus the force lambda_t at Mo on B, and
// their opposites on A at Fo.
#include "engine/constraints/Constraint.h"

namespace sinew {

class WeldConstraint final : public Constraint {
 public:
  WeldConstraint(std::string name, BodyIndex bodyA, const Transform& X_AF, BodyIndex bodyB,
                 const Transform& X_BM);
  const char* kindName() const override { return "Weld"; }

  void calcPositionErrors(const ConstraintContext& c, std::span<double> perr) const override;
  void calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec> V_GB,
                          std::span<const double> u, std::span<double> verr) const override;
  void calcAccelerationErrors(const ConstraintContext& c, std::span<const SpatialVec> A_GB,
                              std::span<const double> udot,
                              std::span<double> aerr) const override;
  void calcGTransposeLambda(const ConstraintContext& c, std::span<const double> lambda,
                            std::span<SpatialVec> F_GB, std::span<double> f) const override;
  const char* positionErrorUnit(int equation) const override { return equation < 3 ? "" : "m"; }

 private:
  void bindToTree(const MultibodyTree& tree) override;
  /// The axis pairs (e_k on A, g_k on B), in G.
  void axisPairs(const ConstraintContext& c, Vec3 e[3], Vec3 g[3]) const;

  BodyIndex a_, b_;
  Transform X_AF_, X_BM_;
  int slotA_ = 0, slotB_ = 0;
};

}  // namespace sinew
