#include "model/ForceElements.h"

#include <cmath>

#include "engine/tree/mobilizers/BodyXYZKinematics.h"

namespace sinew::model {
namespace {

int qIndex(const MultibodyTree& tree, MobilitySlot slot) { return tree.getBody(slot.body).qStart + slot.which; }
int uIndex(const MultibodyTree& tree, MobilitySlot slot) { return tree.getBody(slot.body).uStart + slot.which; }

/// Quintic step 10x^3 - 15x^4 + 6x^5 on [0, 1] (clamped outside).
double unitStep(double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * x * (10 + x * (-15 + 6 * x));
}

/// Integral over [0, delta] of K s(x / T) x dx, the stored energy of a limit spring
/// penetrated by delta (s the quintic step over the transition T).
double rampedSpringEnergy(double K, double T, double delta) {
  if (delta <= 0) return 0;
  // With x = delta / T: int_0^x (10t^3 - 15t^4 + 6t^5) t dt T^2 = T^2 (2x^5 - 2.5x^6 + 6/7 x^7).
  auto integral = [](double x) { return x * x * x * x * x * (2.0 - 2.5 * x + 6.0 / 7.0 * x * x); };
  if (delta < T) return K * T * T * integral(delta / T);
  // Beyond the transition the full spring: + K (delta^2 - T^2) / 2.
  return K * (T * T * integral(1.0) + 0.5 * (delta * delta - T * T));
}

}  // namespace

// GeneralizedSpringElement -----------------------------------------------------------------------
GeneralizedSpringElement::GeneralizedSpringElement(std::string name, MobilitySlot slot, double k,
                                                   double q0, double c)
    : ForceElement(std::move(name)), slot_(slot), k_(k), q0_(q0), c_(c) {}

double GeneralizedSpringElement::calcGeneralizedForce(const MultibodyTree& tree, const State& s) const {
  const double q = s.getQ()[qIndex(tree, slot_)];
  return -k_ * (q - q0_) - c_ * s.getU()[uIndex(tree, slot_)];
}

void GeneralizedSpringElement::calcForces(const MultibodyTree& tree, const State& s,
                                          ForceAccumulator& f) const {
  f.mobilityForces[uIndex(tree, slot_)] += calcGeneralizedForce(tree, s);
}

double GeneralizedSpringElement::calcPotentialEnergy(const MultibodyTree& tree, const State& s) const {
  const double d = s.getQ()[qIndex(tree, slot_)] - q0_;
  return 0.5 * k_ * d * d;
}

// CoordinateLimitElement -------------------------------------------------------------------------
CoordinateLimitElement::CoordinateLimitElement(std::string name, MobilitySlot slot, Parameters p)
    : ForceElement(std::move(name)), slot_(slot), p_(p) {}

double CoordinateLimitElement::calcLimitForce(double q, double u) const {
  const double sUp = unitStep((q - p_.upperLimit) / p_.transition);
  const double sLow = unitStep((p_.lowerLimit - q) / p_.transition);
  return -p_.upperStiffness * sUp * (q - p_.upperLimit) +
         p_.lowerStiffness * sLow * (p_.lowerLimit - q) - p_.damping * (sUp + sLow) * u;
}

double CoordinateLimitElement::calcGeneralizedForce(const MultibodyTree& tree, const State& s) const {
  return calcLimitForce(s.getQ()[qIndex(tree, slot_)], s.getU()[uIndex(tree, slot_)]);
}

void CoordinateLimitElement::calcForces(const MultibodyTree& tree, const State& s,
                                        ForceAccumulator& f) const {
  f.mobilityForces[uIndex(tree, slot_)] += calcGeneralizedForce(tree, s);
}

double CoordinateLimitElement::calcPotentialEnergy(const MultibodyTree& tree, const State& s) const {
  const double q = s.getQ()[qIndex(tree, slot_)];
  return rampedSpringEnergy(p_.upperStiffness, p_.transition, q - p_.upperLimit) +
         rampedSpringEnergy(p_.lowerStiffness, p_.transition, p_.lowerLimit - q);
}

// BushingElement ------------------------------------------------------------------------------------
BushingElement::BushingElement(std::string name, BodyIndex body1, const Transform& X_B1F,
                               BodyIndex body2, const Transform& X_B2M, Parameters p)
    : ForceElement(std::move(name)), body1_(body1), body2_(body2), X_B1F_(X_B1F), X_B2M_(X_B2M), p_(p) {}

void BushingElement::calcLoads(const MultibodyTree& tree, const State& s, Vec3& torque_G,
                               Vec3& force_G) const {
  // Inputs: poses and velocities of both bodies. Outputs: the torque and the force
  // on body 2 at Mo (equal and opposite ones act on body 1).
  const Transform X_GF = tree.getBodyTransform(s, body1_) * X_B1F_;
  const Transform X_GM = tree.getBodyTransform(s, body2_) * X_B2M_;
  const Transform X_FM = X_GF.inverse() * X_GM;
  const Vec3 theta = X_FM.R().toBodyFixedXYZ();
  const Vec3& p_FM = X_FM.p();

  const SpatialVec& V1 = tree.getBodyVelocity(s, body1_);
  const SpatialVec& V2 = tree.getBodyVelocity(s, body2_);
  const Vec3 w1 = V1.head<3>(), w2 = V2.head<3>();
  const Vec3 p_GB1 = tree.getBodyTransform(s, body1_).p(), p_GB2 = tree.getBodyTransform(s, body2_).p();
  const Vec3 v_Mo = V2.tail<3>() + w2.cross(X_GM.p() - p_GB2);
  const Vec3 v_C1 = V1.tail<3>() + w1.cross(X_GM.p() - p_GB1);  // body-1 point at Mo
  const Mat33& R_GF = X_GF.R().matrix();
  const Vec3 w_FM_F = R_GF.transpose() * (w2 - w1);
  const Vec3 pdot = R_GF.transpose() * (v_Mo - v_C1);  // d/dt p_FM taken in F
  const Mat33 N = angVelInFToBodyXYZRates(theta.data());
  const Vec3 thetadot = N * w_FM_F;

  const Vec3 fTheta = -(p_.rotationalStiffness.cwiseProduct(theta) +
                        p_.rotationalDamping.cwiseProduct(thetadot));
  const Vec3 fP = -(p_.translationalStiffness.cwiseProduct(p_FM) +
                    p_.translationalDamping.cwiseProduct(pdot));
  torque_G = R_GF * (N.transpose() * fTheta);
  force_G = R_GF * fP;
}

void BushingElement::calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const {
  Vec3 torque_G, force_G;
  calcLoads(tree, s, torque_G, force_G);
  const Vec3 p_B2Mo = X_B2M_.p();
  const Vec3 p_B1C = tree.getBodyTransform(s, body1_).inverse() * (tree.getBodyTransform(s, body2_) * p_B2Mo);
  tree.addInStationForce(s, body2_, p_B2Mo, force_G, f.bodyForces_G);
  tree.addInStationForce(s, body1_, p_B1C, -force_G, f.bodyForces_G);
  tree.addInBodyTorque(s, body2_, torque_G, f.bodyForces_G);
  tree.addInBodyTorque(s, body1_, -torque_G, f.bodyForces_G);
}

void BushingElement::calcBodyForces(const MultibodyTree& tree, const State& s, SpatialVec& F_GB1,
                                    SpatialVec& F_GB2) const {
  Vec3 torque_G, force_G;
  calcLoads(tree, s, torque_G, force_G);
  const Vec3 p_GMo = tree.getBodyTransform(s, body2_) * X_B2M_.p();
  const Vec3 r1 = p_GMo - tree.getBodyTransform(s, body1_).p();  // Bo1 to Mo
  const Vec3 r2 = p_GMo - tree.getBodyTransform(s, body2_).p();  // Bo2 to Mo
  F_GB2 << torque_G + r2.cross(force_G), force_G;
  F_GB1 << -torque_G - r1.cross(force_G), -force_G;
  if (body1_ == body2_) F_GB1 = F_GB2 = F_GB1 + F_GB2;  // one body: both report the net
}

double BushingElement::calcPotentialEnergy(const MultibodyTree& tree, const State& s) const {
  const Transform X_FM =
      (tree.getBodyTransform(s, body1_) * X_B1F_).inverse() * (tree.getBodyTransform(s, body2_) * X_B2M_);
  const Vec3 theta = X_FM.R().toBodyFixedXYZ();
  return 0.5 * (p_.rotationalStiffness.dot(theta.cwiseProduct(theta)) +
                p_.translationalStiffness.dot(X_FM.p().cwiseProduct(X_FM.p())));
}

// PrescribedForceElement ------------------------------------------------------------------------------
PrescribedForceElement::PrescribedForceElement(std::string name, Placement appliedFrame,
                                               Placement forceFrame, Placement pointFrame,
                                               Triple force, Triple point, Triple torque)
    : ForceElement(std::move(name)), body_(appliedFrame.body), X_BA_(appliedFrame.X_BF),
      forceFrame_(forceFrame), pointFrame_(pointFrame), force_(std::move(force)),
      point_(std::move(point)), torque_(std::move(torque)) {}

Vec3 PrescribedForceElement::evaluate(const Triple& functions, double t) {
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = functions[i]->calcValue(std::span<const double>(&t, 1));
  return v;
}

Mat33 PrescribedForceElement::calcR_GE(const MultibodyTree& tree, const State& s) const {
  return tree.getBodyTransform(s, forceFrame_.body).R().matrix() * forceFrame_.X_BF.R().matrix();
}

Vec3 PrescribedForceElement::calcPointOnBody(const MultibodyTree& tree, const State& s) const {
  if (!point_[0]) return X_BA_.p();
  const Transform X_GP = tree.getBodyTransform(s, pointFrame_.body) * pointFrame_.X_BF;
  return tree.getBodyTransform(s, body_).inverse() * (X_GP * evaluate(point_, s.getTime()));
}

Vec3 PrescribedForceElement::calcForceInGround(const MultibodyTree& tree, const State& s) const {
  return force_[0] ? Vec3(calcR_GE(tree, s) * evaluate(force_, s.getTime())) : Vec3::Zero();
}

Vec3 PrescribedForceElement::calcTorqueInGround(const MultibodyTree& tree, const State& s) const {
  return torque_[0] ? Vec3(calcR_GE(tree, s) * evaluate(torque_, s.getTime())) : Vec3::Zero();
}

Vec3 PrescribedForceElement::calcPointInAppliedFrame(const MultibodyTree& tree, const State& s) const {
  return X_BA_.inverse() * calcPointOnBody(tree, s);
}

void PrescribedForceElement::calcForces(const MultibodyTree& tree, const State& s,
                                        ForceAccumulator& f) const {
  if (force_[0])
    tree.addInStationForce(s, body_, calcPointOnBody(tree, s), calcForceInGround(tree, s), f.bodyForces_G);
  if (torque_[0]) tree.addInBodyTorque(s, body_, calcTorqueInGround(tree, s), f.bodyForces_G);
}

// Actuators ----------------------------------------------------------------------------------------------
CoordinateActuatorElement::CoordinateActuatorElement(std::string name, ControlRange range,
                                                     MobilitySlot slot, double optimalForce)
    : ControlledElement(std::move(name), range), slot_(slot), optimalForce_(optimalForce) {}

double CoordinateActuatorElement::calcSpeed(const MultibodyTree& tree, const State& s) const {
  return s.getU()[uIndex(tree, slot_)];
}

void CoordinateActuatorElement::calcForces(const MultibodyTree& tree, const State& s,
                                           ForceAccumulator& f) const {
  f.mobilityForces[uIndex(tree, slot_)] += optimalForce_ * getControl(s);
}

PointActuatorElement::PointActuatorElement(std::string name, ControlRange range, BodyIndex body, const Vec3& point,
                                           bool pointIsGlobal, const Vec3& unitDirection,
                                           bool forceIsGlobal, double optimalForce)
    : ControlledElement(std::move(name), range), body_(body), point_(point), direction_(unitDirection),
      pointIsGlobal_(pointIsGlobal), forceIsGlobal_(forceIsGlobal), optimalForce_(optimalForce) {}

double PointActuatorElement::calcSpeed(const MultibodyTree& tree, const State& s) const {
  // The point's velocity along the force direction (OpenSim's PointActuator speed).
  const Transform& X_GB = tree.getBodyTransform(s, body_);
  const Vec3 direction_G = forceIsGlobal_ ? direction_ : Vec3(X_GB.R() * direction_);
  const Vec3 p_B = pointIsGlobal_ ? Vec3(X_GB.inverse() * point_) : point_;
  return tree.findStationVelocityInGround(s, body_, p_B).dot(direction_G);
}

void PointActuatorElement::calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const {
  const Transform& X_GB = tree.getBodyTransform(s, body_);
  const Vec3 force = optimalForce_ * getControl(s) * direction_;
  const Vec3 force_G = forceIsGlobal_ ? force : Vec3(X_GB.R() * force);
  const Vec3 p_B = pointIsGlobal_ ? Vec3(X_GB.inverse() * point_) : point_;
  tree.addInStationForce(s, body_, p_B, force_G, f.bodyForces_G);
}

TorqueActuatorElement::TorqueActuatorElement(std::string name, ControlRange range, BodyIndex bodyA, BodyIndex bodyB,
                                             const Vec3& unitAxis, bool torqueIsGlobal, double optimalForce)
    : ControlledElement(std::move(name), range), bodyA_(bodyA), bodyB_(bodyB), axis_(unitAxis),
      torqueIsGlobal_(torqueIsGlobal), optimalForce_(optimalForce) {}

double TorqueActuatorElement::calcSpeed(const MultibodyTree& tree, const State& s) const {
  // Body A's angular velocity relative to B about the axis (OpenSim's TorqueActuator speed).
  const Vec3 axis_G = torqueIsGlobal_ ? axis_ : Vec3(tree.getBodyTransform(s, bodyA_).R() * axis_);
  const Vec3 w_A = tree.getBodyVelocity(s, bodyA_).head<3>();
  const Vec3 w_B = tree.getBodyVelocity(s, bodyB_).head<3>();
  return (w_A - w_B).dot(axis_G);
}

void TorqueActuatorElement::calcForces(const MultibodyTree& tree, const State& s, ForceAccumulator& f) const {
  const Vec3 torque = optimalForce_ * getControl(s) * axis_;
  const Vec3 torque_G = torqueIsGlobal_ ? torque : Vec3(tree.getBodyTransform(s, bodyA_).R() * torque);
  tree.addInBodyTorque(s, bodyA_, torque_G, f.bodyForces_G);
  tree.addInBodyTorque(s, bodyB_, -torque_G, f.bodyForces_G);
}

}  // namespace sinew::model
