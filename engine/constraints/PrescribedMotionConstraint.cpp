#include "engine/constraints/PrescribedMotionConstraint.h"

#include <algorithm>
#include <sstream>

namespace sinew {

PrescribedMotionConstraint::PrescribedMotionConstraint(std::string name,
                                                       std::shared_ptr<const Function> f,
                                                       BodyIndex body, int whichQ)
    : Constraint(std::move(name)), f_(std::move(f)), body_(body), whichQ_(whichQ) {
  setNumEquations(1, 0);
  if (!f_) fail("needs a function of time; got none");
  if (f_->argumentSize() != 1) {
    std::ostringstream out;
    out << "needs a function of time alone; its " << f_->typeName() << " takes "
        << f_->argumentSize() << " arguments, expected 1";
    fail(out.str());
  }
  if (f_->maxDerivativeOrder() < 2) {
    std::ostringstream out;
    out << "needs a function with derivatives to order 2; its " << f_->typeName()
        << " has order " << f_->maxDerivativeOrder();
    fail(out.str());
  }
}

void PrescribedMotionConstraint::bindToTree(const MultibodyTree& tree) {
  coordinate_ = bindCoordinate(tree, body_, whichQ_, getName(), kindName());
  coordinate_.slot = addConstrainedMobilities(coordinate_.uStart, coordinate_.nu);
}

double PrescribedMotionConstraint::derivative(int order, double t) const {
  const int components[2] = {0, 0};
  return f_->calcDerivative(std::span<const int>(components, order),
                            std::span<const double>(&t, 1));
}

void PrescribedMotionConstraint::calcPositionErrors(const ConstraintContext& c,
                                                    std::span<double> perr) const {
  const double t = c.time();
  perr[0] = coordinateValue(c, coordinate_) - f_->calcValue(std::span<const double>(&t, 1));
}

void PrescribedMotionConstraint::calcVelocityErrors(const ConstraintContext& c,
                                                    std::span<const SpatialVec>,
                                                    std::span<const double> u,
                                                    std::span<double> verr) const {
  verr[0] = coordinateRate(c, coordinate_, u) - derivative(1, c.time());
}

void PrescribedMotionConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                                        std::span<const SpatialVec>,
                                                        std::span<const double> udot,
                                                        std::span<double> aerr) const {
  aerr[0] = coordinateSecondRate(c, coordinate_, udot) - derivative(2, c.time());
}

void PrescribedMotionConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                                      std::span<const double> lambda,
                                                      std::span<SpatialVec>,
                                                      std::span<double> f) const {
  std::fill(f.begin(), f.end(), 0.0);
  addInCoordinateForce(c, coordinate_, lambda[0], f);
}

}  // namespace sinew
