#pragma once
// A force element (guide 5.7.2's force subsystems): it may allocate state
// variables, discrete variables, instance parameters and cache entries in
// every State when the System is built, and adds body spatial forces and
// mobility forces at the Dynamics stage. Elements are immutable once the
// System is built: everything that varies lives in the State.
#include <string>
#include <vector>

#include "engine/state/State.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {

/// Where a force element writes its forces at the Dynamics stage.
struct ForceAccumulator {
  std::vector<SpatialVec>& bodyForces_G;  ///< per body, about Bo, in G
  Vector& mobilityForces;                 ///< per mobility (size nu)
  /// The State's zdot, zeroed, during the System's Dynamics stage (null elsewhere):
  /// an element whose z derivatives need nothing past Dynamics (a muscle's) may
  /// write them here and declare no calcZDot hook, saving a second visit.
  Vector* zdot = nullptr;
};

/// Which of a force element's optional hooks do work (calcForces always runs).
/// The System calls an element's hook only where it says so, so an element that
/// declares no work at a stage costs nothing there.
struct ForceElementHooks {
  bool realizeInstance = true, realizeTime = true, realizePosition = true,
       realizeVelocity = true, calcZDot = true, realizeReport = true;
  /// For an element that only adds forces.
  static constexpr ForceElementHooks none() { return {false, false, false, false, false, false}; }
};

class ForceElement {
 public:
  explicit ForceElement(std::string name) : name_(std::move(name)) {}
  virtual ~ForceElement() = default;
  const std::string& getName() const { return name_; }

  /// Topology: reserve this element's variables and cache entries.
  virtual void allocate(StateLayout&) {}
  /// The hooks below that this element implements (read once, by buildSystem).
  /// Default: all; an element overriding a hook must not declare it false, except
  /// calcZDot when calcForces writes the same derivatives into ForceAccumulator::zdot.
  virtual ForceElementHooks getHooks() const { return {}; }
  virtual void realizeInstance(const MultibodyTree&, const State&) const {}
  virtual void realizeTime(const MultibodyTree&, const State&) const {}
  /// Position and Velocity: the tree is realized to that stage (and the State
  /// says so) when these run; cache what the later stages reuse.
  virtual void realizePosition(const MultibodyTree&, const State&) const {}
  virtual void realizeVelocity(const MultibodyTree&, const State&) const {}
  /// Dynamics: add this element's forces.
  virtual void calcForces(const MultibodyTree& tree, const State& s,
                          ForceAccumulator& forces) const = 0;
  /// Position stage: stored energy (0 for dissipative or non-conservative elements).
  virtual double calcPotentialEnergy(const MultibodyTree&, const State&) const { return 0; }
  /// Acceleration: time derivatives of this element's z variables (written into zdot).
  virtual void calcZDot(const MultibodyTree&, const State&, Vector& /*zdot*/) const {}
  virtual void realizeReport(const MultibodyTree&, const State&) const {}

 private:
  std::string name_;
};

}  // namespace sinew
