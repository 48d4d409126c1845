#pragma once
// CoordinateCoupler (OpenSim's CoordinateCouplerConstraint): a dependent
// coordinate follows a function of independent ones, q_d = f(x), x = (q_1..q_k).
// One holonomic equation; qdot and qddot are the coordinates' rates through
// N(q) (ConstraintKinematics.h), f_j = df/dq_j, f_jk = d2f/dq_j dq_k:
//   perr = q_d - f(x)
//   verr = qdot_d - sum_j f_j qdot_j
//   aerr = qddot_d - sum_j f_j qddot_j - sum_jk f_jk qdot_j qdot_k
// G^T lambda = N_d^T lambda - sum_j f_j N_j^T lambda, generalized forces on the
// bodies of the coordinates. f needs derivatives to order 2 (engine/math).
#include <memory>
#include <vector>

#include "engine/constraints/ConstraintKinematics.h"
#include "engine/math/Function.h"

namespace sinew {

/// A coordinate named by its body and its index among the body's q.
struct CoordinateId {
  BodyIndex body;
  int whichQ = 0;
};

class CoordinateCouplerConstraint final : public Constraint {
 public:
  static constexpr int kMaxIndependent = 6;

  /// f takes independent.size() arguments (1..6), in that order.
  CoordinateCouplerConstraint(std::string name, std::shared_ptr<const Function> f,
                              std::vector<CoordinateId> independent, CoordinateId dependent);
  const char* kindName() const override { return "CoordinateCoupler"; }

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
  int numIndependent() const { return static_cast<int>(independentIds_.size()); }
  /// x and the gradient f_j at the state's q.
  void evaluate(const ConstraintContext& c, double* x, double* gradient) const;

  std::shared_ptr<const Function> f_;
  std::vector<CoordinateId> independentIds_;
  CoordinateId dependentId_;
  std::vector<CoordinateRef> independent_;
  CoordinateRef dependent_;
};

}  // namespace sinew
