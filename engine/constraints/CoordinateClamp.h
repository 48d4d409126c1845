#pragma once
// CoordinateClamp: keeps a coordinate within [min, max] while clamped
// (OpenSim's Coordinate "clamped" flag). It has no equations and applies no
// force; it acts only when the state is projected (System::projectQ,
// projectU, assemble):
//   projectQ: q_i is clipped into [min, max] (before the constraints are
//             projected; a constraint that pulls q_i back out wins);
//   projectU: at a bound (q_i <= min or q_i >= max), a rate qdot_i = (N u)_i
//             pointing out of the range is removed with the smallest change
//             of the body's u, u_b -= N_i^T qdot_i / |N_i|^2 (u_i = 0 when N = 1).
// So an integrator that projects after every step stops the coordinate at its
// bound within one step (an inelastic stop; kinetic energy is lost) and lets it
// leave when the motion turns back inward. Clamped or not lives in the State.
#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

class CoordinateClamp final : public Constraint {
 public:
  CoordinateClamp(std::string name, BodyIndex body, int whichQ, double min, double max,
                  bool clampedByDefault = true);
  const char* kindName() const override { return "CoordinateClamp"; }
  double getMin() const { return min_; }
  double getMax() const { return max_; }
  bool isClamped(const State& s) const { return isEnabled(s); }
  void setClamped(State& s, bool clamped) const { setEnabled(s, clamped); }

  void calcVelocityErrors(const ConstraintContext&, std::span<const SpatialVec>,
                          std::span<const double>, std::span<double>) const override {}
  void calcAccelerationErrors(const ConstraintContext&, std::span<const SpatialVec>,
                              std::span<const double>, std::span<double>) const override {}
  void calcGTransposeLambda(const ConstraintContext&, std::span<const double>,
                            std::span<SpatialVec>, std::span<double>) const override {}
  bool clampQ(const ConstraintContext& c, Vector& q) const override;
  bool clampU(const ConstraintContext& c, Vector& u) const override;

 private:
  void bindToTree(const MultibodyTree& tree) override;

  BodyIndex body_;
  int whichQ_;
  double min_, max_;
  CoordinateRef coordinate_;
};

}  // namespace sinew
