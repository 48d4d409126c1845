#include "engine/constraints/CoordinateCouplerConstraint.h"

#include <algorithm>
#include <sstream>

namespace sinew {

CoordinateCouplerConstraint::CoordinateCouplerConstraint(std::string name,
                                                         std::shared_ptr<const Function> f,
                                                         std::vector<CoordinateId> independent,
                                                         CoordinateId dependent)
    : Constraint(std::move(name)), f_(std::move(f)), independentIds_(std::move(independent)),
      dependentId_(dependent) {
  setNumEquations(1, 0);
  if (!f_) fail("needs a function; got none");
  const int k = numIndependent();
  if (k < 1 || k > kMaxIndependent) {
    std::ostringstream out;
    out << "needs 1 to " << kMaxIndependent << " independent coordinates; got " << k;
    fail(out.str());
  }
  if (f_->argumentSize() != k) {
    std::ostringstream out;
    out << "has a " << f_->typeName() << " of " << f_->argumentSize() << " arguments; got " << k
        << " independent coordinates, expected one argument per coordinate";
    fail(out.str());
  }
  if (f_->maxDerivativeOrder() < 2) {
    std::ostringstream out;
    out << "needs a function with derivatives to order 2; its " << f_->typeName()
        << " has order " << f_->maxDerivativeOrder();
    fail(out.str());
  }
}

void CoordinateCouplerConstraint::bindToTree(const MultibodyTree& tree) {
  auto bindOne = [&](const CoordinateId& id) {
    CoordinateRef r = bindCoordinate(tree, id.body, id.whichQ, getName(), kindName());
    r.slot = addConstrainedMobilities(r.uStart, r.nu);
    return r;
  };
  dependent_ = bindOne(dependentId_);
  independent_.clear();
  for (const CoordinateId& id : independentIds_) {
    independent_.push_back(bindOne(id));
    if (independent_.back().qIndex == dependent_.qIndex)
      fail("uses coordinate " + std::to_string(id.whichQ) + " of body '" +
           tree.getBody(id.body).name + "' as both dependent and independent");
  }
}

void CoordinateCouplerConstraint::evaluate(const ConstraintContext& c, double* x,
                                           double* gradient) const {
  const int k = numIndependent();
  for (int j = 0; j < k; ++j) x[j] = coordinateValue(c, independent_[j]);
  if (!gradient) return;
  for (int j = 0; j < k; ++j) {
    const int component[1] = {j};
    gradient[j] = f_->calcDerivative(component, std::span<const double>(x, k));
  }
}

void CoordinateCouplerConstraint::calcPositionErrors(const ConstraintContext& c,
                                                     std::span<double> perr) const {
  double x[kMaxIndependent];
  evaluate(c, x, nullptr);
  perr[0] = coordinateValue(c, dependent_) -
            f_->calcValue(std::span<const double>(x, numIndependent()));
}

void CoordinateCouplerConstraint::calcVelocityErrors(const ConstraintContext& c,
                                                     std::span<const SpatialVec>,
                                                     std::span<const double> u,
                                                     std::span<double> verr) const {
  double x[kMaxIndependent], gradient[kMaxIndependent];
  evaluate(c, x, gradient);
  double v = coordinateRate(c, dependent_, u);
  for (int j = 0; j < numIndependent(); ++j)
    v -= gradient[j] * coordinateRate(c, independent_[j], u);
  verr[0] = v;
}

void CoordinateCouplerConstraint::calcAccelerationErrors(const ConstraintContext& c,
                                                         std::span<const SpatialVec>,
                                                         std::span<const double> udot,
                                                         std::span<double> aerr) const {
  const int k = numIndependent();
  double x[kMaxIndependent], gradient[kMaxIndependent], qdot[kMaxIndependent];
  evaluate(c, x, gradient);
  const std::span<const double> u(c.state().getU().data(), c.state().getU().size());
  double a = coordinateSecondRate(c, dependent_, udot);
  for (int j = 0; j < k; ++j) {
    qdot[j] = coordinateRate(c, independent_[j], u);
    a -= gradient[j] * coordinateSecondRate(c, independent_[j], udot);
  }
  for (int j = 0; j < k; ++j)
    for (int l = 0; l < k; ++l) {
      const int components[2] = {j, l};
      a -= f_->calcDerivative(components, std::span<const double>(x, k)) * qdot[j] * qdot[l];
    }
  aerr[0] = a;
}

void CoordinateCouplerConstraint::calcGTransposeLambda(const ConstraintContext& c,
                                                       std::span<const double> lambda,
                                                       std::span<SpatialVec>,
                                                       std::span<double> f) const {
  std::fill(f.begin(), f.end(), 0.0);
  double x[kMaxIndependent], gradient[kMaxIndependent];
  evaluate(c, x, gradient);
  addInCoordinateForce(c, dependent_, lambda[0], f);
  for (int j = 0; j < numIndependent(); ++j)
    addInCoordinateForce(c, independent_[j], -gradient[j] * lambda[0], f);
}

}  // namespace sinew
