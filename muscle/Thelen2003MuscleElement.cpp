#include "muscle/Thelen2003MuscleElement.h"

#include <cmath>
#include <stdexcept>

namespace sinew {

Thelen2003MuscleElement::Thelen2003MuscleElement(std::string name, ControlRange range,
                                                 const MultibodyTree& tree, GeometryPath path,
                                                 Thelen2003Model model, std::string statePrefix,
                                                 Defaults defaults)
    : ControlledElement(std::move(name), range),
      path_(std::move(path)),
      model_(std::move(model)),
      statePrefix_(std::move(statePrefix)),
      defaults_(defaults),
      tree_(&tree) {}

void Thelen2003MuscleElement::allocate(StateLayout& layout) {
  ControlledElement::allocate(layout);
  activationIndex_ = layout.addZ(statePrefix_ + "activation", defaults_.activation);
  fiberLengthIndex_ = layout.addZ(statePrefix_ + "fiber_length", defaults_.fiberLength);
  path_.resolveCoordinates(*tree_);  // the tree is finalized now
  MuscleEvaluation prototype;
  prototype.path = path_.makeWorkspace(*tree_);
  evaluation_ = layout.addCacheEntry(getName() + " evaluation", Stage::Position,
                                     std::move(prototype));
  lengtheningSpeed_ =
      layout.addCacheEntry(getName() + " path lengthening speed", Stage::Velocity, 0.0);
  result_ = layout.addCacheEntry(getName() + " result", Stage::Dynamics, Thelen2003Result{});
}

void Thelen2003MuscleElement::realizePosition(const MultibodyTree& tree, const State& s) const {
  MuscleEvaluation& e = s.updCacheEntry(evaluation_);
  if (path_.hasFixedRoute()) {  // the workspace is the path's own: nothing to check
    e.pathLength = path_.locateFixed(tree.getCache(s).position, e.path);
    return;
  }
  path_.findActivePoints(tree, s, e.path);
  e.pathLength = path_.calcLengthOfActive(e.path);
}

inline void Thelen2003MuscleElement::writeZDot(const State& s, const MuscleEvaluation& e,
                                               Vector& zdot) const {
  zdot[activationIndex_] = model_.calcActivationRate(getControl(s), getActivation(s));
  zdot[fiberLengthIndex_] = e.muscle.fiberVelocity;
}

void Thelen2003MuscleElement::calcForces(const MultibodyTree& tree, const State& s,
                                         ForceAccumulator& f) const {
  // The muscle depends on z (activation, fiber length), which a State may change
  // without leaving Velocity: it is evaluated here, at Dynamics.
  MuscleEvaluation& e = s.updCacheEntry(evaluation_);
  e.muscle = model_.calcDynamics(getActivation(s), getFiberLength(s), e.pathLength);
  path_.addInTensionOfActive(tree, s, e.muscle.tendonForce, e.path, f);
  if (f.zdot) writeZDot(s, e, *f.zdot);
}

void Thelen2003MuscleElement::calcZDot(const MultibodyTree&, const State& s, Vector& zdot) const {
  s.requireStage(Stage::Dynamics, "Thelen2003MuscleElement::calcZDot");
  writeZDot(s, s.getCacheEntry(evaluation_), zdot);
}

void Thelen2003MuscleElement::setActivation(State& s, double activation) const {
  if (!std::isfinite(activation))
    throw std::invalid_argument("muscle '" + getName() + "': activation must be finite");
  s.updZ()[activationIndex_] = activation;
}

void Thelen2003MuscleElement::setFiberLength(State& s, double fiberLength) const {
  if (!std::isfinite(fiberLength) || fiberLength < 0)
    throw std::invalid_argument("muscle '" + getName() +
                                "': fiber length must be finite and not negative, got " +
                                std::to_string(fiberLength));
  s.updZ()[fiberLengthIndex_] = fiberLength;
}

const MuscleEvaluation& Thelen2003MuscleElement::getEvaluation(const State& s) const {
  s.requireStage(Stage::Dynamics, "Thelen2003MuscleElement::getEvaluation");
  return s.getCacheEntry(evaluation_);
}

const Thelen2003Result& Thelen2003MuscleElement::getMuscleResult(const State& s) const {
  s.requireStage(Stage::Dynamics, "Thelen2003MuscleElement::getMuscleResult");
  Thelen2003Result& result = s.updCacheEntry(result_);
  if (!s.isCacheEntryValid(result_)) {
    const MuscleEvaluation& e = s.getCacheEntry(evaluation_);
    model_.calc(getActivation(s), getFiberLength(s), e.pathLength, getPathLengtheningSpeed(s),
                result, /*withStiffness=*/false);
    s.markCacheEntryValid(result_);
  }
  return result;
}

double Thelen2003MuscleElement::getPathLength(const State& s) const {
  s.requireStage(Stage::Position, "Thelen2003MuscleElement::getPathLength");
  return s.getCacheEntry(evaluation_).pathLength;
}

double Thelen2003MuscleElement::getPathLengtheningSpeed(const State& s) const {
  s.requireStage(Stage::Velocity, "Thelen2003MuscleElement::getPathLengtheningSpeed");
  double& speed = s.updCacheEntry(lengtheningSpeed_);
  if (!s.isCacheEntryValid(lengtheningSpeed_)) {
    speed = path_.calcLengtheningSpeedOfActive(*tree_, s, s.getCacheEntry(evaluation_).path);
    s.markCacheEntryValid(lengtheningSpeed_);
  }
  return speed;
}

const Vector& Thelen2003MuscleElement::calcMomentArms(const MultibodyTree& tree,
                                                      const State& s) const {
  s.requireStage(Stage::Position, "Thelen2003MuscleElement::calcMomentArms");
  MuscleEvaluation& e = s.updCacheEntry(evaluation_);
  return path_.calcMomentArms(tree, s, e.path);
}

Thelen2003Model::Equilibrium Thelen2003MuscleElement::equilibrate(const MultibodyTree&,
                                                                  State& s) const {
  const Thelen2003Model::Equilibrium eq = model_.calcEquilibrium(
      getActivation(s), getPathLength(s), getPathLengtheningSpeed(s));
  setFiberLength(s, eq.fiberLength);
  return eq;
}

}  // namespace sinew
