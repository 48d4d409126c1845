#pragma once
// The engine force elements that the model's forces and actuators build
// (engine/system/ForceElement.h). They hold engine indices only; the model
// components are not referenced. A coordinate is named by its body and its
// index among the body's mobilities (q and u slots read from the tree).
#include <array>
#include <memory>

#include "engine/math/Function.h"
#include "engine/controls/ControlledElement.h"
#include "engine/system/ForceElement.h"

namespace sinew::model {

/// The slot of one coordinate: body and index among its q (= u) entries.
struct MobilitySlot {
  BodyIndex body;
  int which = 0;
};

/// tau = -k (q - q0) - c u on one mobility (SpringGeneralizedForce).
class GeneralizedSpringElement final : public ForceElement {
 public:
  GeneralizedSpringElement(std::string name, MobilitySlot slot, double stiffness, double rest,
                           double viscosity);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;
  /// tau at s (Velocity stage).
  double calcGeneralizedForce(const MultibodyTree& tree, const State& s) const;

 private:
  MobilitySlot slot_;
  double k_, q0_, c_;
};

/// OpenSim's CoordinateLimitForce in SI units (rad or m): stiffness ramps in over
/// `transition` past each limit with the quintic step s(x) = 10x^3 - 15x^4 + 6x^5:
///   tau = -K_up s_up (q - q_up) + K_low s_low (q_low - q) - c (s_up + s_low) u.
class CoordinateLimitElement final : public ForceElement {
 public:
  struct Parameters {
    double upperLimit, upperStiffness, lowerLimit, lowerStiffness, damping, transition;
  };
  CoordinateLimitElement(std::string name, MobilitySlot slot, Parameters p);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  /// The elastic part's stored energy (exact integral of the ramped spring).
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;
  double calcLimitForce(double q, double u) const;
  /// tau at s (Velocity stage).
  double calcGeneralizedForce(const MultibodyTree& tree, const State& s) const;

 private:
  MobilitySlot slot_;
  Parameters p_;
};

/// Linear bushing between frame F on body 1 and frame M on body 2 on the
/// body-fixed X-Y-Z angles theta of R_FM and the position p of Mo in F:
///   f_theta = -(K_r theta + D_r thetadot),  f_p = -(K_t p + D_t pdot)  (per axis)
/// applied as the torque N^T f_theta (in F) and the force f_p at Mo on body 2, their
/// opposites on body 1 (N maps w_FM to thetadot; BodyXYZKinematics.h).
class BushingElement final : public ForceElement {
 public:
  struct Parameters {
    Vec3 rotationalStiffness, translationalStiffness, rotationalDamping, translationalDamping;
  };
  BushingElement(std::string name, BodyIndex body1, const Transform& X_B1F, BodyIndex body2,
                 const Transform& X_B2M, Parameters p);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;
  /// The spatial forces on body 1 and body 2 about their origins, in G (Velocity stage).
  void calcBodyForces(const MultibodyTree& tree, const State& s, SpatialVec& F_GB1,
                      SpatialVec& F_GB2) const;

 private:
  /// The torque and the force on body 2 at Mo, in G (their opposites act on body 1).
  void calcLoads(const MultibodyTree& tree, const State& s, Vec3& torque_G, Vec3& force_G) const;
  BodyIndex body1_, body2_;
  Transform X_B1F_, X_B2M_;
  Parameters p_;
};

/// Force, point and torque as functions of time (PrescribedForce, ExternalForce),
/// applied to frame A (X_BA on body B). The force and torque are expressed in frame
/// E (ground for global); the point in frame P; either function triple may be
/// absent (point: A's origin; torque: none).
class PrescribedForceElement final : public ForceElement {
 public:
  using Triple = std::array<std::shared_ptr<const Function>, 3>;
  struct Placement {
    BodyIndex body;
    Transform X_BF;  ///< the frame in which the vector is given, on `body`
  };
  PrescribedForceElement(std::string name, Placement appliedFrame, Placement forceFrame,
                         Placement pointFrame, Triple force, Triple point, Triple torque);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }

  // What ForceReporter records (Position stage).
  bool hasForce() const { return force_[0] != nullptr; }
  bool hasPoint() const { return point_[0] != nullptr; }
  bool hasTorque() const { return torque_[0] != nullptr; }
  Vec3 calcForceInGround(const MultibodyTree& tree, const State& s) const;
  Vec3 calcTorqueInGround(const MultibodyTree& tree, const State& s) const;
  /// The application point measured from A's origin, in A.
  Vec3 calcPointInAppliedFrame(const MultibodyTree& tree, const State& s) const;

 private:
  static Vec3 evaluate(const Triple& functions, double t);
  Vec3 calcPointOnBody(const MultibodyTree& tree, const State& s) const;  ///< p_BS
  Mat33 calcR_GE(const MultibodyTree& tree, const State& s) const;
  BodyIndex body_;
  Transform X_BA_;
  Placement forceFrame_, pointFrame_;
  Triple force_, point_, torque_;
};

/// tau = optimal_force * control on one mobility.
class CoordinateActuatorElement final : public ControlledElement {
 public:
  CoordinateActuatorElement(std::string name, ControlRange range, MobilitySlot slot,
                            double optimalForce);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  /// The scalar force (optimal_force * control; Velocity stage).
  double calcActuation(const State& s) const { return optimalForce_ * getControl(s); }
  /// The speed conjugate to it: actuation * speed is the power delivered (Velocity stage).
  double calcSpeed(const MultibodyTree& tree, const State& s) const;

 private:
  MobilitySlot slot_;
  double optimalForce_;
};

/// F = optimal_force * control * direction at a point of a body.
class PointActuatorElement final : public ControlledElement {
 public:
  PointActuatorElement(std::string name, ControlRange range, BodyIndex body, const Vec3& point, bool pointIsGlobal,
                       const Vec3& unitDirection, bool forceIsGlobal, double optimalForce);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  /// The scalar force (optimal_force * control; Velocity stage).
  double calcActuation(const State& s) const { return optimalForce_ * getControl(s); }
  /// The speed conjugate to it: actuation * speed is the power delivered (Velocity stage).
  double calcSpeed(const MultibodyTree& tree, const State& s) const;

 private:
  BodyIndex body_;
  Vec3 point_, direction_;
  bool pointIsGlobal_, forceIsGlobal_;
  double optimalForce_;
};

/// T = optimal_force * control * axis on body A, -T on body B.
class TorqueActuatorElement final : public ControlledElement {
 public:
  TorqueActuatorElement(std::string name, ControlRange range, BodyIndex bodyA, BodyIndex bodyB, const Vec3& unitAxis,
                        bool torqueIsGlobal, double optimalForce);
  void calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const override;
  ForceElementHooks getHooks() const override { return ForceElementHooks::none(); }
  /// The scalar force (optimal_force * control; Velocity stage).
  double calcActuation(const State& s) const { return optimalForce_ * getControl(s); }
  /// The speed conjugate to it: actuation * speed is the power delivered (Velocity stage).
  double calcSpeed(const MultibodyTree& tree, const State& s) const;

 private:
  BodyIndex bodyA_, bodyB_;
  Vec3 axis_;
  bool torqueIsGlobal_;
  double optimalForce_;
};

}  // namespace sinew::model
