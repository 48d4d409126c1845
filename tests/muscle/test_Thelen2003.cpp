// Thelen 2003 curves, force-velocity inversion, activation dynamics, validation
// and the full evaluation, checked against the closed forms of Thelen (2003),
// finite differences and the pennation geometry.
#include "muscle/Thelen2003Model.h"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "tests/muscle/Thelen2003TestModels.h"

namespace sinew {
namespace {

using V = Thelen2003Variant;

Thelen2003Model current(Thelen2003Parameters p = {}) { return {p, V::Current, "m"}; }
Thelen2003Model deprecated(Thelen2003Parameters p = Thelen2003Parameters::deprecatedDefaults()) {
  return {p, V::Deprecated, "m"};
}

double centralDifference(const std::function<double(double)>& f, double x, double h = 1e-6) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

/// The 4.x toe strain, eq. 3 with f_SE(e0T) = 1 and a C1 toe: 99 e0T e^3 / (166 e^3 - 67).
double toeStrain(double e0T) {
  const double e3 = std::exp(3.0);
  return 99 * e0T * e3 / (166 * e3 - 67);
}

TEST_CASE("Thelen2003 tendon curve: f_SE(e0T) = 1, toe strain and linear stiffness") {
  for (double e0T : {0.04, 0.033, 0.1}) {
    Thelen2003Parameters p;
    p.fmaxTendonStrain = e0T;
    const Thelen2003Model m = current(p);
    CHECK(m.calcTendonForce(e0T) == doctest::Approx(1).epsilon(1e-14));
    const double eToe = toeStrain(e0T);
    CHECK(eToe / e0T == doctest::Approx(0.6086).epsilon(1e-4));
    CHECK(m.calcTendonForce(eToe) == doctest::Approx(0.33).epsilon(1e-13));
    CHECK(m.calcTendonForceDerivative(eToe + 1e-3) ==
          doctest::Approx(0.67 / (e0T - eToe)).epsilon(1e-13));
    CHECK(m.calcTendonForce(0) == 0);
    CHECK(m.calcTendonForce(-0.1) == 0);
    CHECK(m.calcTendonForceDerivative(-0.1) == 0);
  }
  // The notes' figures.
  CHECK(toeStrain(0.04) == doctest::Approx(0.0243446).epsilon(1e-5));
  CHECK(toeStrain(0.033) == doctest::Approx(0.0200843).epsilon(1e-5));
  CHECK(current().calcTendonForceDerivative(0.035) == doctest::Approx(42.7968).epsilon(1e-6));
  Thelen2003Parameters p;
  p.fmaxTendonStrain = 0.033;
  CHECK(current(p).calcTendonForceDerivative(0.03) == doctest::Approx(51.8749).epsilon(1e-6));
}

TEST_CASE("Thelen2003 tendon curve is C1 at the toe and continuous at zero strain") {
  const Thelen2003Model m = current();
  const double eToe = toeStrain(0.04), d = 1e-10;
  CHECK(m.calcTendonForce(eToe + d) == doctest::Approx(m.calcTendonForce(eToe - d)).epsilon(1e-8));
  CHECK(m.calcTendonForceDerivative(eToe + d) ==
        doctest::Approx(m.calcTendonForceDerivative(eToe - d)).epsilon(1e-7));
  CHECK(std::abs(m.calcTendonForce(1e-12)) < 1e-9);
}

TEST_CASE("Thelen2003 passive and active force-length at known points") {
  const Thelen2003Model m = current();
  CHECK(m.calcPassiveForceLength(1.6) == doctest::Approx(1).epsilon(1e-14));
  CHECK(m.calcPassiveForceLength(1) == 0);
  CHECK(m.calcPassiveForceLength(0.7) == 0);
  CHECK(std::abs(m.calcPassiveForceLength(1 + 1e-12)) < 1e-12);
  CHECK(m.calcActiveForceLength(1) == 1);
  CHECK(m.calcActiveForceLength(1.5) == doctest::Approx(0.5738).epsilon(1e-4));
  CHECK(m.calcActiveForceLength(1.5) == doctest::Approx(std::exp(-0.25 / 0.45)).epsilon(1e-15));
  CHECK(m.calcActiveForceLength(0.5) == doctest::Approx(m.calcActiveForceLength(1.5)));
}

TEST_CASE("Thelen2003 Deprecated curves at known points") {
  const Thelen2003Model m = deprecated();
  const double e0T = 0.033, eToe = 0.609 * e0T;
  CHECK(m.calcTendonForce(e0T) ==
        doctest::Approx(1.712 * (e0T - eToe) / e0T + 0.333333 + 0.001 * (1 + e0T)).epsilon(1e-14));
  CHECK(m.calcTendonForce(eToe - 1e-12) ==
        doctest::Approx(0.333333 + 0.001 * (1 + eToe)).epsilon(1e-9));
  CHECK(m.calcTendonForce(eToe + 1e-12) ==
        doctest::Approx(0.333333 + 0.001 * (1 + eToe)).epsilon(1e-9));
  CHECK(m.calcTendonForce(-0.2) == doctest::Approx(0.001 * 0.8).epsilon(1e-14));
  CHECK(m.calcTendonForce(-1) == doctest::Approx(0).scale(1));
  // The old toe ends with slope 0.333333 * 3 / eToe * e^3/(e^3 - 1): a small kink.
  const double e3 = std::exp(3.0);
  CHECK(m.calcTendonForceDerivative(eToe - 1e-12) ==
        doctest::Approx(0.333333 * 3 / eToe * e3 / (e3 - 1) + 0.001).epsilon(1e-8));
  CHECK(m.calcTendonForceDerivative(eToe + 1e-6) == doctest::Approx(1.712 / e0T + 0.001));
  // Passive: exp(kPE (l - 1)/e0M) / exp(kPE), then linear from 1 at l = 1 + e0M.
  CHECK(m.calcPassiveForceLength(1) == doctest::Approx(std::exp(-4.0)).epsilon(1e-14));
  CHECK(m.calcPassiveForceLength(1.6) == doctest::Approx(1).epsilon(1e-14));
  CHECK(m.calcPassiveForceLength(1.6 + 1e-12) == doctest::Approx(1).epsilon(1e-10));
  CHECK(m.calcPassiveForceLength(2.6) == doctest::Approx(1 + 4 / 0.6).epsilon(1e-14));
  CHECK(m.calcPassiveForceLength(0.5) > 0);
  CHECK(m.calcActiveForceLength(1.5) == doctest::Approx(std::exp(-0.25 / 0.5)).epsilon(1e-15));
}

TEST_CASE("Thelen2003 curve derivatives match central differences") {
  for (const Thelen2003Model& m : {current(), deprecated(), current(testing::triLong())}) {
    CAPTURE(static_cast<int>(m.getVariant()));
    for (double l : {0.3, 0.8, 1.05, 1.3, 1.55, 1.9}) {
      CAPTURE(l);
      CHECK(m.calcActiveForceLengthDerivative(l) ==
            doctest::Approx(centralDifference([&](double x) { return m.calcActiveForceLength(x); },
                                              l)).epsilon(1e-7));
      CHECK(m.calcPassiveForceLengthDerivative(l) ==
            doctest::Approx(centralDifference([&](double x) { return m.calcPassiveForceLength(x); },
                                              l)).epsilon(1e-7).scale(1e-6));
    }
    for (double e : {-0.05, 0.005, 0.015, 0.03, 0.05}) {
      CAPTURE(e);
      CHECK(m.calcTendonForceDerivative(e) ==
            doctest::Approx(centralDifference([&](double x) { return m.calcTendonForce(x); }, e,
                                              1e-8)).epsilon(1e-6).scale(1e-6));
    }
  }
}

TEST_CASE("Thelen2003 force-velocity: isometric, concentric asymptote, extrapolations") {
  const Thelen2003Model m = current();
  for (double a : {0.01, 0.2, 0.6, 1.0}) {
    for (double fal : {0.3, 1.0}) {
      CAPTURE(a);
      CAPTURE(fal);
      const double A = a * fal;
      CHECK(m.calcNormalizedFiberVelocity(a, fal, A) == doctest::Approx(0).scale(1e-15));
      CHECK(m.calcNormalizedFiberVelocity(a, fal, 0) ==
            doctest::Approx(-(0.25 + 0.75 * a)).epsilon(1e-14));
      // Continuity of value and slope at Fm = 0 and Fm = 0.95 Flen A.
      auto v = [&](double F) { return m.calcNormalizedFiberVelocity(a, fal, F); };
      for (double F0 : {0.0, 0.95 * 1.4 * A}) {
        const double h = 1e-7 * A;
        CHECK(v(F0 + h) == doctest::Approx(v(F0 - h)).epsilon(1e-5));
        const double left = (v(F0 - h) - v(F0 - 2 * h)) / h;
        const double right = (v(F0 + 2 * h) - v(F0 + h)) / h;
        CHECK(left == doctest::Approx(right).epsilon(1e-4));
      }
      // Increasing everywhere, and linear beyond both ends.
      double previous = v(-2 * A);
      for (double F = -2 * A; F <= 3 * A; F += 0.01 * A) {
        CHECK(v(F) > previous - 1e-15);
        previous = v(F);
      }
      const double slopeLow = (v(-A) - v(-2 * A)) / A, slopeLow2 = (v(-0.5 * A) - v(-A)) / (0.5 * A);
      CHECK(slopeLow == doctest::Approx(slopeLow2).epsilon(1e-10));
    }
  }
  // Activation is clamped to [amin, 1] as in the force calculation.
  CHECK(m.calcNormalizedFiberVelocity(0, 1, 0) == doctest::Approx(-(0.25 + 0.75 * 0.01)));
  CHECK(m.calcNormalizedFiberVelocity(2, 1, 0) == doctest::Approx(-1));
}

TEST_CASE("Thelen2003 Deprecated force-velocity: damping, Vmax(a), finite-difference extrapolation") {
  const Thelen2003Model m = deprecated();
  const double d = 0.05;
  for (double a : {0.01, 0.5, 1.0}) {
    CAPTURE(a);
    const double A = a * 0.8;
    auto v = [&](double F) { return m.calcNormalizedFiberVelocity(a, 0.8, F); };
    CHECK(v(A) == doctest::Approx(0).scale(1e-15));
    CHECK(v(0) == doctest::Approx(-A / (A + d)).epsilon(1e-14));
    for (double F0 : {0.0, 0.95 * 1.8 * A}) {
      const double h = 1e-9 * A;
      CHECK(v(F0 + h) == doctest::Approx(v(F0 - h)).epsilon(1e-6));
    }
    CHECK(m.calcMaxFiberVelocity(a) ==
          doctest::Approx((a < 1 ? 5 + a * 5 : 10) * 0.1).epsilon(1e-14));
  }
  CHECK(m.calcNormalizedFiberVelocity(0, 1, -1) ==
        doctest::Approx(m.calcNormalizedFiberVelocity(1e-6, 1, -1)));
}

/// Closed-form inverses of the valid branches (each is a Moebius map of Fm).
double closedFormForce(V variant, const Thelen2003Parameters& p, double a, double fal, double v) {
  const double A = a * fal, Af = p.af, Flen = p.flen, k = (2 + 2 / Af) / (Flen - 1);
  if (variant == V::Current) {
    const double c = 0.25 + 0.75 * a;
    return v <= 0 ? A * (c + v) / (c - v / Af) : A * (c + v * k * Flen) / (c + v * k);
  }
  const double d = p.damping;
  return v <= 0 ? (A + v * (A + d)) / (1 - v / Af) : (A * (1 + v * k * Flen) + v * d) / (1 + v * k);
}

TEST_CASE("Thelen2003 force-velocity inverse is the identity and matches the closed form") {
  for (V variant : {V::Current, V::Deprecated}) {
    const Thelen2003Parameters p = variant == V::Current
                                       ? Thelen2003Parameters{}
                                       : Thelen2003Parameters::deprecatedDefaults();
    const Thelen2003Model m(p, variant, "m");
    for (double a : {0.01, 0.05, 0.3, 0.7, 1.0}) {
      for (double fal : {0.2, 0.7, 1.0}) {
        const double A = a * fal;
        for (double Fm = 0; Fm <= 2.5 * A; Fm += 0.05 * A) {
          CAPTURE(a);
          CAPTURE(fal);
          CAPTURE(Fm);
          const double v = m.calcNormalizedFiberVelocity(a, fal, Fm);
          CHECK(m.calcForceVelocityInverse(a, fal, v) * A == doctest::Approx(Fm).epsilon(1e-9).scale(A));
          const bool valid = Fm > 0 && Fm < 0.95 * p.flen * A;
          if (valid)
            CHECK(closedFormForce(variant, p, a, fal, v) == doctest::Approx(Fm).epsilon(1e-9));
        }
        // Below the concentric end the inverse is clamped at f_V = 0, as OpenSim's.
        CHECK(m.calcForceVelocityInverse(a, fal, m.calcNormalizedFiberVelocity(a, fal, -A)) == 0);
      }
    }
  }
}

TEST_CASE("Thelen2003 activation dynamics: rates and time constants") {
  const Thelen2003Model m = current();
  const double ta = 0.015, td = 0.05;
  CHECK(m.calcActivationRate(1, 0.5) == doctest::Approx(0.5 / (ta * 1.25)));
  CHECK(m.calcActivationRate(0, 0.5) == doctest::Approx(-0.5 / (td / 1.25)));
  CHECK(m.calcActivationRate(0.5, 0.5) == 0);
  // tau = 2 tau_a at a = 1 (activation); tau_d / 0.515 at a = amin (deactivation).
  CHECK(m.calcActivationRate(1.2, 1) == doctest::Approx(0.2 / (2 * ta)));
  CHECK(m.calcActivationRate(0, 0.01) == doctest::Approx(-0.01 / (td / 0.515)));
  // a is clamped to [amin, 1]; u is not.
  CHECK(m.calcActivationRate(0.5, -1) == m.calcActivationRate(0.5, 0.01));
  CHECK(m.calcActivationRate(0.5, 3) == m.calcActivationRate(0.5, 1));
  CHECK(m.calcActivationRate(2, 0.5) == doctest::Approx(1.5 / (ta * 1.25)));

  const Thelen2003Model old = deprecated();
  CHECK(old.calcActivationRate(1, 0.5) == doctest::Approx(0.5 / 0.01));
  CHECK(old.calcActivationRate(0, 0.5) == doctest::Approx(-0.5 / 0.04));
  CHECK(old.calcActivationRate(0, -0.1) == doctest::Approx(0.1 / 0.01));  // not clamped
  CHECK(old.calcActivationRate(0.3, 0.3) == 0);
}

TEST_CASE("Thelen2003 validation names the muscle, the property and the value") {
  struct Case {
    std::function<void(Thelen2003Parameters&)> breakIt;
    const char* property;
    V variant;
  };
  const Case cases[] = {
      {[](auto& p) { p.fmaxTendonStrain = -0.1; }, "FmaxTendonStrain", V::Current},
      {[](auto& p) { p.fmaxMuscleStrain = 0; }, "FmaxMuscleStrain", V::Current},
      {[](auto& p) { p.kShapeActive = 0; }, "KshapeActive", V::Current},
      {[](auto& p) { p.kShapePassive = -1; }, "KshapePassive", V::Deprecated},
      {[](auto& p) { p.af = 0; }, "Af", V::Current},
      {[](auto& p) { p.flen = 1; }, "Flen", V::Current},
      {[](auto& p) { p.fvLinearExtrapThreshold = 0.5; }, "fv_linear_extrap_threshold", V::Current},
      {[](auto& p) { p.minimumActivation = 0.005; }, "minimum_activation", V::Current},
      {[](auto& p) { p.optimalFiberLength = 0; }, "optimal_fiber_length", V::Current},
      {[](auto& p) { p.pennationAngleAtOptimal = 1.6; }, "pennation_angle_at_optimal", V::Current},
      {[](auto& p) { p.maximumPennationAngle = -0.1; }, "maximum_pennation_angle", V::Current},
      {[](auto& p) { p.activationTimeConstant = 0; }, "activation_time_constant", V::Current},
      {[](auto& p) { p.deactivationTimeConstant = -1; }, "deactivation_time_constant", V::Deprecated},
      {[](auto& p) { p.maxIsometricForce = std::nan(""); }, "max_isometric_force", V::Current},
      {[](auto& p) { p.tendonSlackLength = 0; }, "tendon_slack_length", V::Current},
      {[](auto& p) { p.maxContractionVelocity = 0; }, "max_contraction_velocity", V::Current},
      {[](auto& p) { p.maxContractionVelocity = 0; }, "Vmax", V::Deprecated},
      {[](auto& p) { p.damping = -1; }, "damping", V::Deprecated},
  };
  for (const Case& c : cases) {
    CAPTURE(c.property);
    Thelen2003Parameters p = c.variant == V::Current ? Thelen2003Parameters{}
                                                     : Thelen2003Parameters::deprecatedDefaults();
    CHECK_NOTHROW(Thelen2003Model(p, c.variant, "TRIlong"));
    c.breakIt(p);
    std::string message;
    try {
      Thelen2003Model(p, c.variant, "TRIlong");
    } catch (const std::invalid_argument& e) {
      message = e.what();
    }
    CHECK(message.find("'TRIlong'") != std::string::npos);
    CHECK(message.find(std::string("property '") + c.property + "'") != std::string::npos);
  }
  Thelen2003Parameters p;
  p.fmaxTendonStrain = -0.1;
  CHECK_THROWS_WITH_AS(Thelen2003Model(p, V::Current, "TRIlong"),
                       "Thelen2003Muscle 'TRIlong': property 'FmaxTendonStrain' = -0.1: must be > 0",
                       std::invalid_argument);
  // The Deprecated class has no minimum activation.
  p = Thelen2003Parameters::deprecatedDefaults();
  CHECK(p.minimumActivation == 0);
  CHECK_NOTHROW(Thelen2003Model(p, V::Deprecated, "old"));
}

TEST_CASE("Thelen2003 pennation geometry and minimum fiber length") {
  const Thelen2003Model tri = current(testing::triLong());
  const double lo = 0.134, phiO = 0.20943951, h = lo * std::sin(phiO);
  CHECK(tri.calcPennationAngle(lo) == doctest::Approx(phiO).epsilon(1e-14));
  CHECK(tri.getMinimumFiberLength() == doctest::Approx(h / 0.99498743710662).epsilon(1e-12));
  CHECK(tri.calcPennationAngle(tri.getMinimumFiberLength()) == doctest::Approx(std::acos(0.1)));
  CHECK(current(testing::bicLong()).getMinimumFiberLength() == 0);
  Thelen2003Parameters p = testing::triLong();
  p.maximumPennationAngle = 0;
  CHECK(current(p).getMinimumFiberLength() == doctest::Approx(0.01 * lo));
}

TEST_CASE("Thelen2003 calc: lengths, velocity kinematics and force balance") {
  for (V variant : {V::Current, V::Deprecated}) {
    const Thelen2003Parameters p = testing::triLong();
    const Thelen2003Model m(p, variant, "TRIlong");
    const double lM = 0.12, lMT = 0.262, vMT = 0.3, a = 0.6;
    Thelen2003Result r;
    m.calc(a, lM, lMT, vMT, r);
    CAPTURE(static_cast<int>(variant));
    const double phi = std::asin(p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal) / lM);
    CHECK(r.pennationAngle == doctest::Approx(phi).epsilon(1e-14));
    CHECK(r.tendonLength == doctest::Approx(lMT - lM * std::cos(phi)).epsilon(1e-14));
    CHECK(r.tendonStrain == doctest::Approx(r.tendonLength / p.tendonSlackLength - 1).epsilon(1e-14));
    CHECK(r.tendonForce == doctest::Approx(p.maxIsometricForce * m.calcTendonForce(r.tendonStrain)));
    CHECK(r.fiberForceAlongTendon == doctest::Approx(r.tendonForce).epsilon(1e-13));
    CHECK(r.fiberForce == doctest::Approx(p.maxIsometricForce *
                                          (r.activation * r.activeForceLengthMultiplier *
                                               r.forceVelocityMultiplier +
                                           r.passiveForceMultiplier)).epsilon(1e-12));
    // v~ from the curve at Fm = f_SE/cos(phi) - f_PE; vM = v~ Vmax lo.
    const double Fm = r.tendonForceMultiplier / std::cos(phi) - r.passiveForceMultiplier;
    CHECK(r.normalizedFiberVelocity ==
          doctest::Approx(m.calcNormalizedFiberVelocity(a, r.activeForceLengthMultiplier, Fm)));
    CHECK(r.fiberVelocity == doctest::Approx(r.normalizedFiberVelocity * m.calcMaxFiberVelocity(a)));
    // phi_dot and the tendon velocity from differentiating the geometry along vM.
    const double dt = 1e-7;
    auto phiAt = [&](double t) { return m.calcPennationAngle(lM + r.fiberVelocity * t); };
    auto alongTendon = [&](double t) { return (lM + r.fiberVelocity * t) * std::cos(phiAt(t)); };
    CHECK(r.pennationAngularVelocity ==
          doctest::Approx((phiAt(dt) - phiAt(-dt)) / (2 * dt)).epsilon(1e-6));
    CHECK(r.tendonVelocity ==
          doctest::Approx(vMT - (alongTendon(dt) - alongTendon(-dt)) / (2 * dt)).epsilon(1e-6));
    CHECK_FALSE(r.fiberClamped);
  }
}

TEST_CASE("Thelen2003 calc: stiffnesses match finite differences at fixed f_V") {
  for (V variant : {V::Current, V::Deprecated}) {
    const Thelen2003Parameters p = testing::triLong();
    const Thelen2003Model m(p, variant, "TRIlong");
    for (double lM : {0.1, 0.137, 0.17}) {  // not at l~ = 1, where f_PE' jumps
      const double lMT = 0.28, a = 0.7;
      Thelen2003Result r;
      m.calc(a, lM, lMT, 0.1, r);
      CAPTURE(static_cast<int>(variant));
      CAPTURE(lM);
      const double fV = r.forceVelocityMultiplier, F0 = p.maxIsometricForce;
      auto fiberForce = [&](double l) {
        const double lN = l / p.optimalFiberLength;
        return F0 * (r.activation * m.calcActiveForceLength(lN) * fV + m.calcPassiveForceLength(lN));
      };
      CHECK(r.fiberStiffness == doctest::Approx(centralDifference(fiberForce, lM, 1e-7)).epsilon(1e-6));
      auto alongTendon = [&](double l) { return l * std::cos(m.calcPennationAngle(l)); };
      const double h = 1e-7;
      const double dForce = fiberForce(lM + h) * std::cos(m.calcPennationAngle(lM + h)) -
                            fiberForce(lM - h) * std::cos(m.calcPennationAngle(lM - h));
      CHECK(r.fiberStiffnessAlongTendon ==
            doctest::Approx(dForce / (alongTendon(lM + h) - alongTendon(lM - h))).epsilon(1e-6));
      auto tendonForce = [&](double path) {
        Thelen2003Result s;
        m.calc(a, lM, path, 0.1, s);
        return s.tendonForce;
      };
      CHECK(r.tendonStiffness == doctest::Approx(centralDifference(tendonForce, lMT, 1e-8)).epsilon(1e-6));
    }
  }
}

TEST_CASE("Thelen2003 calc: the unilateral clamp at the minimum fiber length") {
  const Thelen2003Model m = current(testing::triLong());
  const double lMin = m.getMinimumFiberLength();
  Thelen2003Result r;
  m.calc(0.5, 0.5 * lMin, 0.1, -0.4, r);  // slack tendon: the fiber would shorten
  CHECK(r.fiberClamped);
  CHECK(r.fiberLength == lMin);
  CHECK(r.pennationAngle == doctest::Approx(std::acos(0.1)));
  CHECK(r.fiberVelocity == 0);
  CHECK(r.pennationAngularVelocity == 0);
  CHECK(r.tendonVelocity == -0.4);
  CHECK(r.forceVelocityMultiplier == 1);
  CHECK(r.fiberForce == 0);
  CHECK(r.fiberStiffness == 0);
  CHECK(r.tendonForce == doctest::Approx(798.52 * m.calcTendonForce(r.tendonStrain)));
  // A taut tendon pulls the fiber longer: no clamp even at the minimum length.
  m.calc(0.01, lMin, 0.4, 0, r);
  CHECK_FALSE(r.fiberClamped);
  CHECK(r.fiberVelocity > 0);
}

}  // namespace
}  // namespace sinew
