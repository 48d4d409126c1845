#pragma once
// NoSlip1D (Simbody's Constraint::NoSlip1D): no slip along one direction at a
// contact point, e.g. a rolling wheel. Point P (station p_CP) and unit
// direction d are fixed on a case body C; bodies B0 and B1 touch at P. The
// material points of B0 and B1 that are at P have the same velocity along d.
// One nonholonomic equation, in G, with r_i = p_P - p_Bio and v_i(P) = v_Bio +
// w_i x r_i:
//   verr = d . (v_1(P) - v_0(P))
//   aerr = (w_C x d) . (v_1(P) - v_0(P))
//          + d . sum_i (+-) (a_Bio + alpha_i x r_i + w_i x (v_P - v_Bio))
// (+ for B1, - for B0; v_P the velocity of C's station P): the exact d/dt verr,
// since the material points at P change as P slides over B0 and B1. Simbody
// differentiates the velocities of fixed material points instead (w_i x (w_i x
// r_i) for w_i x (v_P - v_Bio)); the two agree when d . (w_i x (v_P - v_i(P)))
// vanishes for both bodies, as for gears on fixed axes and a wheel rolling in
// its plane (checked in tests/oracle); Sinew's keeps verr = 0 without drift
// in general. Keeping P at the
// contact is the model's job: for a wheel, C is a body that carries the axle
// but not the spin, and P sits one radius below the axle. G^T lambda: lambda d
// at P on B1, -lambda d at P on B0; C gets no force.
#include "engine/constraints/Constraint.h"

namespace sinew {

class NoSlip1DConstraint final : public Constraint {
 public:
  /// `direction_C` must be non-zero (it is normalized); B0 != B1.
  NoSlip1DConstraint(std::string name, BodyIndex caseBody, const Vec3& p_CP,
                     const Vec3& direction_C, BodyIndex body0, BodyIndex body1);
  const char* kindName() const override { return "NoSlip1D"; }

  void calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec> V_GB,
                          std::span<const double> u, std::span<double> verr) const override;
  void calcAccelerationErrors(const ConstraintContext& c, std::span<const SpatialVec> A_GB,
                              std::span<const double> udot,
                              std::span<double> aerr) const override;
  void calcGTransposeLambda(const ConstraintContext& c, std::span<const double> lambda,
                            std::span<SpatialVec> F_GB, std::span<double> f) const override;

 private:
  void bindToTree(const MultibodyTree& tree) override;

  BodyIndex case_, b0_, b1_;
  Vec3 p_CP_, d_C_;
  int slot0_ = 0, slot1_ = 0;
};

}  // namespace sinew
