#pragma once
// Muscles (category "Force"; isA("Actuator") and isA("Muscle")): actuators whose
// control is the excitation, with activation and fiber length as state
// variables (/forceset/<muscle>/activation and .../fiber_length), pulling along
// a GeometryPath (model/Paths.h).
//
// Properties in OpenSim 4's order and defaults:
//   every Muscle        min_control, max_control, path (GeometryPath), optimal_force (1),
//                       max_isometric_force (1000), optimal_fiber_length (0.1),
//                       tendon_slack_length (0.2), pennation_angle_at_optimal (0),
//                       max_contraction_velocity (10, optimal fiber lengths per s),
//                       ignore_tendon_compliance (false), ignore_activation_dynamics
//                       (false; both true are refused: rigid tendons and activation
//                       without dynamics are not supported yet)
//   Thelen2003Muscle    default_activation (0.05), default_fiber_length (0.1),
//                       FmaxTendonStrain (0.04), FmaxMuscleStrain (0.6), KshapeActive
//                       (0.45), KshapePassive (5), Af (0.25), Flen (1.4),
//                       fv_linear_extrap_threshold (0.95), maximum_pennation_angle
//                       (acos 0.1), activation_time_constant (0.015),
//                       deactivation_time_constant (0.05), minimum_activation (0.01);
//                       min_control 0.01, max_control 1
//   Thelen2003Muscle_Deprecated  default_activation, default_fiber_length,
//                       activation_time_constant (0.01), deactivation_time_constant
//                       (0.04), Vmax (10), Vmax0 (5), FmaxTendonStrain (0.033),
//                       FmaxMuscleStrain (0.6), KshapeActive (0.5), KshapePassive (4),
//                       damping (0.05), Af (0.3), Flen (1.8); min_control 0, max_control 1
// The equations: muscle/Thelen2003Model.h. The runtime getters below realize the
// State as far as they need: Position for the path length, Velocity for its
// speed, Dynamics for the rest (a muscle's evaluation depends on its state
// variables).
#include "model/Actuators.h"
#include "model/Paths.h"
#include "muscle/Thelen2003MuscleElement.h"

namespace sinew::model {

class Model;

class Muscle : public Actuator {
 public:
  bool isA(std::string_view category) const override;

  const GeometryPath& getGeometryPath() const;
  GeometryPath& updGeometryPath();
  double getMaxIsometricForce() const { return getDouble(maxIsometricForce_); }
  void setMaxIsometricForce(double f) { setDouble(maxIsometricForce_, f); }
  double getOptimalFiberLength() const { return getDouble(optimalFiberLength_); }
  void setOptimalFiberLength(double l) { setDouble(optimalFiberLength_, l); }
  double getTendonSlackLength() const { return getDouble(tendonSlackLength_); }
  void setTendonSlackLength(double l) { setDouble(tendonSlackLength_, l); }
  double getPennationAngleAtOptimalFiberLength() const { return getDouble(pennation_); }
  void setPennationAngleAtOptimalFiberLength(double a) { setDouble(pennation_, a); }
  double getMaxContractionVelocity() const { return getDouble(maxContractionVelocity_); }
  void setMaxContractionVelocity(double v) { setDouble(maxContractionVelocity_, v); }
  double getDefaultActivation() const { return getDouble(defaultActivation_); }
  void setDefaultActivation(double a) { setDouble(defaultActivation_, a); }
  double getDefaultFiberLength() const { return getDouble(defaultFiberLength_); }
  void setDefaultFiberLength(double l) { setDouble(defaultFiberLength_, l); }

  void validate() const override;
  void addToSystem(BuildContext& context) const override;

  // Runtime (after Model::initSystem()) ------------------------------------------------
  double getExcitation(const State& s) const { return getControl(s); }
  double getActivation(const State& s) const;
  /// Backs s up to Position.
  void setActivation(State& s, double activation) const;
  double getFiberLength(const State& s) const;  ///< the state variable
  void setFiberLength(State& s, double fiberLength) const;
  double getLength(const State& s) const;             ///< path length
  double getLengtheningSpeed(const State& s) const;   ///< path lengthening speed
  double getTendonLength(const State& s) const;
  double getPennationAngle(const State& s) const;
  double getNormalizedFiberLength(const State& s) const;
  double getFiberVelocity(const State& s) const;
  double getTendonForce(const State& s) const;        ///< the actuator's tension
  double getFiberForce(const State& s) const;
  double getActiveFiberForce(const State& s) const;
  double getPassiveFiberForce(const State& s) const;
  double getActivationRate(const State& s) const;     ///< da/dt at the excitation
  /// Actuation: the tendon force; speed: the path's lengthening speed; power
  /// delivered to the model: -tension x lengthening speed (OpenSim's PathActuator).
  double getActuation(const State& s) const override { return getTendonForce(s); }
  double getSpeed(const State& s) const override { return getLengtheningSpeed(s); }
  double getPower(const State& s) const override {
    return -getTendonForce(s) * getLengtheningSpeed(s);
  }
  /// Everything one evaluation gives (muscle/Thelen2003Model.h).
  const Thelen2003Result& getEvaluation(const State& s) const;
  /// -dL/dq about `coordinate` (m, or m/rad for a rotation), from the generalized
  /// force of unit tension.
  double computeMomentArm(const State& s, const Coordinate& coordinate) const;
  /// Sets the fiber length in equilibrium with the tendon at the State's activation,
  /// path length and lengthening speed (OpenSim's computeEquilibrium). Throws
  /// std::runtime_error naming the muscle and the values when there is none.
  void computeEquilibrium(State& s) const;

 protected:
  explicit Muscle(std::string name);
  /// Each kind adds its own properties after these (OpenSim's order).
  void addMuscleProperties();
  /// The engine model of this muscle's curves (validated).
  virtual Thelen2003Model createMuscleModel() const = 0;
  /// F0, optimal fiber and tendon slack lengths, pennation at optimal into p.
  void fillCommonParameters(Thelen2003Parameters& p) const;
  /// The model for p (its errors name the muscle, its type and the property).
  Thelen2003Model makeMuscleModel(const Thelen2003Parameters& p, Thelen2003Variant v) const;

  int path_, maxIsometricForce_, optimalFiberLength_, tendonSlackLength_, pennation_,
      maxContractionVelocity_, ignoreTendonCompliance_, ignoreActivationDynamics_,
      defaultActivation_, defaultFiberLength_;

 private:
  const Thelen2003MuscleElement& element(const char* caller, const State& s) const;
  /// The element, s realized to `stage` (a muscle's evaluation needs Dynamics).
  const Thelen2003MuscleElement& realized(const char* caller, const State& s,
                                          Stage stage = Stage::Dynamics) const;
};

class Thelen2003Muscle final : public ComponentBase<Thelen2003Muscle, Muscle> {
 public:
  Thelen2003Muscle();
  /// The guide's constructor: name, F0, optimal fiber length, tendon slack length,
  /// pennation angle at optimal (rad).
  Thelen2003Muscle(std::string name, double maxIsometricForce, double optimalFiberLength,
                   double tendonSlackLength, double pennationAngle);
  const char* typeName() const override { return "Thelen2003Muscle"; }
  void setActivationTimeConstant(double t) { setDouble(tauA_, t); }
  void setDeactivationTimeConstant(double t) { setDouble(tauD_, t); }
  void setMinimumActivation(double a) { setDouble(minActivation_, a); }
  void setFmaxTendonStrain(double e) { setDouble(e0T_, e); }
  void setFmaxMuscleStrain(double e) { setDouble(e0M_, e); }
  void setKshapeActive(double k) { setDouble(gamma_, k); }
  void setKshapePassive(double k) { setDouble(kPE_, k); }
  void setAf(double a) { setDouble(af_, a); }
  void setFlen(double f) { setDouble(flen_, f); }

 protected:
  Thelen2003Model createMuscleModel() const override;

 private:
  int e0T_, e0M_, gamma_, kPE_, af_, flen_, fvThreshold_, maxPennation_, tauA_, tauD_,
      minActivation_;
};

class Thelen2003Muscle_Deprecated final
    : public ComponentBase<Thelen2003Muscle_Deprecated, Muscle> {
 public:
  Thelen2003Muscle_Deprecated();
  const char* typeName() const override { return "Thelen2003Muscle_Deprecated"; }

 protected:
  Thelen2003Model createMuscleModel() const override;

 private:
  int tauA_, tauD_, vmax_, vmax0_, e0T_, e0M_, gamma_, kPE_, damping_, af_, flen_;
};

/// Every muscle of the model: fiber length in equilibrium at the State's activation
/// (the guide's Model::equilibrateMuscles).
void equilibrateMuscles(const Model& model, State& s);

}  // namespace sinew::model
