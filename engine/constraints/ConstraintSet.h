#pragma once
// The System's constraints and what they need at run time: the active
// equations, the Jacobian G, constrained forward dynamics, projection and
// assembly. Owned by the System (engine/system/System.h), which forwards to it.
//
// Equations. The enabled constraints' equations are numbered per State
// (Instance stage): first every holonomic equation (mp), constraint by
// constraint, then every nonholonomic one (mv); m = mp + mv.
//
// Constrained forward dynamics (Acceleration stage; Featherstone 2008, sec.
// 8.1; Simbody's realizeLoopForwardDynamics). With udot0 the unconstrained ABA
// result and aerr = G udot - b:
//   (G M^-1 G^T) lambda = G udot0 - b = aerr(udot0)
//   udot = udot0 - M^-1 G^T lambda = ABA(applied forces - G^T lambda)
// G is formed row by row as (G^T e_k)^T with the tree's O(n) J^T, M^-1 G^T by m
// O(n) products M^-1 v; the m x m matrix is factored by a rank-revealing LDL^T
// (PivotedLdlt), so redundant constraints (a planar loop closed by a Ball) get
// the basic solution. The forces a constraint applies are -G_c^T lambda_c.
//
// Projection (Simbody's projectQ / projectU; notes/simbody-numerics.md 2.4),
// unit weights:
//   q:  the minimum-norm correction in u-space, mapped to q by N. Newton on perr: solve (P N) du = perr with du = A^T (A A^T)^+ perr,
//       A = P N = G's holonomic rows; q -= N du; quaternions normalized; until
//       RMS(perr) <= 0.1 tol, at most 20 iterations (stop early if the error
//       grows after the second). If RMS(perr) > tol at the end, q is restored.
//   u:  the correction of least |D^-1 du|, D = diag(max(|u_i|, 1)) (relative
//       for fast speeds), G factored once, at most 7 solves.
//   As in Simbody: nothing is done (estimates included) while the RMS error is
//   within tolerance; a state whose RMS error exceeds `projectionLimit` is not
//   projected (converged = false; the integrator passes max(2 tol, sqrt(tol)),
//   so that Newton starts near its quadratic regime); a diverging iteration is
//   stopped at its previous iterate. When the state was projected, the error
//   estimate loses its constraint-normal part the same way:
//   e_q -= N A^T (A A^T)^+ A N^+ e_q,  e_u -= D A'^T (A' A'^T)^+ G e_u, A' = G D.
// Assembly: the same Newton steps, halved until the error decreases (at most
// 50), then Gauss-Newton iterations toward the assembled q nearest the guess
// (the step also removes the tangential part of q - q_guess), then projectU.
// All workspace is allocated in the State when it is made.
#include <memory>
#include <string>
#include <vector>

#include "engine/constraints/Constraint.h"
#include "engine/constraints/PivotedLdlt.h"

namespace sinew {

class System;

/// Outcome of a projection onto the constraint manifold.
struct ProjectionResult {
  bool converged = true;    ///< error below tolerance on return
  bool changed = false;     ///< the state was modified
  double finalError = 0;    ///< RMS constraint error of the returned state
  int iterations = 0;       ///< Newton iterations (projectQ, assemble) or solves (projectU)
};

/// The forces one constraint applies to the system, -G_c^T lambda_c
/// (Acceleration stage), and its multipliers.
struct ConstraintForces {
  Vector multipliers;                     ///< lambda_c, one per equation (0 if disabled)
  std::vector<SpatialVec> bodyForces_G;   ///< per constrained body, about Bo, in G
  Vector mobilityForces;                  ///< per constrained mobility
};

class ConstraintSet {
 public:
  /// Newton iteration limits.
  static constexpr int kMaxProjectionIterations = 20;
  static constexpr int kMaxVelocityProjectionIterations = 7;
  static constexpr int kMaxAssemblyIterations = 50;
  static constexpr int kMaxRefinementIterations = 20;
  /// Size of the one step assembly takes off a guess where Newton stalls at once
  /// (a vanishing constraint gradient, as a distance constraint at zero distance).
  static constexpr double kAssemblyNudge = 1e-4;

  // Building (System) -------------------------------------------------------------
  void add(std::unique_ptr<Constraint> constraint);
  /// Binds every constraint to the finalized tree and allocates the
  /// workspace in the layout. Throws on duplicate names.
  void build(const System& system, StateLayout& layout);

  int size() const { return static_cast<int>(constraints_.size()); }
  const Constraint& get(int i) const { return *constraints_.at(i); }
  /// Throws std::invalid_argument listing the known names when absent.
  int findIndex(const std::string& name) const;
  /// Equations when every constraint is enabled.
  int getMaxNumEquations() const { return maxEquations_; }

  // Per State ---------------------------------------------------------------------
  /// Active holonomic / total equations (Instance stage).
  int getNumHolonomicEquations(const State& s) const;
  int getNumEquations(const State& s) const;
  /// True when projecting s can change nothing, neither q, u nor an error
  /// estimate: no constraint is enabled (clamps included) and no coordinate is
  /// redundant (a quaternion, nq > nu on its body, is what projectQ normalizes).
  /// Realizes Instance.
  bool isProjectionIdentity(const State& s) const;
  /// First row of constraint i's holonomic / nonholonomic equations; -1 if disabled.
  int getHolonomicRow(const State& s, int i) const;
  int getNonholonomicRow(const State& s, int i) const;

  /// perr, resized to mp (Position stage).
  void calcPositionErrors(const State& s, Vector& perr) const;
  /// verr at the state's u, resized to m (Velocity stage).
  void calcVelocityErrors(const State& s, Vector& verr) const;
  /// aerr at the state's udot, resized to m (Acceleration stage).
  void calcAccelerationErrors(const State& s, Vector& aerr) const;
  /// aerr for a given udot at the state's q, u (Velocity stage).
  void calcAccelerationErrors(const State& s, const Vector& udot, Vector& aerr) const;
  /// G in its first m rows (equation order; the rest unused), nu columns
  /// (Position stage; lazily cached per q).
  const Matrix& getJacobian(const State& s) const;
  /// Gv = G v in O(n) (one J v pass and the constraints' velocity equations;
  /// Position stage), resized to m.
  void multiplyByG(const State& s, const Vector& v, Vector& Gv) const;
  /// f = G^T lambda in O(n) (the constraints' forces, one J^T pass; Position
  /// stage), resized to nu. lambda has m entries.
  void multiplyByGTranspose(const State& s, const Vector& lambda, Vector& f) const;
  /// b in aerr = G udot - b, resized to m (Velocity stage).
  void calcAccelerationBias(const State& s, Vector& b) const;
  /// Multipliers, resized to m (Acceleration stage).
  const Vector& getMultipliers(const State& s) const;
  /// Constraint i's forces (Acceleration stage).
  const ConstraintForces& getForces(const State& s, int i) const;
  /// How often G and the factored G M^-1 G^T were computed in s (cache-hit checks).
  long getJacobianEvaluationCount(const State& s) const;
  long getDynamicsEvaluationCount(const State& s) const;

  // Called by the System --------------------------------------------------------------
  /// After the unconstrained ABA: solve for lambda, then udot and the body
  /// accelerations from ABA with the constraint forces added.
  void realizeAcceleration(const State& s, const Vector& mobilityForces,
                           const std::vector<SpatialVec>& bodyForces_G) const;
  ProjectionResult projectQ(State& s, double tolerance, Vector* qErrorEstimate,
                            double projectionLimit) const;
  ProjectionResult projectU(State& s, double tolerance, Vector* uErrorEstimate,
                            double projectionLimit) const;
  void assemble(State& s, double tolerance) const;

 private:
  struct Workspace;
  struct Equations;
  struct Jacobian;
  struct Dynamics;
  struct Results;

  const Equations& equations(const State& s) const;
  const Jacobian& jacobian(const State& s) const;
  const Dynamics& dynamics(const State& s) const;
  Workspace& workspace(const State& s) const;
  void requireBuilt(const char* caller) const;

  /// perr into ws.perr (first mp), RMS returned (Position stage).
  double positionErrorNorm(const State& s) const;
  /// verr into ws.verr (first m), RMS returned (Velocity stage).
  double velocityErrorNorm(const State& s) const;
  /// aerr for body accelerations A (all bodies) and udot, into `aerr` (first m).
  void accelerationErrors(const State& s, const std::vector<SpatialVec>& A_GB,
                          const Vector& udot, Vector& aerr) const;
  /// Factors A A^T for A = the first `rows` rows of G into ws.normalFactor.
  void factorNormalMatrix(const State& s, int rows) const;
  /// du = A^T (A A^T)^+ r for the factored A (first `rows` of r used).
  void minimumNormSolve(const State& s, int rows, const Vector& r, Vector& du) const;
  /// The same for A = G D, D = diag(ws.uScale): factors A A^T; du = D A^T (A A^T)^+ r.
  void factorScaledNormalMatrix(const State& s, int rows) const;
  void scaledMinimumNormSolve(const State& s, int rows, const Vector& r, Vector& du) const;
  /// Applies clamps to copies of q or u; writes back if any changed.
  bool clampQ(State& s) const;
  bool clampU(State& s) const;
  /// Assembly's second phase: from an assembled q to the one nearest the guess.
  void moveTowardGuess(State& s, double tolerance) const;
  /// The enabled constraint with the largest |perr| (or |verr|), that error
  /// and the equation within the constraint.
  int worstConstraint(const State& s, bool velocity, double& error, int& equation) const;

  std::vector<std::unique_ptr<Constraint>> constraints_;
  const System* system_ = nullptr;
  int maxEquations_ = 0;
  bool hasRedundantCoordinates_ = false;  ///< some body has nq != nu
  CacheIndex<Equations> equationsIndex_;
  CacheIndex<Jacobian> jacobianIndex_;
  CacheIndex<Dynamics> dynamicsIndex_;
  CacheIndex<Results> resultsIndex_;
  CacheIndex<Workspace> workspaceIndex_;
};

}  // namespace sinew
