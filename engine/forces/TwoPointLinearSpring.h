#pragma once
// A linear spring between station p1 on body 1 and station p2 on body 2:
// tension k (L - L0) along the line between them, PE = k (L - L0)^2 / 2.
#include "engine/system/ForceElement.h"

namespace sinew {

class TwoPointLinearSpring final : public ForceElement {
 public:
  TwoPointLinearSpring(BodyIndex body1, const Vec3& p_B1S1, BodyIndex body2, const Vec3& p_B2S2,
                       double stiffness, double restLength,
                       std::string name = "two-point spring");
  void calcForces(const MultibodyTree& tree, const State& s,
                  ForceAccumulator& forces) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;
  /// Current length (Position stage).
  double calcLength(const MultibodyTree& tree, const State& s) const;
  BodyIndex getBody1() const { return body1_; }
  BodyIndex getBody2() const { return body2_; }
  const Vec3& getStation1() const { return p_B1S1_; }  ///< p_B1S1, in body 1
  const Vec3& getStation2() const { return p_B2S2_; }  ///< p_B2S2, in body 2
  double getStiffness() const { return stiffness_; }
  double getRestLength() const { return restLength_; }

 private:
  BodyIndex body1_, body2_;
  Vec3 p_B1S1_, p_B2S2_;
  double stiffness_, restLength_;
};

}  // namespace sinew
