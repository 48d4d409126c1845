#pragma once
// Linear spring and damper acting on one mobility of one body's mobilizer.
//   spring: tau = -k (q - q0), PE = k (q - q0)^2 / 2   (needs q = u for that mobility)
//   damper: tau = -c u
// The stiffness, rest value and damping are instance parameters of the State,
// so a study may change them per State without rebuilding the System.
#include "engine/system/ForceElement.h"

namespace sinew {

class LinearMobilitySpring final : public ForceElement {
 public:
  /// Throws std::invalid_argument when the mobility does not exist or is not
  /// a coordinate rate (quaternion and angular-velocity mobilizers).
  LinearMobilitySpring(const MultibodyTree& tree, BodyIndex body, int mobility,
                       double stiffness, double restValue,
                       std::string name = "mobility spring");
  void allocate(StateLayout& layout) override;
  void calcForces(const MultibodyTree& tree, const State& s,
                  ForceAccumulator& forces) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;

  double getStiffness(const State& s) const { return s.getInstanceParameter(stiffnessIndex_); }
  void setStiffness(State& s, double k) const { s.setInstanceParameter(stiffnessIndex_, k); }
  double getRestValue(const State& s) const { return s.getInstanceParameter(restIndex_); }
  void setRestValue(State& s, double q0) const { s.setInstanceParameter(restIndex_, q0); }

 private:
  int qIndex_, uIndex_;
  double defaultStiffness_, defaultRest_;
  int stiffnessIndex_ = -1, restIndex_ = -1;
};

class LinearMobilityDamper final : public ForceElement {
 public:
  LinearMobilityDamper(const MultibodyTree& tree, BodyIndex body, int mobility, double damping,
                       std::string name = "mobility damper");
  void allocate(StateLayout& layout) override;
  void calcForces(const MultibodyTree& tree, const State& s,
                  ForceAccumulator& forces) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  double getDamping(const State& s) const { return s.getInstanceParameter(dampingIndex_); }
  void setDamping(State& s, double c) const { s.setInstanceParameter(dampingIndex_, c); }

 private:
  int uIndex_;
  double defaultDamping_;
  int dampingIndex_ = -1;
};

}  // namespace sinew
