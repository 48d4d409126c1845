#include "engine/constraints/CoordinateLock.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sinew {

CoordinateLock::CoordinateLock(std::string name, BodyIndex body, int whichQ, double defaultValue,
                               bool lockedByDefault)
    : Constraint(std::move(name)), body_(body), whichQ_(whichQ), defaultValue_(defaultValue) {
  setNumEquations(1, 0);
  setEnabledByDefault(lockedByDefault);
  if (!std::isfinite(defaultValue)) {
    std::ostringstream out;
    out << "needs a finite default value; got " << defaultValue;
    fail(out.str());
  }
}

void CoordinateLock::bindToTree(const MultibodyTree& tree) {
  coordinate_ = bindCoordinate(tree, body_, whichQ_, getName(), kindName());
  coordinate_.slot = addConstrainedMobilities(coordinate_.uStart, coordinate_.nu);
}

void CoordinateLock::allocateExtra(StateLayout& layout) {
  DiscreteVariableInfo info;
  info.name = getName() + "/value";
  info.invalidates = Stage::Position;
  info.defaultValue = Vector::Constant(1, defaultValue_);
  valueVariable_ = layout.addDiscreteVariable(std::move(info));
}

void CoordinateLock::requireBuilt() const {
  if (valueVariable_ < 0)
    fail("is not part of a built System; add it with System::addConstraint and build first");
}

double CoordinateLock::getLockedValue(const State& s) const {
  requireBuilt();
  return s.getDiscreteVariable(valueVariable_)[0];
}

void CoordinateLock::lock(State& s) const {
  requireBuilt();
  lock(s, s.getQ()[coordinate_.qIndex]);
}

void CoordinateLock::lock(State& s, double value) const {
  requireBuilt();
  if (!std::isfinite(value)) {
    std::ostringstream out;
    out << "cannot lock at a non-finite value; got " << value;
    fail(out.str());
  }
  if (getLockedValue(s) != value) s.updDiscreteVariable(valueVariable_)[0] = value;
  setEnabled(s, true);
}

void CoordinateLock::calcPositionErrors(const ConstraintContext& c,
                                        std::span<double> perr) const {
  perr[0] = coordinateValue(c, coordinate_) - getLockedValue(c.state());
}

void CoordinateLock::calcVelocityErrors(const ConstraintContext& c, std::span<const SpatialVec>,
                                        std::span<const double> u,
                                        std::span<double> verr) const {
  verr[0] = coordinateRate(c, coordinate_, u);
}

void CoordinateLock::calcAccelerationErrors(const ConstraintContext& c,
                                            std::span<const SpatialVec>,
                                            std::span<const double> udot,
                                            std::span<double> aerr) const {
  aerr[0] = coordinateSecondRate(c, coordinate_, udot);
}

void CoordinateLock::calcGTransposeLambda(const ConstraintContext& c,
                                          std::span<const double> lambda,
                                          std::span<SpatialVec>, std::span<double> f) const {
  std::fill(f.begin(), f.end(), 0.0);
  addInCoordinateForce(c, coordinate_, lambda[0], f);
}

}  // namespace sinew
