#include "engine/forces/TwoPointLinearSpring.h"

#include <sstream>
#include <stdexcept>

namespace sinew {

TwoPointLinearSpring::TwoPointLinearSpring(BodyIndex body1, const Vec3& p_B1S1, BodyIndex body2,
                                           const Vec3& p_B2S2, double stiffness,
                                           double restLength, std::string name)
    : ForceElement(std::move(name)),
      body1_(body1), body2_(body2), p_B1S1_(p_B1S1), p_B2S2_(p_B2S2),
      stiffness_(stiffness), restLength_(restLength) {
  if (!(stiffness >= 0) || !(restLength >= 0)) {
    std::ostringstream out;
    out << getName() << ": stiffness and rest length must be non-negative; got " << stiffness
        << " and " << restLength;
    throw std::invalid_argument(out.str());
  }
}

double TwoPointLinearSpring::calcLength(const MultibodyTree& tree, const State& s) const {
  return (tree.findStationLocationInGround(s, body2_, p_B2S2_) -
          tree.findStationLocationInGround(s, body1_, p_B1S1_)).norm();
}

void TwoPointLinearSpring::calcForces(const MultibodyTree& tree, const State& s,
                                      ForceAccumulator& forces) const {
  const Vec3 d = tree.findStationLocationInGround(s, body2_, p_B2S2_) -
                 tree.findStationLocationInGround(s, body1_, p_B1S1_);
  const double length = d.norm();
  if (length == 0) return;  // direction undefined; the force is zero only when L0 = 0
  const Vec3 f1 = stiffness_ * (length - restLength_) * d / length;  // pulls S1 toward S2
  tree.addInStationForce(s, body1_, p_B1S1_, f1, forces.bodyForces_G);
  tree.addInStationForce(s, body2_, p_B2S2_, -f1, forces.bodyForces_G);
}

double TwoPointLinearSpring::calcPotentialEnergy(const MultibodyTree& tree,
                                                 const State& s) const {
  const double stretch = calcLength(tree, s) - restLength_;
  return 0.5 * stiffness_ * stretch * stretch;
}

}  // namespace sinew
