#include "engine/forces/MobilitySpringDamper.h"

#include <sstream>
#include <stdexcept>

namespace sinew {
namespace {

void requireMobility(const MultibodyTree& tree, BodyIndex body, int mobility,
                     const std::string& name, bool needCoordinate) {
  if (body.value <= 0 || body.value >= tree.getNumBodies()) {
    std::ostringstream out;
    out << name << ": body index " << body.value << " is not a mobilized body; expected 1 to "
        << tree.getNumBodies() - 1;
    throw std::invalid_argument(out.str());
  }
  const Body& b = tree.getBody(body);
  if (mobility < 0 || mobility >= b.nu) {
    std::ostringstream out;
    out << name << ": body '" << b.name << "' has " << b.nu << " mobilities; got mobility "
        << mobility;
    throw std::invalid_argument(out.str());
  }
  if (needCoordinate && b.nq != b.nu) {
    throw std::invalid_argument(name + ": the " + mobilizerKindName(b.mobilizer) +
                                " mobilizer of body '" + b.name +
                                "' has nq != nu; a coordinate spring needs q = u");
  }
}

}  // namespace

LinearMobilitySpring::LinearMobilitySpring(const MultibodyTree& tree, BodyIndex body,
                                           int mobility, double stiffness, double restValue,
                                           std::string name)
    : ForceElement(std::move(name)), defaultStiffness_(stiffness), defaultRest_(restValue) {
  requireMobility(tree, body, mobility, getName(), true);
  const Body& b = tree.getBody(body);
  qIndex_ = b.qStart + mobility;
  uIndex_ = b.uStart + mobility;
}

void LinearMobilitySpring::allocate(StateLayout& layout) {
  stiffnessIndex_ = layout.addInstanceParameter(getName() + "/stiffness", defaultStiffness_);
  restIndex_ = layout.addInstanceParameter(getName() + "/rest_value", defaultRest_);
}

void LinearMobilitySpring::calcForces(const MultibodyTree&, const State& s,
                                      ForceAccumulator& forces) const {
  forces.mobilityForces[uIndex_] -= getStiffness(s) * (s.getQ()[qIndex_] - getRestValue(s));
}

double LinearMobilitySpring::calcPotentialEnergy(const MultibodyTree&, const State& s) const {
  const double stretch = s.getQ()[qIndex_] - getRestValue(s);
  return 0.5 * getStiffness(s) * stretch * stretch;
}

LinearMobilityDamper::LinearMobilityDamper(const MultibodyTree& tree, BodyIndex body,
                                           int mobility, double damping, std::string name)
    : ForceElement(std::move(name)), defaultDamping_(damping) {
  requireMobility(tree, body, mobility, getName(), false);
  uIndex_ = tree.getBody(body).uStart + mobility;
}

void LinearMobilityDamper::allocate(StateLayout& layout) {
  dampingIndex_ = layout.addInstanceParameter(getName() + "/damping", defaultDamping_);
}

void LinearMobilityDamper::calcForces(const MultibodyTree&, const State& s,
                                      ForceAccumulator& forces) const {
  forces.mobilityForces[uIndex_] -= getDamping(s) * s.getU()[uIndex_];
}

}  // namespace sinew
