#pragma once
// A Thelen 2003 muscle as an engine force element: excitation (its control) ->
// activation -> fiber and tendon -> tension along its GeometryPath.
//
// State variables (z), named "<statePrefix>activation" and
// "<statePrefix>fiber_length" (the model layer passes "/forceset/<muscle>/",
// so states tables carry OpenSim 4's labels):
//   da/dt  = Thelen2003Model::calcActivationRate(excitation, a)
//   dlM/dt = the fiber velocity from the inverted force-velocity curve.
// Per evaluation, once: the path's active points and length at Position, and at
// Dynamics the muscle's tendon force and fiber velocity (Thelen2003Dynamics; they
// depend on z, which changes without invalidating Velocity), the force applied
// along the path, and da/dt and dlM/dt, written into the System's zdot there.
// Neither needs the path's lengthening speed, nor the fiber
// forces, pennation angle, ... of the full Thelen2003Result: those are for
// reporting, computed when first asked for (getPathLengtheningSpeed,
// getMuscleResult) and kept until the State changes. Nothing allocates after the
// State exists (the path workspace lives in the State's cache).
#include "engine/controls/ControlledElement.h"
#include "muscle/GeometryPath.h"
#include "muscle/Thelen2003Model.h"

namespace sinew {

/// What one muscle evaluation leaves in the State's cache.
struct MuscleEvaluation {
  PathWorkspace path;
  double pathLength = 0;      ///< Position stage
  Thelen2003Dynamics muscle;  ///< Dynamics stage
};

class Thelen2003MuscleElement : public ControlledElement {
 public:
  struct Defaults {
    double activation = 0.05;
    double fiberLength = 0.1;
  };
  /// `tree` holds every body already; it must be the tree of the System the element
  /// is added to (the path's coordinates are resolved on it when the System is built).
  Thelen2003MuscleElement(std::string name, ControlRange range, const MultibodyTree& tree,
                          GeometryPath path, Thelen2003Model model, std::string statePrefix,
                          Defaults defaults);

  void allocate(StateLayout& layout) override;
  void realizePosition(const MultibodyTree& tree, const State& s) const override;
  /// Adds the tension along the path and, inside the System, writes da/dt and dlM/dt.
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  /// The same derivatives (Dynamics stage), for callers outside the System's walk.
  void calcZDot(const MultibodyTree& tree, const State& s, Vector& zdot) const override;
  ForceElementHooks getHooks() const override {
    return {.realizeInstance = false, .realizeTime = false, .realizePosition = true,
            .realizeVelocity = false, .calcZDot = false, .realizeReport = false};
  }

  const GeometryPath& getPath() const { return path_; }
  const Thelen2003Model& getModel() const { return model_; }
  int getActivationIndex() const { return activationIndex_; }    ///< into z
  int getFiberLengthIndex() const { return fiberLengthIndex_; }  ///< into z

  double getActivation(const State& s) const { return s.getZ()[activationIndex_]; }
  double getFiberLength(const State& s) const { return s.getZ()[fiberLengthIndex_]; }
  /// Each backs s up to Position (z changed).
  void setActivation(State& s, double activation) const;
  void setFiberLength(State& s, double fiberLength) const;

  /// The cached evaluation (Dynamics stage; the path length from Position).
  const MuscleEvaluation& getEvaluation(const State& s) const;
  /// Every muscle quantity at the State (Dynamics stage; stiffnesses not computed:
  /// 0), computed on the first call and cached until the State backs up below Dynamics.
  const Thelen2003Result& getMuscleResult(const State& s) const;
  /// The path's length (Position stage) and lengthening speed (Velocity stage;
  /// computed on the first call and cached until the State backs up below Velocity).
  double getPathLength(const State& s) const;
  double getPathLengtheningSpeed(const State& s) const;
  /// Moment arms r = -dL/dq about every mobility (Position stage; uses the cache's
  /// workspace, allocates nothing).
  const Vector& calcMomentArms(const MultibodyTree& tree, const State& s) const;

  /// Sets the fiber length so that the tendon and fiber forces balance at the
  /// State's activation, path length and lengthening speed
  /// (Thelen2003Model::calcEquilibrium). Throws std::runtime_error naming the
  /// muscle and the values when no equilibrium exists.
  Thelen2003Model::Equilibrium equilibrate(const MultibodyTree& tree, State& s) const;

 private:
  void writeZDot(const State& s, const MuscleEvaluation& e, Vector& zdot) const;

  GeometryPath path_;
  Thelen2003Model model_;
  std::string statePrefix_;
  Defaults defaults_;
  const MultibodyTree* tree_;
  int activationIndex_ = -1, fiberLengthIndex_ = -1;
  CacheIndex<MuscleEvaluation> evaluation_;
  CacheIndex<double> lengtheningSpeed_;  ///< lazily evaluated (getPathLengtheningSpeed)
  CacheIndex<Thelen2003Result> result_;  ///< lazily evaluated (getMuscleResult)
};

}  // namespace sinew
