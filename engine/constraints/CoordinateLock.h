#pragma once
// CoordinateLock: holds a coordinate at a value while locked (OpenSim's
// Coordinate::setLocked; the guide's 4.4.4.1 locks a block's rotations). A
// PrescribedMotion of constant value: one holonomic equation, with qdot_i and
// qddot_i through N(q) (ConstraintKinematics.h):
//   perr = q_i - value
//   verr = qdot_i
//   aerr = qddot_i        (so udot_i = 0 when N = 1)
// G^T lambda = N_i^T lambda on the coordinate's body. Locked or not and the
// value live in the State: locking and unlocking are run-time switches (the
// lock is an enabled Constraint; both back the State up to Model). Locking
// does not move q or u: projectQ / projectU (or System::assemble) bring them
// onto the lock.
#include "engine/constraints/ConstraintKinematics.h"

namespace sinew {

class CoordinateLock final : public Constraint {
 public:
  CoordinateLock(std::string name, BodyIndex body, int whichQ, double defaultValue = 0,
                 bool lockedByDefault = false);
  const char* kindName() const override { return "CoordinateLock"; }

  bool isLocked(const State& s) const { return isEnabled(s); }
  double getLockedValue(const State& s) const;
  /// Locks at the coordinate's current value in s.
  void lock(State& s) const;
  /// Locks at `value`.
  void lock(State& s, double value) const;
  void unlock(State& s) const { setEnabled(s, false); }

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
  void allocateExtra(StateLayout& layout) override;
  void requireBuilt() const;

  BodyIndex body_;
  int whichQ_;
  double defaultValue_;
  CoordinateRef coordinate_;
  int valueVariable_ = -1;
};

}  // namespace sinew
