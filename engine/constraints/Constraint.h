#pragma once
// A constraint on the multibody tree (guide 5.7's constraints; Simbody's
// Constraint). Each kind writes its equations at three levels:
//
//   perr(t, q)          = 0   holonomic position errors (mp of them)
//   verr(t, q, u)       = 0   velocity errors: first d/dt perr (mp), then the
//                             kind's own nonholonomic equations (mv)
//   aerr(t, q, u, udot) = 0   acceleration errors, d/dt verr (mp + mv)
//
// Every verr here is linear in u with coefficients that depend on q only:
//   verr = G(q) u - c(t, q),   aerr = G(q) udot - b(t, q, u),
// G being the (mp + mv) x nu constraint Jacobian. For a holonomic row
// G = P N, with P = d perr/dq and qdot = N u. A kind provides G through the
// forces it produces: calcGTransposeLambda writes G^T lambda as spatial forces
// on its constrained bodies (about Bo, in G) and generalized forces on its
// constrained mobilities, whose power is lambda^T G u; the ConstraintSet
// turns those into rows of G with the tree's O(n) J^T.
//
// The forces a constraint applies to the system are -G^T lambda; lambda are
// its multipliers (engine/constraints/ConstraintSet.h).
//
// A constraint is configured before System::buildSystem(), bound to the tree
// there (bind: indices checked, constrained bodies and mobilities recorded),
// and immutable afterwards. Whether it is enabled lives in the State (a
// discrete variable invalidating Instance), so it can be switched at run time.
#include <span>
#include <string>
#include <vector>

#include "engine/state/State.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {

/// What a constraint's equations read: the tree, the State (t, q, u) and the
/// body poses and velocities of the tree's cache (all in G, about Bo). The
/// caller (ConstraintSet) guarantees Position for poses, Velocity for velocities.
class ConstraintContext {
 public:
  ConstraintContext(const MultibodyTree& tree, const State& s)
      : tree_(tree), state_(s), cache_(tree.getCache(s)) {}
  const MultibodyTree& tree() const { return tree_; }
  const State& state() const { return state_; }
  double time() const { return state_.getTime(); }
  const Transform& X_GB(BodyIndex b) const { return cache_.position[b].X_GB; }
  /// The state's body velocity (Velocity stage).
  const SpatialVec& V_GB(BodyIndex b) const { return cache_.velocity[b].V_GB; }

 private:
  const MultibodyTree& tree_;
  const State& state_;
  const TreeCache& cache_;
};

class Constraint {
 public:
  /// Equations per constraint are at most this many (a Weld's six).
  static constexpr int kMaxEquations = 6;

  explicit Constraint(std::string name) : name_(std::move(name)) {}
  virtual ~Constraint() = default;
  Constraint(const Constraint&) = delete;
  Constraint& operator=(const Constraint&) = delete;

  const std::string& getName() const { return name_; }
  /// "Ball", "Weld", ... for messages.
  virtual const char* kindName() const = 0;

  int getNumHolonomicEquations() const { return mp_; }
  int getNumNonholonomicEquations() const { return mv_; }
  int getNumEquations() const { return mp_ + mv_; }

  // Binding (System::buildSystem) ----------------------------------------------
  /// Checks the bodies and coordinates against the finalized tree and records
  /// the constrained bodies and mobilities. Throws std::invalid_argument naming
  /// the constraint. Called once.
  void bind(const MultibodyTree& tree);
  /// Reserves the constraint's State variables (the enabled flag, and a
  /// kind's own through allocateExtra).
  void allocate(StateLayout& layout);
  bool isBound() const { return bound_; }
  /// Bodies whose spatial forces calcGTransposeLambda writes, in that order.
  const std::vector<BodyIndex>& getConstrainedBodies() const { return bodies_; }
  /// Global u indices whose generalized forces calcGTransposeLambda writes.
  const std::vector<int>& getConstrainedMobilities() const { return mobilities_; }

  // Enabled or not, per State (Instance stage) -----------------------------------
  bool isEnabled(const State& s) const;
  /// Backs the State up to Model: the set of active equations changes.
  void setEnabled(State& s, bool enabled) const;
  bool isEnabledByDefault() const { return enabledByDefault_; }
  /// Before buildSystem(): whether new States start with the constraint enabled.
  void setEnabledByDefault(bool enabled);

  // Equations (pure; spans over all bodies / all mobilities) ----------------------
  /// perr, mp values (Position stage).
  virtual void calcPositionErrors(const ConstraintContext& c, std::span<double> perr) const;
  /// verr for body velocities V_GB (all bodies) and the speeds u that produce
  /// them; mp + mv values. With the state's own V and u this is the state's verr.
  virtual void calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec> V_GB,
                                  std::span<const double> u, std::span<double> verr) const = 0;
  /// aerr for body accelerations A_GB and the udot that produce them, at the
  /// state's q and u; mp + mv values.
  virtual void calcAccelerationErrors(const ConstraintContext& c,
                                      std::span<const SpatialVec> A_GB,
                                      std::span<const double> udot,
                                      std::span<double> aerr) const = 0;
  /// G^T lambda (lambda: mp + mv values) as spatial forces on the constrained
  /// bodies (one per getConstrainedBodies() entry, about Bo, in G) and
  /// generalized forces on the constrained mobilities. Overwrites both.
  virtual void calcGTransposeLambda(const ConstraintContext& c, std::span<const double> lambda,
                                    std::span<SpatialVec> F_GB, std::span<double> f) const = 0;
  /// Unit of position equation i, for messages ("m", "rad" or "").
  virtual const char* positionErrorUnit(int /*equation*/) const { return ""; }

  // Projection hooks (CoordinateClamp) ------------------------------------------------
  /// Moves q (a copy of the state's) into an admissible region; true if changed.
  virtual bool clampQ(const ConstraintContext&, Vector& /*q*/) const { return false; }
  /// Changes u (a copy of the state's, at the state's q); true if changed.
  virtual bool clampU(const ConstraintContext&, Vector& /*u*/) const { return false; }

 protected:
  /// For the kinds' constructors.
  void setNumEquations(int holonomic, int nonholonomic);
  /// For bindToTree(): registers a constrained body; returns its slot.
  int addConstrainedBody(BodyIndex b);
  /// Registers the mobilities [uStart, uStart + nu); returns the first slot.
  int addConstrainedMobilities(int uStart, int nu);
  /// The kind's part of bind(): check indices, call the two functions above.
  virtual void bindToTree(const MultibodyTree& tree) = 0;
  virtual void allocateExtra(StateLayout&) {}
  /// Throws std::invalid_argument "<Kind> constraint '<name>': <what>".
  [[noreturn]] void fail(const std::string& what) const;
  /// Checks b is a body of the tree.
  void requireBody(const MultibodyTree& tree, BodyIndex b, const char* role) const;

 private:
  std::string name_;
  int mp_ = 0, mv_ = 0;
  bool bound_ = false;
  bool enabledByDefault_ = true;
  int enabledVariable_ = -1;
  std::vector<BodyIndex> bodies_;
  std::vector<int> mobilities_;
};

}  // namespace sinew
