#pragma once
// The Thelen (2003) Hill-type muscle as pure, allocation-free functions of
// (activation, fiber length, path length, path lengthening speed):
//   D.G. Thelen (2003), "Adjustment of muscle mechanics model parameters to
//   simulate dynamic contractions in older adults", J. Biomech. Eng.
//   125(1):70-77 (eqs. 1-7: activation, tendon, passive, active and
//   force-velocity curves).
// Two variants, after OpenSim's classes of the same name:
//   Current     OpenSim 4.x Thelen2003Muscle: activation-dependent time
//               constants, minimum activation, C1 tendon curve, analytic
//               linear extrapolation of the force-velocity curve.
//   Deprecated  Thelen2003Muscle_Deprecated (OpenSim <= 2.4): constant time
//               constants, Vmax(a), tendon curve with a 0.001(1+e) floor,
//               passive curve without the -1 and with a linear tail, damping
//               in the force-velocity curve, extrapolation by finite
//               differences.
// Both use the fixed-width pennation model: parallelogram height
// h = lo sin(phi_o), phi = asin(h/lM) clamped at phi_max, fiber length
// clamped at lM,min = h / sin(phi_max) (0 for an unpennated muscle), and the
// same safeguarded equilibrium (calcEquilibrium), which replaces the older
// secant search of the Deprecated class. (OpenSim <= 2.4 had no phi_max: phi
// could reach 90 degrees, handled by a special "stiff tendon" branch; here the
// clamp and the unilateral fiber clamp of 4.x apply to both variants.)
// In the force-velocity curve a f_AL is floored at 1e-12, which only acts where
// f_AL underflows (|l~ - 1| > ~3), so that v~ stays finite there.
//
// Units: SI (m, m/s, N), angles in radians. Normalized: l~ = lM/lo, tendon
// strain e = lT/ls - 1, v~ = vM / (Vmax lo) with Vmax = maxContractionVelocity
// (Current) or Vmax(a) = Vmax0 + a (Vmax - Vmax0) for a < 1 (Deprecated).
#include <algorithm>
#include <cmath>
#include <string>

namespace sinew {

enum class Thelen2003Variant { Current, Deprecated };

struct Thelen2003Parameters {
  double maxIsometricForce = 1000, optimalFiberLength = 0.1, tendonSlackLength = 0.2,
         pennationAngleAtOptimal = 0, maxContractionVelocity = 10;  ///< Vmax in lo/s
  double activationTimeConstant = 0.015, deactivationTimeConstant = 0.050,
         minimumActivation = 0.01;  ///< Current only (the Deprecated class has none)
  double fmaxTendonStrain = 0.04, fmaxMuscleStrain = 0.6, kShapeActive = 0.45,
         kShapePassive = 5.0, af = 0.25, flen = 1.4, fvLinearExtrapThreshold = 0.95,
         maximumPennationAngle = std::acos(0.1);
  // Deprecated variant only:
  double maxContractionVelocityAtLowActivation = 5;  ///< Vmax0 in lo/s
  double damping = 0.05;
  /// The Deprecated class's defaults: tau_a 0.01, tau_d 0.04, Vmax 10, Vmax0 5,
  /// e0T 0.033, e0M 0.6, gamma 0.5, kPE 4, damping 0.05, Af 0.3, Flen 1.8,
  /// minimumActivation 0 (unused); threshold 0.95 and phi_max acos(0.1) as above.
  static Thelen2003Parameters deprecatedDefaults();
};

/// Everything one evaluation gives (SI units, radians). Filled without allocating.
struct Thelen2003Result {
  double activation = 0;  ///< as the force calculation uses it (Current: clamped to
                          ///< [amin, 1]; Deprecated: floored at 1e-6)
  double fiberLength = 0;  ///< clamped to >= minimum fiber length
  double pennationAngle = 0, tendonLength = 0, normalizedFiberLength = 0, tendonStrain = 0;
  double activeForceLengthMultiplier = 0, passiveForceMultiplier = 0, tendonForceMultiplier = 0;
  double forceVelocityMultiplier = 1;  ///< (f_SE/cos(phi) - f_PE) / (a f_AL)
  double fiberVelocity = 0, normalizedFiberVelocity = 0, pennationAngularVelocity = 0,
         tendonVelocity = 0;
  double fiberVelocityAlongTendon = 0;
  double fiberForce = 0, activeFiberForce = 0, passiveFiberForce = 0, fiberForceAlongTendon = 0;
  double tendonForce = 0;  ///< the actuator force = F0 * f_SE
  double fiberStiffness = 0;             ///< dF_M/dlM at fixed f_V
  double fiberStiffnessAlongTendon = 0;  ///< d(F_M cos phi)/d(lM cos phi) at fixed f_V
  double tendonStiffness = 0;            ///< dF_T/dlT
  bool fiberClamped = false;  ///< the unilateral clamp at the minimum fiber length is active:
                              ///< fiber velocity, fiber forces (not passive) and stiffnesses are 0
};

/// What the dynamics needs of one evaluation: the actuator force and dlM/dt
/// (the same values calc() gives, without its reporting quantities).
struct Thelen2003Dynamics {
  double tendonForce = 0;    ///< F0 * f_SE, along the path
  double fiberVelocity = 0;  ///< dlM/dt (0 while the fiber is clamped)
};

class Thelen2003Model {
 public:
  /// Validates as OpenSim does (plus F0, ls, Vmax > 0, threshold < 1, all finite);
  /// throws std::invalid_argument naming muscleName, the OpenSim property and the value.
  Thelen2003Model(const Thelen2003Parameters& p, Thelen2003Variant v, std::string muscleName);

  const Thelen2003Parameters& getParameters() const { return p_; }
  Thelen2003Variant getVariant() const { return variant_; }
  const std::string& getMuscleName() const { return name_; }
  double getMinimumFiberLength() const { return minFiberLength_; }
  /// Force tolerance of calcEquilibrium: max(1e-8 F0, 10 SignificantReal) N.
  double getEquilibriumTolerance() const;

  /// Curves (normalized), exactly per variant, and their derivatives.
  double calcActiveForceLength(double normalizedFiberLength) const;
  double calcActiveForceLengthDerivative(double normalizedFiberLength) const;
  double calcPassiveForceLength(double normalizedFiberLength) const;
  double calcPassiveForceLengthDerivative(double normalizedFiberLength) const;
  /// f_SE(e), e = lT/ls - 1 (the Deprecated (lT/lo - ls/lo)/(ls/lo) is the same).
  double calcTendonForce(double tendonStrain) const;
  double calcTendonForceDerivative(double tendonStrain) const;  ///< df_SE/de
  /// Normalized fiber velocity v~ from activation, f_AL and the velocity-dependent
  /// active force Fm = f_SE/cos(phi) - f_PE (calcdlceN), with the linear extrapolations.
  /// Activation is clamped (Current) or floored (Deprecated) as in calc().
  double calcNormalizedFiberVelocity(double activation, double activeForceLength,
                                     double velocityDependentForce) const;
  /// Inverse by safeguarded Newton from f_V = 1; returns f_V = max(0, Fm/(a f_AL)).
  double calcForceVelocityInverse(double activation, double activeForceLength,
                                  double normalizedFiberVelocity) const;
  /// Velocity scale of v~ in m/s: Vmax lo (Current) or Vmax(a) lo (Deprecated).
  double calcMaxFiberVelocity(double activation) const;
  double calcPennationAngle(double fiberLength) const;  ///< fiberLength already clamped

  /// Full evaluation from the states (activation a, fiber length lM) and the path
  /// (length lMT, lengthening speed vMT). Does not validate its inputs (hot path).
  /// withStiffness false leaves the three stiffnesses 0 (what dynamics does not need).
  void calc(double activation, double fiberLength, double pathLength,
            double pathLengtheningSpeed, Thelen2003Result& out, bool withStiffness = true) const;
  /// The tendon force and fiber velocity of calc() (bit for bit), which do not
  /// depend on the path's lengthening speed; for the hot path.
  Thelen2003Dynamics calcDynamics(double activation, double fiberLength,
                                  double pathLength) const;
  /// da/dt for excitation u. Current: a clamped to [amin, 1], tau = tau_a (0.5 + 1.5a)
  /// if u > a, else tau_d / (0.5 + 1.5a). Deprecated: tau_a if u >= a, else tau_d,
  /// a not clamped. u is never clamped.
  double calcActivationRate(double excitation, double activation) const;

  struct Equilibrium {
    double fiberLength;
    bool atLowerBound;
    int iterations;
    double residual;  ///< F0 f_SE - F_M cos(phi) in N at fiberLength (see calcEquilibrium)
  };
  /// Fiber length at which F0 f_SE = F_M cos(phi), with F_M = F0 (a f_AL f_V + f_PE) and
  /// f_V the inverse at the fiber velocity of the stiffness split: the tendon takes
  /// vT = k_MT/(k_MT + k_T) vMT of the path speed when it is taut (k_MT = the fiber's
  /// stiffness along the tendon, floored at 0; OpenSim does not floor it), all of it when
  /// slack, and vM = (vMT - vT) cos(phi). Safeguarded Newton on a bracket
  /// [lM,min, tendon-force-free length]; see the .cpp for the details. |residual| is within
  /// the tolerance except where a stiffness of the split jumps (4.x: f_PE' at l~ = 1;
  /// Deprecated: f_SE' at the toe strain) and the residual changes sign across the jump
  /// without a root: the jump point is then returned with its (small) residual.
  /// calc() at the returned length then gives the split's fiber velocity. atLowerBound:
  /// r(lM,min) <= tolerance (the tendon cannot hold the fiber longer), fiberLength = lM,min.
  /// Throws std::invalid_argument for non-finite inputs and std::runtime_error naming the
  /// muscle, activation, path length, speed and last residual when no equilibrium exists
  /// (e.g. the path shortens faster than the fiber can: r jumps from > 0 to < 0 where the
  /// tendon goes slack).
  Equilibrium calcEquilibrium(double activation, double pathLength,
                              double pathLengtheningSpeed) const;

 private:
  struct Geometry {
    double fiberLength, cosPhi, sinPhi, tendonLength;
  };
  /// What calc() and calcDynamics() share: geometry, curves and the fiber velocity.
  struct Core {
    Geometry g;
    double aEff, normalizedFiberLength, tendonStrain, fal, fpe, fse;
    double Fm;     ///< f_SE/cos(phi) - f_PE
    double vNorm;  ///< normalized fiber velocity
    double vM;     ///< fiber velocity in m/s, before the clamp
    bool clamped;  ///< the unilateral fiber clamp is active
  };
  struct VelocityAndSlope {
    double value, slope;  ///< v~ and dv~/dFm
  };
  struct Residual {
    double value, slope, tendonForce, fiberForceAlongTendon;
  };

  void validate() const;
  Geometry calcGeometry(double fiberLength, double pathLength) const;
  Core calcCore(double activation, double fiberLength, double pathLength) const;
  double forceActivation(double activation) const;
  double activeCapacity(double forceActivation, double activeForceLength) const;
  VelocityAndSlope velocityCurve(double aEff, double fal, double Fm) const;
  VelocityAndSlope currentVelocityCurve(double aEff, double A, double Fm) const;
  VelocityAndSlope deprecatedVelocityCurve(double A, double Fm) const;
  /// Fm such that v~(Fm) = target (no clamp at 0).
  double velocityDependentForce(double aEff, double fal, double target) const;
  double fiberStiffness(double aEff, double lNorm, double fal, double Fm) const;
  double fiberStiffnessAlongTendon(const Geometry& g, double kFiber, double fiberForce) const;
  double tendonStiffness(double tendonStrain) const;
  double splitFiberVelocity(const Geometry& g, double kAlongTendon, double kTendon,
                            double pathSpeed) const;
  struct EquilibriumInputs {
    double activation, pathLength, pathSpeed;
  };
  Residual calcResidual(double aEff, double fiberLength, double pathLength,
                        double pathSpeed) const;
  double upperBracket(double pathLength) const;
  bool isConverged(const Residual& r) const;
  double bracketEquilibrium(const EquilibriumInputs& in, double aEff, Residual& rHi) const;
  Equilibrium solveOnBracket(const EquilibriumInputs& in, double aEff, double lo, double hi) const;
  [[noreturn]] void throwNoEquilibrium(const EquilibriumInputs& in, double residual,
                                       int iterations, const char* why) const;

  Thelen2003Parameters p_;
  Thelen2003Variant variant_;
  std::string name_;
  double parallelogramHeight_ = 0, minFiberLength_ = 0;
  double sinPhiMax_ = 1, cosPhiMax_ = 0, passiveScale_ = 1;
  double lengtheningShape_ = 0;  ///< (2 + 2/Af) / (Flen - 1), of the force-velocity curve
  bool pennated_ = false;
  double toeStrain_ = 0, toeForce_ = 0, linearStiffness_ = 0;  // tendon curve constants
  // Reciprocals and ratios of the parameters, so that an evaluation multiplies
  // where it would divide by a constant (divisions are the slowest arithmetic).
  double inverseOptimalFiberLength_ = 1, inverseTendonSlackLength_ = 1;
  double inverseActiveShape_ = 1;  ///< 1 / gamma
  /// l~ = 1 + (lM - lo) / lo and e = (lT - lTs) / lTs, by products: both come out
  /// exact at lM = lo and lT = lTs, where the curves' slopes jump, and their signs
  /// are exact (lM - lo is).
  double normalizedFiberLength(double lM) const {
    return (lM - p_.optimalFiberLength) * inverseOptimalFiberLength_ + 1;
  }
  double tendonStrain(double lT) const {
    return (lT - p_.tendonSlackLength) * inverseTendonSlackLength_;
  }
  double toeRate_ = 1, toeScale_ = 1;  ///< kToe / eToe, F_toe / (e^kToe - 1)
  double inverseAf_ = 1;
};

// Inline: the muscle element calls it at every evaluation.
inline double Thelen2003Model::calcActivationRate(double u, double activation) const {
  if (variant_ == Thelen2003Variant::Deprecated)
    return (u - activation) /
           (u >= activation ? p_.activationTimeConstant : p_.deactivationTimeConstant);
  const double a = std::clamp(activation, p_.minimumActivation, 1.0);
  const double tau = u > a ? p_.activationTimeConstant * (0.5 + 1.5 * a)
                           : p_.deactivationTimeConstant / (0.5 + 1.5 * a);
  return (u - a) / tau;
}

}  // namespace sinew
