// Thelen (2003) muscle: curves, pennation, force-velocity inversion, activation
// dynamics and the fiber equilibrium. Equation numbers refer to Thelen (2003),
// J. Biomech. Eng. 125(1):70-77; the 4.x details (extrapolation, clamps,
// velocity split) follow OpenSim's Thelen2003Muscle as the header describes.
#include "muscle/Thelen2003Model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sinew {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kSignificantReal = 2.0097183471152322e-14;  // eps^(7/8), as Simbody's
constexpr double kPi = 3.14159265358979323846;
constexpr double kToeShape = 3;         // kToe, eq. 3 (both variants)
constexpr double kDeprecatedMinActivation = 1e-6;
constexpr double kDeprecatedFdStep = 1e-6;  // the Deprecated extrapolation's finite difference
/// Floor of a f_AL in the force-velocity curve: it only acts where f_AL underflows
/// (|l~ - 1| > ~3 for gamma 0.45), where Thelen's v~ would divide by zero.
constexpr double kMinActiveCapacity = 1e-12;
constexpr int kMaxInverseIterations = 100;
constexpr int kMaxEquilibriumIterations = 300;
constexpr int kMaxBracketExpansions = 64;

std::string className(Thelen2003Variant v) {
  return v == Thelen2003Variant::Current ? "Thelen2003Muscle" : "Thelen2003Muscle_Deprecated";
}

}  // namespace

Thelen2003Parameters Thelen2003Parameters::deprecatedDefaults() {
  Thelen2003Parameters p;
  p.activationTimeConstant = 0.01;
  p.deactivationTimeConstant = 0.04;
  p.minimumActivation = 0;
  p.maxContractionVelocity = 10;
  p.maxContractionVelocityAtLowActivation = 5;
  p.fmaxTendonStrain = 0.033;
  p.fmaxMuscleStrain = 0.6;
  p.kShapeActive = 0.5;
  p.kShapePassive = 4;
  p.damping = 0.05;
  p.af = 0.3;
  p.flen = 1.8;
  return p;
}

Thelen2003Model::Thelen2003Model(const Thelen2003Parameters& p, Thelen2003Variant v,
                                 std::string muscleName)
    : p_(p), variant_(v), name_(std::move(muscleName)) {
  validate();
  pennated_ = p_.pennationAngleAtOptimal > kSignificantReal;
  parallelogramHeight_ = pennated_ ? p_.optimalFiberLength * std::sin(p_.pennationAngleAtOptimal) : 0;
  minFiberLength_ = p_.maximumPennationAngle > kSignificantReal
                        ? parallelogramHeight_ / std::sin(p_.maximumPennationAngle)
                        : 0.01 * p_.optimalFiberLength;
  sinPhiMax_ = std::sin(p_.maximumPennationAngle);
  cosPhiMax_ = std::cos(p_.maximumPennationAngle);
  passiveScale_ = 1 / std::expm1(p_.kShapePassive);
  lengtheningShape_ = (2 + 2 / p_.af) / (p_.flen - 1);
  const double e0 = p_.fmaxTendonStrain;
  if (variant_ == Thelen2003Variant::Current) {  // eq. 3 with f_SE(e0T) = 1 and C1 at the toe
    const double e3 = std::exp(kToeShape);
    toeStrain_ = 99 * e0 * e3 / (166 * e3 - 67);
    toeForce_ = 0.33;
    linearStiffness_ = 0.67 / (e0 - toeStrain_);
  } else {
    toeStrain_ = 0.609 * e0;
    toeForce_ = 0.333333;
    linearStiffness_ = 1.712 / e0;
  }
  inverseOptimalFiberLength_ = 1 / p_.optimalFiberLength;
  inverseTendonSlackLength_ = 1 / p_.tendonSlackLength;
  inverseActiveShape_ = 1 / p_.kShapeActive;
  toeRate_ = kToeShape / toeStrain_;
  toeScale_ = toeForce_ / std::expm1(kToeShape);
  inverseAf_ = 1 / p_.af;
}

void Thelen2003Model::validate() const {
  const bool current = variant_ == Thelen2003Variant::Current;
  auto require = [&](bool ok, const char* property, double value, const char* expected) {
    if (ok && std::isfinite(value)) return;
    std::ostringstream os;
    os << className(variant_) << " '" << name_ << "': property '" << property << "' = " << value
       << ": must be " << expected;
    throw std::invalid_argument(os.str());
  };
  const Thelen2003Parameters& p = p_;
  require(p.maxIsometricForce > 0, "max_isometric_force", p.maxIsometricForce, "> 0");
  require(p.optimalFiberLength > 0, "optimal_fiber_length", p.optimalFiberLength, "> 0");
  require(p.tendonSlackLength > 0, "tendon_slack_length", p.tendonSlackLength, "> 0");
  require(p.pennationAngleAtOptimal >= 0 && p.pennationAngleAtOptimal < kPi / 2,
          "pennation_angle_at_optimal", p.pennationAngleAtOptimal, "in [0, pi/2)");
  require(p.maximumPennationAngle >= 0 && p.maximumPennationAngle <= kPi / 2,
          "maximum_pennation_angle", p.maximumPennationAngle, "in [0, pi/2]");
  require(p.maxContractionVelocity > 0, current ? "max_contraction_velocity" : "Vmax",
          p.maxContractionVelocity, "> 0");
  require(p.activationTimeConstant > 0, "activation_time_constant", p.activationTimeConstant, "> 0");
  require(p.deactivationTimeConstant > 0, "deactivation_time_constant",
          p.deactivationTimeConstant, "> 0");
  if (current) {
    require(p.minimumActivation >= 0.01 && p.minimumActivation < 1, "minimum_activation",
            p.minimumActivation, "in [0.01, 1)");
  } else {
    require(p.maxContractionVelocityAtLowActivation > 0, "Vmax0",
            p.maxContractionVelocityAtLowActivation, "> 0");
    require(p.damping >= 0, "damping", p.damping, ">= 0");
  }
  require(p.fmaxTendonStrain > 0, "FmaxTendonStrain", p.fmaxTendonStrain, "> 0");
  require(p.fmaxMuscleStrain > 0, "FmaxMuscleStrain", p.fmaxMuscleStrain, "> 0");
  require(p.kShapeActive > 0, "KshapeActive", p.kShapeActive, "> 0");
  require(p.kShapePassive > 0, "KshapePassive", p.kShapePassive, "> 0");
  require(p.af > 0, "Af", p.af, "> 0");
  require(p.flen > 1, "Flen", p.flen, "> 1");
  require(p.fvLinearExtrapThreshold > 1 / p.flen && p.fvLinearExtrapThreshold < 1,
          "fv_linear_extrap_threshold", p.fvLinearExtrapThreshold, "in (1/Flen, 1)");
}

double Thelen2003Model::getEquilibriumTolerance() const {
  return std::max(1e-8 * p_.maxIsometricForce, 10 * kSignificantReal);
}

// --- Curves ----------------------------------------------------------------

// Eq. 5: Gaussian active force-length.
double Thelen2003Model::calcActiveForceLength(double l) const {
  return std::exp(-(l - 1) * (l - 1) * inverseActiveShape_);
}

double Thelen2003Model::calcActiveForceLengthDerivative(double l) const {
  return -2 * (l - 1) / p_.kShapeActive * calcActiveForceLength(l);
}

// Eq. 4: exponential passive force-length (4.x: minus 1, zero below l~ = 1;
// Deprecated: no minus 1, linear beyond l~ = 1 + e0M with matching slope).
double Thelen2003Model::calcPassiveForceLength(double l) const {
  const double k = p_.kShapePassive, e0 = p_.fmaxMuscleStrain;
  if (variant_ == Thelen2003Variant::Current)
    return l > 1 ? std::expm1(k * (l - 1) / e0) * passiveScale_ : 0;
  if (l > 1 + e0) return 1 + k / e0 * (l - 1 - e0);
  return std::exp(k * (l - 1) / e0 - k);
}

double Thelen2003Model::calcPassiveForceLengthDerivative(double l) const {
  const double k = p_.kShapePassive, e0 = p_.fmaxMuscleStrain;
  if (variant_ == Thelen2003Variant::Current)
    return l > 1 ? k / e0 * std::exp(k * (l - 1) / e0) / std::expm1(k) : 0;
  if (l > 1 + e0) return k / e0;
  return k / e0 * std::exp(k * (l - 1) / e0 - k);
}

// Eq. 3: exponential toe then linear; the Deprecated curve adds 0.001 (1 + e).
double Thelen2003Model::calcTendonForce(double e) const {
  double f = 0;
  if (e > toeStrain_)
    f = linearStiffness_ * (e - toeStrain_) + toeForce_;
  else if (e > 0)
    f = toeScale_ * std::expm1(toeRate_ * e);
  if (variant_ == Thelen2003Variant::Deprecated) f += 0.001 * (1 + e);
  return f;
}

double Thelen2003Model::calcTendonForceDerivative(double e) const {
  double df = 0;
  if (e > toeStrain_)
    df = linearStiffness_;
  else if (e > 0)
    df = toeForce_ * kToeShape / toeStrain_ * std::exp(kToeShape * e / toeStrain_) /
         std::expm1(kToeShape);
  if (variant_ == Thelen2003Variant::Deprecated) df += 0.001;
  return df;
}

// --- Force-velocity (eqs. 6, 7 inverted: v~ as a function of Fm) ------------

double Thelen2003Model::forceActivation(double a) const {
  if (variant_ == Thelen2003Variant::Current) return std::clamp(a, p_.minimumActivation, 1.0);
  return std::max(a, kDeprecatedMinActivation);
}

double Thelen2003Model::activeCapacity(double aEff, double fal) const {
  return std::max(aEff * fal, kMinActiveCapacity);
}

double Thelen2003Model::calcMaxFiberVelocity(double activation) const {
  const double vmax = p_.maxContractionVelocity;
  if (variant_ == Thelen2003Variant::Current) return vmax * p_.optimalFiberLength;
  const double a = forceActivation(activation);
  const double vmax0 = p_.maxContractionVelocityAtLowActivation;
  return (a < 1 ? vmax0 + a * (vmax - vmax0) : vmax) * p_.optimalFiberLength;
}

// 4.x: v~ = (0.25 + 0.75a)(Fm - A)/b, extrapolated with the analytic slope
// below Fm = 0 and above Fm = threshold Flen A.
inline Thelen2003Model::VelocityAndSlope Thelen2003Model::currentVelocityCurve(
    double aEff, double A, double Fm) const {
  const double c = 0.25 + 0.75 * aEff, Af = p_.af, Flen = p_.flen;
  const double k = lengtheningShape_;
  auto shortening = [&](double F) {
    const double b = A + F * inverseAf_;
    return VelocityAndSlope{c * (F - A) / b, c / b - c * (F - A) / (Af * b * b)};
  };
  auto lengthening = [&](double F) {
    const double b = k * (A * Flen - F);
    return VelocityAndSlope{c * (F - A) / b, c / b + c * (F - A) * k / (b * b)};
  };
  const double Fhigh = p_.fvLinearExtrapThreshold * Flen * A;
  if (Fm < 0) {
    const VelocityAndSlope s = shortening(0);
    return {s.value + s.slope * Fm, s.slope};
  }
  if (Fm <= A) return shortening(Fm);
  if (Fm < Fhigh) return lengthening(Fm);
  const VelocityAndSlope s = lengthening(Fhigh);
  return {s.value + s.slope * (Fm - Fhigh), s.slope};
}

// <= 2.4: damping in the denominators, extrapolation slopes by finite differences.
Thelen2003Model::VelocityAndSlope Thelen2003Model::deprecatedVelocityCurve(double A,
                                                                           double Fm) const {
  const double Af = p_.af, Flen = p_.flen, d = p_.damping;
  const double k = lengtheningShape_;
  auto shortening = [&](double F) {
    const double b = A + F / Af + d;
    return VelocityAndSlope{(F - A) / b, 1 / b - (F - A) / (Af * b * b)};
  };
  auto lengthening = [&](double F) {
    const double b = k * (A * Flen - F) + d;
    return VelocityAndSlope{(F - A) / b, 1 / b + (F - A) * k / (b * b)};
  };
  auto line = [](double F0, VelocityAndSlope v0, double F1, VelocityAndSlope v1, double F) {
    const double slope = (v1.value - v0.value) / (F1 - F0);
    return VelocityAndSlope{v0.value + slope * (F - F0), slope};
  };
  const double thr = p_.fvLinearExtrapThreshold;
  if (Fm < A) {
    if (Fm >= 0) return shortening(Fm);
    return line(0, shortening(0), kDeprecatedFdStep, shortening(kDeprecatedFdStep), Fm);
  }
  if (Fm < thr * A * Flen) return lengthening(Fm);
  const double F0 = thr * A * Flen, F1 = (thr + kDeprecatedFdStep) * A * Flen;
  return line(F0, lengthening(F0), F1, lengthening(F1), Fm);
}

inline Thelen2003Model::VelocityAndSlope Thelen2003Model::velocityCurve(double aEff, double fal,
                                                                        double Fm) const {
  const double A = activeCapacity(aEff, fal);
  return variant_ == Thelen2003Variant::Current ? currentVelocityCurve(aEff, A, Fm)
                                                : deprecatedVelocityCurve(A, Fm);
}

double Thelen2003Model::calcNormalizedFiberVelocity(double activation, double fal,
                                                    double Fm) const {
  return velocityCurve(forceActivation(activation), fal, Fm).value;
}

// Newton on Fm from Fm = A (f_V = 1), as OpenSim's calcfvInv, kept inside the
// bracket that the signs of v~(Fm) - target establish (v~ is increasing in Fm).
double Thelen2003Model::velocityDependentForce(double aEff, double fal, double target) const {
  const double A = activeCapacity(aEff, fal);
  const double tolerance = 1e-13 * std::max(1.0, std::abs(target));
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  double F = A;
  for (int i = 0; i < kMaxInverseIterations; ++i) {
    const VelocityAndSlope v = velocityCurve(aEff, fal, F);
    const double g = v.value - target;
    if (std::abs(g) <= tolerance) break;
    (g < 0 ? lo : hi) = F;
    double next = F - g / v.slope;
    if (!(next > lo && next < hi)) {
      if (!std::isfinite(lo) || !std::isfinite(hi)) break;  // cannot happen: slope > 0
      next = 0.5 * (lo + hi);
    }
    if (std::abs(next - F) <= 4 * kEps * std::max(std::abs(F), A)) {
      F = next;
      break;
    }
    F = next;
  }
  return F;
}

double Thelen2003Model::calcForceVelocityInverse(double activation, double fal,
                                                 double normalizedFiberVelocity) const {
  const double aEff = forceActivation(activation);
  const double Fm = velocityDependentForce(aEff, fal, normalizedFiberVelocity);
  return std::max(0.0, Fm / activeCapacity(aEff, fal));
}

// --- Pennation (fixed-width parallelogram) and stiffness --------------------

double Thelen2003Model::calcPennationAngle(double fiberLength) const {
  if (!pennated_) return 0;
  const double phiMax = p_.maximumPennationAngle;
  if (fiberLength <= minFiberLength_) return phiMax;
  const double s = parallelogramHeight_ / fiberLength;
  return s >= sinPhiMax_ ? phiMax : std::asin(s);
}

Thelen2003Model::Geometry Thelen2003Model::calcGeometry(double fiberLength,
                                                        double pathLength) const {
  Geometry g;
  g.fiberLength = std::max(minFiberLength_, fiberLength);
  // sin and cos of phi = asin(h / lM) in closed form, clamped at phi_max as
  // calcPennationAngle is (phi_max's are precomputed); the angle itself is left
  // to calc(), which reports it.
  const double sinUnclamped = pennated_ ? parallelogramHeight_ / g.fiberLength : 0;
  if (!pennated_) {
    g.sinPhi = 0;
    g.cosPhi = 1;
  } else if (g.fiberLength <= minFiberLength_ || sinUnclamped >= sinPhiMax_) {
    g.sinPhi = sinPhiMax_;
    g.cosPhi = cosPhiMax_;
  } else {
    g.sinPhi = sinUnclamped;
    g.cosPhi = std::sqrt(1 - g.sinPhi * g.sinPhi);
  }
  g.tendonLength = pathLength - g.fiberLength * g.cosPhi;
  return g;
}

// dF_M/dlM = F0 (a f_V f_AL' + f_PE') / lo, with a f_V = Fm / f_AL written so that an
// underflowed f_AL gives 0 rather than 0 * inf.
double Thelen2003Model::fiberStiffness(double aEff, double lNorm, double fal, double Fm) const {
  const double factor = aEff * calcActiveForceLengthDerivative(lNorm) / activeCapacity(aEff, fal);
  const double active = factor == 0 ? 0 : Fm * factor;
  return p_.maxIsometricForce * (active + calcPassiveForceLengthDerivative(lNorm)) /
         p_.optimalFiberLength;
}

// Constant-height parallelogram: d(F cos phi)/d(lM cos phi) = k cos^2 + F sin^2 / lM.
double Thelen2003Model::fiberStiffnessAlongTendon(const Geometry& g, double kFiber,
                                                  double fiberForce) const {
  const double c2 = g.cosPhi * g.cosPhi;
  if (!pennated_ || g.sinPhi == 0) return kFiber * c2;
  return kFiber * c2 + fiberForce * g.sinPhi * g.sinPhi / g.fiberLength;
}

double Thelen2003Model::tendonStiffness(double tendonStrain) const {
  return p_.maxIsometricForce * calcTendonForceDerivative(tendonStrain) / p_.tendonSlackLength;
}

// --- Full evaluation -------------------------------------------------------

// Inline: calcDynamics keeps only three of its results.
inline Thelen2003Model::Core Thelen2003Model::calcCore(double activation, double fiberLength,
                                                       double pathLength) const {
  Core c;
  c.aEff = forceActivation(activation);
  c.g = calcGeometry(fiberLength, pathLength);
  c.normalizedFiberLength = normalizedFiberLength(c.g.fiberLength);
  c.tendonStrain = tendonStrain(c.g.tendonLength);
  c.fal = calcActiveForceLength(c.normalizedFiberLength);
  c.fpe = calcPassiveForceLength(c.normalizedFiberLength);
  c.fse = calcTendonForce(c.tendonStrain);
  // Velocity: invert the force-velocity curve at Fm = f_SE/cos(phi) - f_PE.
  c.Fm = c.fse / c.g.cosPhi - c.fpe;
  c.vNorm = velocityCurve(c.aEff, c.fal, c.Fm).value;
  c.vM = c.vNorm * calcMaxFiberVelocity(c.aEff);
  c.clamped = fiberLength <= minFiberLength_ && c.vNorm <= 0;
  return c;
}

Thelen2003Dynamics Thelen2003Model::calcDynamics(double activation, double fiberLength,
                                                 double pathLength) const {
  const Core c = calcCore(activation, fiberLength, pathLength);
  return {p_.maxIsometricForce * c.fse, c.clamped ? 0 : c.vM};
}

void Thelen2003Model::calc(double activation, double fiberLength, double pathLength,
                           double pathSpeed, Thelen2003Result& out, bool withStiffness) const {
  const double F0 = p_.maxIsometricForce;
  const Core c = calcCore(activation, fiberLength, pathLength);
  const Geometry& g = c.g;
  const double aEff = c.aEff, fal = c.fal, fpe = c.fpe, fse = c.fse, Fm = c.Fm;
  const double vNorm = c.vNorm, vM = c.vM;
  out.activation = aEff;
  out.fiberLength = g.fiberLength;
  out.pennationAngle = calcPennationAngle(g.fiberLength);
  out.tendonLength = g.tendonLength;
  out.normalizedFiberLength = c.normalizedFiberLength;
  out.tendonStrain = c.tendonStrain;
  out.activeForceLengthMultiplier = fal;
  out.passiveForceMultiplier = fpe;
  out.tendonForceMultiplier = fse;

  const double phiDot = pennated_ ? -(vM / g.fiberLength) * (g.sinPhi / g.cosPhi) : 0;
  const double vMAlongTendon = vM * g.cosPhi - g.fiberLength * g.sinPhi * phiDot;
  out.fiberClamped = c.clamped;
  out.tendonForce = F0 * fse;
  out.passiveFiberForce = F0 * fpe;
  if (out.fiberClamped) {
    out.forceVelocityMultiplier = 1;
    out.fiberVelocity = out.normalizedFiberVelocity = out.pennationAngularVelocity = 0;
    out.fiberVelocityAlongTendon = 0;
    out.tendonVelocity = pathSpeed;
    out.fiberForce = out.activeFiberForce = out.fiberForceAlongTendon = 0;
    out.fiberStiffness = out.fiberStiffnessAlongTendon = out.tendonStiffness = 0;
    return;
  }
  out.forceVelocityMultiplier = Fm / activeCapacity(aEff, fal);
  out.fiberVelocity = vM;
  out.normalizedFiberVelocity = vNorm;
  out.pennationAngularVelocity = phiDot;
  out.fiberVelocityAlongTendon = vMAlongTendon;
  out.tendonVelocity = pathSpeed - vMAlongTendon;
  // F_M = F0 (a f_AL f_V + f_PE) = F0 f_SE / cos(phi) by the definition of f_V.
  out.activeFiberForce = F0 * Fm;
  out.fiberForce = F0 * fse / g.cosPhi;
  out.fiberForceAlongTendon = out.fiberForce * g.cosPhi;
  if (!withStiffness) {
    out.fiberStiffness = out.fiberStiffnessAlongTendon = out.tendonStiffness = 0;
    return;
  }
  out.fiberStiffness = fiberStiffness(aEff, out.normalizedFiberLength, fal, Fm);
  out.fiberStiffnessAlongTendon = fiberStiffnessAlongTendon(g, out.fiberStiffness, out.fiberForce);
  out.tendonStiffness = tendonStiffness(out.tendonStrain);
}

// --- Equilibrium -----------------------------------------------------------

// The fiber's share of the path speed: the tendon takes vT = k_MT/(k_MT + k_T) vMT
// when taut (k_MT floored at 0), all of vMT when slack; vM = (vMT - vT) cos(phi).
double Thelen2003Model::splitFiberVelocity(const Geometry& g, double kAlongTendon,
                                           double kTendon, double pathSpeed) const {
  const double k = std::max(kAlongTendon, 0.0);
  double tendonShare = 1;
  if (g.tendonLength > p_.tendonSlackLength && kTendon > 0)
    tendonShare = std::isinf(k) ? 1 : k / (k + kTendon);
  return (1 - tendonShare) * pathSpeed * g.cosPhi;
}

// r(lM) = F0 f_SE - F0 (a f_AL f_V + f_PE) cos(phi), with f_V at the split velocity.
// The split's stiffness uses f_V of the force balance at lM, so r is a function of
// lM alone and equals it at the root. slope = dr/dlM at fixed f_V.
Thelen2003Model::Residual Thelen2003Model::calcResidual(double aEff, double fiberLength,
                                                        double pathLength, double pathSpeed) const {
  const double F0 = p_.maxIsometricForce;
  const Geometry g = calcGeometry(fiberLength, pathLength);
  const double lNorm = normalizedFiberLength(g.fiberLength);
  const double strain = tendonStrain(g.tendonLength);
  const double fal = calcActiveForceLength(lNorm), fpe = calcPassiveForceLength(lNorm);
  const double fse = calcTendonForce(strain);
  const double kT = tendonStiffness(strain);

  const double FmBalance = fse / g.cosPhi - fpe;
  const double kBalance = fiberStiffnessAlongTendon(
      g, fiberStiffness(aEff, lNorm, fal, FmBalance), F0 * fse / g.cosPhi);
  const double vM = splitFiberVelocity(g, kBalance, kT, pathSpeed);
  const double Fm = velocityDependentForce(aEff, fal, vM / calcMaxFiberVelocity(aEff));

  Residual r;
  const double fiberForce = F0 * (Fm + fpe);
  r.tendonForce = F0 * fse;
  r.fiberForceAlongTendon = fiberForce * g.cosPhi;
  r.value = r.tendonForce - r.fiberForceAlongTendon;
  const double kFiber =
      fiberStiffnessAlongTendon(g, fiberStiffness(aEff, lNorm, fal, Fm), fiberForce);
  r.slope = -(kT + kFiber) / g.cosPhi;
  return r;
}

// The fiber length at which the tendon carries no force: lT = ls (Current) or
// lT = 0 (Deprecated, whose tendon keeps 0.001 (1 + e) down to e = -1).
double Thelen2003Model::upperBracket(double pathLength) const {
  const double forceFreeTendon =
      variant_ == Thelen2003Variant::Current ? p_.tendonSlackLength : 0;
  const double alongTendon = pathLength - forceFreeTendon;
  if (alongTendon <= 0) return minFiberLength_;
  return pennated_ ? std::hypot(parallelogramHeight_, alongTendon) : alongTendon;
}

[[noreturn]] void Thelen2003Model::throwNoEquilibrium(const EquilibriumInputs& in,
                                                     double residual, int iterations,
                                                     const char* why) const {
  std::ostringstream os;
  os << className(variant_) << " '" << name_ << "': no fiber equilibrium at activation "
     << in.activation << ", path length " << in.pathLength << " m, lengthening speed "
     << in.pathSpeed << " m/s; last residual " << residual << " N (tolerance "
     << getEquilibriumTolerance() << " N) after " << iterations << " iterations; " << why;
  throw std::runtime_error(os.str());
}

bool Thelen2003Model::isConverged(const Residual& r) const {
  const double roundoff =
      64 * kEps * (std::abs(r.tendonForce) + std::abs(r.fiberForceAlongTendon));
  return std::isfinite(r.value) && std::abs(r.value) <= std::max(getEquilibriumTolerance(), roundoff);
}

// The bracket's upper end: the tendon-force-free length, doubled (from lM,min) while
// r > 0 there. Throws if r stays > 0.
double Thelen2003Model::bracketEquilibrium(const EquilibriumInputs& in, double aEff,
                                           Residual& rHi) const {
  const double lo = minFiberLength_;
  double hi = upperBracket(in.pathLength);
  if (!(hi > lo)) hi = lo + p_.optimalFiberLength;
  rHi = calcResidual(aEff, hi, in.pathLength, in.pathSpeed);
  for (int i = 0; i < kMaxBracketExpansions && rHi.value > 0; ++i) {
    hi = lo + 2 * (hi - lo);
    rHi = calcResidual(aEff, hi, in.pathLength, in.pathSpeed);
  }
  if (std::isnan(rHi.value)) throwNoEquilibrium(in, rHi.value, 0, "the residual is NaN");
  if (rHi.value > 0)
    throwNoEquilibrium(in, rHi.value, 0, "the tendon force exceeds the fiber force at every length");
  return hi;
}

// Safeguarded Newton (Numerical Recipes' rtsafe) on [lo, hi] with r(lo) > 0 > r(hi):
// bisect when Newton leaves the bracket or its step is not half the step before last
// (which also stops a slow crawl down the passive exponential). Starts where OpenSim
// does (lT = 1.01 ls).
Thelen2003Model::Equilibrium Thelen2003Model::solveOnBracket(const EquilibriumInputs& in,
                                                             double aEff, double lo,
                                                             double hi) const {
  const double alongTendon = in.pathLength - 1.01 * p_.tendonSlackLength;
  double x = pennated_ ? std::hypot(parallelogramHeight_, alongTendon) : alongTendon;
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  double last = 0, step = hi - lo, stepBefore = step;
  int iterations = 0;
  while (iterations < kMaxEquilibriumIterations) {
    ++iterations;
    const Residual r = calcResidual(aEff, x, in.pathLength, in.pathSpeed);
    last = r.value;
    if (isConverged(r)) return {x, false, iterations, r.value};
    (r.value > 0 ? lo : hi) = x;
    double next = x - r.value / r.slope;
    const bool newtonOk = std::isfinite(next) && next > lo && next < hi &&
                          std::abs(next - x) <= 0.5 * stepBefore;
    if (!newtonOk) next = 0.5 * (lo + hi);
    stepBefore = step;
    step = std::abs(next - x);
    if (hi - lo <= 4 * kEps * hi) break;
    x = next;
  }
  if (hi - lo > 4 * kEps * hi) throwNoEquilibrium(in, last, iterations, "the iteration limit was reached");
  const double tendonLength = calcGeometry(x, in.pathLength).tendonLength;
  if (std::abs(tendonLength - p_.tendonSlackLength) <= 1e-6 * p_.tendonSlackLength)
    throwNoEquilibrium(in, last, iterations,
                       "the path shortens faster than the fiber can at this activation: the "
                       "residual jumps from > 0 to < 0 where the tendon goes slack");
  // A jump of a stiffness in the velocity split (4.x f_PE' at l~ = 1, <= 2.4 f_SE' at the
  // toe): the residual changes sign there without a root. The jump point is the
  // equilibrium; its residual, bounded by the jump, is reported.
  return {x, false, iterations, last};
}

// Converged when |r| <= max(tolerance, 64 eps (|F_T| + |F_M cos(phi)|)), the latter
// for huge forces. At the lower bound when r(lM,min) <= tolerance.
Thelen2003Model::Equilibrium Thelen2003Model::calcEquilibrium(double activation,
                                                              double pathLength,
                                                              double pathSpeed) const {
  const EquilibriumInputs in{activation, pathLength, pathSpeed};
  if (!std::isfinite(activation) || !std::isfinite(pathLength) || !std::isfinite(pathSpeed)) {
    std::ostringstream os;
    os << className(variant_) << " '" << name_ << "': calcEquilibrium needs finite inputs; got "
       << "activation " << activation << ", path length " << pathLength
       << " m, lengthening speed " << pathSpeed << " m/s";
    throw std::invalid_argument(os.str());
  }
  const double aEff = forceActivation(activation);
  const double lo = minFiberLength_;
  const Residual rLo = calcResidual(aEff, lo, pathLength, pathSpeed);
  if (std::isnan(rLo.value)) throwNoEquilibrium(in, rLo.value, 0, "the residual is NaN");
  if (rLo.value <= getEquilibriumTolerance()) return {lo, true, 0, rLo.value};
  Residual rHi{};
  const double hi = bracketEquilibrium(in, aEff, rHi);
  if (isConverged(rHi)) return {hi, false, 0, rHi.value};
  return solveOnBracket(in, aEff, lo, hi);
}

}  // namespace sinew
