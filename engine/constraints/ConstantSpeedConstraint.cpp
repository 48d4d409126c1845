#include "engine/constraints/ConstantSpeedConstraint.h"

#include <cmath>
#include <sstream>

namespace sinew {

ConstantSpeedConstraint::ConstantSpeedConstraint(std::string name, BodyIndex body, int whichU,
                                                 double speed)
    : Constraint(std::move(name)), body_(body), whichU_(whichU), speed_(speed) {
  setNumEquations(0, 1);
  if (!std::isfinite(speed)) {
    std::ostringstream out;
    out << "needs a finite speed; got " << speed;
    fail(out.str());
  }
}

void ConstantSpeedConstraint::bindToTree(const MultibodyTree& tree) {
  if (body_.value <= 0 || body_.value >= tree.getNumBodies()) {
    std::ostringstream out;
    out << "has an unknown body index " << body_.value << "; expected 1 to "
        << tree.getNumBodies() - 1 << " (ground has no speeds)";
    fail(out.str());
  }
  const Body& b = tree.getBody(body_);
  if (whichU_ < 0 || whichU_ >= b.nu) {
    std::ostringstream out;
    out << "refers to speed " << whichU_ << " of body '" << b.name << "', whose "
        << mobilizerKindName(b.mobilizer) << " mobilizer has " << b.nu
        << " speeds; expected 0 to " << b.nu - 1;
    fail(out.str());
  }
  uIndex_ = b.uStart + whichU_;
  addConstrainedMobilities(uIndex_, 1);
}

void ConstantSpeedConstraint::calcVelocityErrors(const ConstraintContext&,
                                                 std::span<const SpatialVec>,
                                                 std::span<const double> u,
                                                 std::span<double> verr) const {
  verr[0] = u[uIndex_] - speed_;
}

void ConstantSpeedConstraint::calcAccelerationErrors(const ConstraintContext&,
                                                     std::span<const SpatialVec>,
                                                     std::span<const double> udot,
                                                     std::span<double> aerr) const {
  aerr[0] = udot[uIndex_];
}

void ConstantSpeedConstraint::calcGTransposeLambda(const ConstraintContext&,
                                                   std::span<const double> lambda,
                                                   std::span<SpatialVec>,
                                                   std::span<double> f) const {
  f[0] = lambda[0];
}

}  // namespace sinew
