#include "engine/system/System.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew {

MultibodyTree& System::updTree() {
  if (isBuilt())
    throw std::logic_error("System::updTree: the system is built and its tree is frozen");
  return tree_;
}

void System::addForceElement(std::unique_ptr<ForceElement> element) {
  if (isBuilt())
    throw std::logic_error("System::addForce: cannot add force '" + element->getName() +
                           "'; the system is already built");
  forces_.push_back(std::move(element));
}

void System::addControllerElement(std::unique_ptr<ControllerElement> controller) {
  if (isBuilt())
    throw std::logic_error("System::addController: cannot add controller '" +
                           controller->getName() + "'; the system is already built");
  controllers_.push_back(std::move(controller));
}

void System::buildSystem() {
  if (isBuilt()) throw std::logic_error("System::buildSystem: the system is already built");
  auto layout = std::make_shared<StateLayout>();
  tree_.finalize(*layout);
  for (auto& f : forces_) f->allocate(*layout);
  hooked_ = HookedForces{};
  for (const auto& f : forces_) {
    const ForceElementHooks hooks = f->getHooks();
    if (hooks.realizeInstance) hooked_.instance.push_back(f.get());
    if (hooks.realizeTime) hooked_.time.push_back(f.get());
    if (hooks.realizePosition) hooked_.position.push_back(f.get());
    if (hooks.realizeVelocity) hooked_.velocity.push_back(f.get());
    if (hooks.calcZDot) hooked_.zDot.push_back(f.get());
    if (hooks.realizeReport) hooked_.report.push_back(f.get());
  }
  for (auto& c : controllers_) c->allocate(*layout);
  std::vector<ControlledElement*> controlled;
  for (auto& f : forces_)
    if (auto* element = dynamic_cast<ControlledElement*>(f.get())) controlled.push_back(element);
  const int numControls = static_cast<int>(controlled.size());
  controlsIndex_ =
      layout->addCacheEntry("controls", Stage::Velocity, ControlsCache{Vector::Zero(numControls)});
  for (int i = 0; i < numControls; ++i) controlled[i]->bindControl(i, controlsIndex_);
  controlled_.assign(controlled.begin(), controlled.end());
  AppliedForcesCache applied;
  applied.bodyForces_G.assign(tree_.getNumBodies(), SpatialVec::Zero());
  applied.mobilityForces = Vector::Zero(tree_.nu());
  forcesIndex_ = layout->addCacheEntry("applied forces", Stage::Dynamics, std::move(applied));
  constraints_.build(*this, *layout);
  layout_ = std::move(layout);
}

const StateLayout& System::getLayout() const {
  if (!isBuilt()) throw std::logic_error("System::getLayout: call buildSystem() first");
  return *layout_;
}

State System::makeState() const {
  if (!isBuilt()) throw std::logic_error("System::makeState: call buildSystem() first");
  State s(layout_, reinterpret_cast<std::uintptr_t>(layout_.get()));
  tree_.setDefaultQ(s.updQ());
  return s;
}

void System::requireOwnState(const State& s, const char* caller) const {
  if (!isOwnState(s))
    throw std::invalid_argument(std::string(caller) +
                                ": the State was not made by this System; use System::makeState()");
}

void System::realize(const State& s, Stage stage) const {
  requireOwnState(s, "System::realize");
  while (s.getStage() < stage) {
    const Stage nextStage = next(s.getStage());
    realizeStage(s, nextStage);
    s.advanceTo(nextStage);
  }
}

// The force elements' Position and Velocity hooks see the tree realized to that
// stage (they may ask it for body poses and velocities): the State is marked at
// the stage while they run, and backed up again if one of them throws.
template <class Hooks>
void System::realizeElementsAt(const State& s, Stage stage, Hooks&& hooks) const {
  const Stage previous = s.getStage();
  s.advanceTo(stage);
  try {
    hooks();
  } catch (...) {
    s.backUpTo(previous);
    throw;
  }
}

void System::realizeStage(const State& s, Stage stage) const {
  switch (stage) {
    case Stage::Empty:
    case Stage::Topology:
    case Stage::Model:
      break;
    case Stage::Instance:
      for (const ForceElement* f : hooked_.instance) f->realizeInstance(tree_, s);
      break;
    case Stage::Time:
      for (const ForceElement* f : hooked_.time) f->realizeTime(tree_, s);
      break;
    case Stage::Position:
      tree_.realizePosition(s);
      realizeElementsAt(s, Stage::Position, [&] {
        for (const ForceElement* f : hooked_.position) f->realizePosition(tree_, s);
      });
      break;
    case Stage::Velocity:
      tree_.realizeVelocity(s);
      tree_.calcQDot(s, s.getU(), s.updQDotCache());
      realizeElementsAt(s, Stage::Velocity, [&] {
        for (const ForceElement* f : hooked_.velocity) f->realizeVelocity(tree_, s);
        computeControls(s);
      });
      break;
    case Stage::Dynamics: {
      AppliedForcesCache& applied = s.updCacheEntry(forcesIndex_);
      for (auto& F : applied.bodyForces_G) F.setZero();
      applied.mobilityForces.setZero();
      Vector& zdot = s.updZDotCache();  // some elements write theirs here (ForceAccumulator)
      zdot.setZero();
      ForceAccumulator accumulator{applied.bodyForces_G, applied.mobilityForces, &zdot};
      for (const auto& f : forces_) f->calcForces(tree_, s, accumulator);
      break;
    }
    case Stage::Acceleration: {
      const AppliedForcesCache& applied = s.getCacheEntry(forcesIndex_);
      tree_.realizeAcceleration(s, applied.mobilityForces, applied.bodyForces_G,
                                s.updUDotCache());
      // Constraints: multipliers, then udot from ABA with their forces added.
      if (constraints_.size() > 0)
        constraints_.realizeAcceleration(s, applied.mobilityForces, applied.bodyForces_G);
      Vector& zdot = s.updZDotCache();  // zeroed at Dynamics
      for (const ForceElement* f : hooked_.zDot) f->calcZDot(tree_, s, zdot);
      break;
    }
    case Stage::Report:
      for (const ForceElement* f : hooked_.report) f->realizeReport(tree_, s);
      break;
  }
}

void System::computeControls(const State& s) const {
  if (controlled_.empty()) return;
  Vector& controls = s.updCacheEntry(controlsIndex_).values;
  for (int i = 0; i < getNumControls(); ++i) controls[i] = controlled_[i]->getOwnControl(s);
  for (const auto& c : controllers_) c->addInControls(tree_, s, controls);
  for (int i = 0; i < getNumControls(); ++i) {
    const ControlRange& range = controlled_[i]->getControlRange();
    if (std::isnan(controls[i]))
      throw std::runtime_error("System: the control of '" + controlled_[i]->getName() +
                               "' is NaN at time " + std::to_string(s.getTime()) +
                               " (check the controllers)");
    controls[i] = std::clamp(controls[i], range.min, range.max);
  }
}

const Vector& System::getControls(const State& s) const {
  s.requireStage(Stage::Velocity, "System::getControls");
  return s.getCacheEntry(controlsIndex_).values;
}

const AppliedForcesCache& System::getAppliedForces(const State& s) const {
  s.requireStage(Stage::Dynamics, "System::getAppliedForces");
  return s.getCacheEntry(forcesIndex_);
}

double System::calcPotentialEnergy(const State& s) const {
  s.requireStage(Stage::Position, "System::calcPotentialEnergy");
  double pe = 0;
  for (const auto& f : forces_) pe += f->calcPotentialEnergy(tree_, s);
  return pe;
}

// Constraints (engine/constraints/ConstraintSet does the work) -------------------

int System::getNumConstraints() const { return constraints_.size(); }

ProjectionResult System::projectQ(State& s, double tolerance, Vector* qErrorEstimate,
                                  double projectionLimit) const {
  requireOwnState(s, "System::projectQ");
  return constraints_.projectQ(s, tolerance, qErrorEstimate, projectionLimit);
}

ProjectionResult System::projectU(State& s, double tolerance, Vector* uErrorEstimate,
                                  double projectionLimit) const {
  requireOwnState(s, "System::projectU");
  return constraints_.projectU(s, tolerance, uErrorEstimate, projectionLimit);
}

void System::assemble(State& s, double tolerance) const {
  requireOwnState(s, "System::assemble");
  constraints_.assemble(s, tolerance);
}

}  // namespace sinew
