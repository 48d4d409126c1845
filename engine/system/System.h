#pragma once
// A System: the matter subsystem (the multibody tree), force elements and
// controllers.
// Build it, call buildSystem() (realizes Topology: the structure is frozen and
// every State layout fixed), then make States and realize them. A built
// System is const: many States can be realized on many threads at once.
#include <limits>
#include <memory>
#include <vector>

#include "engine/constraints/ConstraintSet.h"
#include "engine/controls/ControlledElement.h"
#include "engine/controls/ControllerElement.h"
#include "engine/system/ForceElement.h"

namespace sinew {

/// Dynamics-stage results: the total applied forces.
struct AppliedForcesCache {
  std::vector<SpatialVec> bodyForces_G;
  Vector mobilityForces;
};

class System {
 public:
  System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  MultibodyTree& updTree();
  const MultibodyTree& getTree() const { return tree_; }

  /// Adds a force element; the System owns it. Returns a reference that stays valid.
  template <class F>
  F& addForce(std::unique_ptr<F> element) {
    F& ref = *element;
    addForceElement(std::move(element));
    return ref;
  }
  template <class F, class... Args>
  F& addForce(Args&&... args) {
    return addForce(std::make_unique<F>(std::forward<Args>(args)...));
  }
  int getNumForces() const { return static_cast<int>(forces_.size()); }
  const ForceElement& getForce(int i) const { return *forces_.at(i); }

  /// Adds a controller; the System owns it (engine/controls/ControllerElement.h).
  template <class C>
  C& addController(std::unique_ptr<C> controller) {
    C& ref = *controller;
    addControllerElement(std::move(controller));
    return ref;
  }
  int getNumControllers() const { return static_cast<int>(controllers_.size()); }
  const ControllerElement& getController(int i) const { return *controllers_.at(i); }
  /// The controlled elements in control-index order (after buildSystem).
  int getNumControls() const { return static_cast<int>(controlled_.size()); }
  const ControlledElement& getControlledElement(int controlIndex) const {
    return *controlled_.at(controlIndex);
  }
  /// Every control, clamped (Velocity stage).
  const Vector& getControls(const State& s) const;

  /// Realizes Topology: freezes the tree and the force set, fixes the layout.
  void buildSystem();
  bool isBuilt() const { return layout_ != nullptr; }
  const StateLayout& getLayout() const;

  /// A new State at its defaults (default q, zero u, default z), at stage Model.
  State makeState() const;
  /// Computes every stage up to `stage` that is not already valid.
  void realize(const State& s, Stage stage) const;

  const AppliedForcesCache& getAppliedForces(const State& s) const;
  double calcPotentialEnergy(const State& s) const;
  double calcKineticEnergy(const State& s) const { return tree_.calcKineticEnergy(s); }
  double calcEnergy(const State& s) const { return calcKineticEnergy(s) + calcPotentialEnergy(s); }

  // Constraints (engine/constraints) ------------------------------------------
  /// Adds a constraint (Ball, Weld, ..., CoordinateLock, CoordinateClamp); the
  /// System owns it. Returns a reference that stays valid. Names are unique.
  template <class C>
  C& addConstraint(std::unique_ptr<C> constraint) {
    C& ref = *constraint;
    constraints_.add(std::move(constraint));
    return ref;
  }
  template <class C, class... Args>
  C& addConstraint(Args&&... args) {
    return addConstraint(std::make_unique<C>(std::forward<Args>(args)...));
  }
  /// Number of constraints (clamps included); 0 means projection only
  /// normalizes quaternions.
  int getNumConstraints() const;
  const Constraint& getConstraint(int i) const { return constraints_.get(i); }
  /// Equations, errors, Jacobian, multipliers and constraint forces per State.
  const ConstraintSet& getConstraints() const { return constraints_; }
  /// Projects q onto the position constraints when their RMS error (unit
  /// weights) exceeds `tolerance`, with the minimum-norm correction (Newton, at
  /// most 20 iterations, aiming at 0.1 tolerance; q restored and converged =
  /// false when it fails, or at once when the error exceeds projectionLimit);
  /// clamps coordinates; when it projected, also removes the constraint-normal
  /// part of `qErrorEstimate` (if non-empty). Quaternions are normalized. On
  /// return s is realized to Position. (engine/constraints/ConstraintSet.h.)
  ProjectionResult projectQ(State& s, double tolerance, Vector* qErrorEstimate = nullptr,
                            double projectionLimit = kNoProjectionLimit) const;
  /// The same for u onto the velocity constraints (holonomic and nonholonomic),
  /// with the correction of least relative size (D = diag(max(|u_i|, 1))). On
  /// return s is realized to Velocity.
  ProjectionResult projectU(State& s, double tolerance, Vector* uErrorEstimate = nullptr,
                            double projectionLimit = kNoProjectionLimit) const;
  static constexpr double kNoProjectionLimit = std::numeric_limits<double>::infinity();
  /// Brings s's q (a guess) onto the position constraints (RMS error <=
  /// tolerance) with the smallest change (damped minimum-norm Newton, at most 50
  /// iterations, stepping once off a guess where it stalls at the start, then
  /// Gauss-Newton toward the nearest assembled q), then
  /// projects u. Throws std::runtime_error naming the constraint with the
  /// largest residual when it cannot (q is then restored).
  void assemble(State& s, double tolerance = 1e-10) const;

  /// Throws std::invalid_argument when `s` was not made by this System.
  void requireOwnState(const State& s, const char* caller) const;
  /// Whether `s` was made by this System.
  bool isOwnState(const State& s) const {
    return isBuilt() && s.systemId() == reinterpret_cast<std::uintptr_t>(layout_.get());
  }

 private:
  void addForceElement(std::unique_ptr<ForceElement> element);
  void addControllerElement(std::unique_ptr<ControllerElement> controller);
  void realizeStage(const State& s, Stage stage) const;
  template <class Hooks>
  void realizeElementsAt(const State& s, Stage stage, Hooks&& hooks) const;
  void computeControls(const State& s) const;

  /// The force elements whose optional hook runs at each stage (getHooks()).
  struct HookedForces {
    std::vector<const ForceElement*> instance, time, position, velocity, zDot, report;
  };

  MultibodyTree tree_;
  std::vector<std::unique_ptr<ForceElement>> forces_;
  HookedForces hooked_;
  std::vector<std::unique_ptr<ControllerElement>> controllers_;
  std::vector<const ControlledElement*> controlled_;
  CacheIndex<ControlsCache> controlsIndex_;
  std::shared_ptr<const StateLayout> layout_;
  CacheIndex<AppliedForcesCache> forcesIndex_;
  ConstraintSet constraints_;
};

}  // namespace sinew
