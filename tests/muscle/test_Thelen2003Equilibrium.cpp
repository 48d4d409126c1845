// Thelen 2003 fiber equilibrium: the force residual at the returned length, the
// fiber velocity of the stiffness split, an independent isometric bisection, the
// lower bound, and robustness (a value or a message naming the muscle, never NaN).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "muscle/Thelen2003Model.h"
#include "tests/muscle/Thelen2003TestModels.h"

namespace sinew {
namespace {

using V = Thelen2003Variant;

/// The fiber velocity the split gives at a calc() result: the tendon takes
/// k_MT/(k_MT + k_T) of the path speed when taut (k_MT floored at 0), all when slack.
double splitFiberVelocity(const Thelen2003Model& m, const Thelen2003Result& r, double vMT) {
  const double k = std::max(r.fiberStiffnessAlongTendon, 0.0), kT = r.tendonStiffness;
  const bool taut = r.tendonLength > m.getParameters().tendonSlackLength && kT > 0;
  const double tendonShare = taut ? k / (k + kT) : 1;
  return (1 - tendonShare) * vMT * std::cos(r.pennationAngle);
}

/// F0 f_SE - F0 (a f_AL f_V + f_PE) cos(phi) with f_V the inverse at velocity vM.
double forceResidual(const Thelen2003Model& m, const Thelen2003Result& r, double vM) {
  const double F0 = m.getParameters().maxIsometricForce;
  const double fal = r.activeForceLengthMultiplier;
  const double fV = m.calcForceVelocityInverse(r.activation, fal, vM / m.calcMaxFiberVelocity(r.activation));
  return r.tendonForce - F0 * (r.activation * fal * fV + r.passiveForceMultiplier) * std::cos(r.pennationAngle);
}

struct GridStats {
  int cases = 0, failures = 0, atLowerBound = 0, jumpPoints = 0, maxIterations = 0,
      maxIsometricIterations = 0;
};

void verifyEquilibrium(const Thelen2003Model& m, double a, double lMT, double vMT,
                       const Thelen2003Model::Equilibrium& e, GridStats& stats) {
  CAPTURE(e.fiberLength);
  REQUIRE(std::isfinite(e.fiberLength));
  CHECK(e.fiberLength >= m.getMinimumFiberLength());
  stats.maxIterations = std::max(stats.maxIterations, e.iterations);
  if (vMT == 0) stats.maxIsometricIterations = std::max(stats.maxIsometricIterations, e.iterations);
  Thelen2003Result r;
  m.calc(a, e.fiberLength, lMT, vMT, r);
  const double vSplit = splitFiberVelocity(m, r, vMT);
  const double tol = m.getEquilibriumTolerance();
  if (e.atLowerBound) {
    ++stats.atLowerBound;
    CHECK(e.fiberLength == m.getMinimumFiberLength());
    CHECK(forceResidual(m, r, vSplit) <= tol);  // the tendon cannot hold the fiber longer
    return;
  }
  CHECK_FALSE(r.fiberClamped);
  const double fvFloor = m.calcNormalizedFiberVelocity(a, r.activeForceLengthMultiplier, 0);
  const double vScale = m.calcMaxFiberVelocity(a);
  const bool positiveFv = vSplit / vScale >= fvFloor;  // where the clamped inverse is the identity
  if (std::abs(e.residual) > 2 * std::max(tol, 1e-12 * r.tendonForce)) {
    // Only at a jump of a split stiffness: 4.x f_PE' at l~ = 1, <= 2.4 f_SE' at the toe.
    ++stats.jumpPoints;
    const double e0T = m.getParameters().fmaxTendonStrain;
    if (m.getVariant() == V::Current)
      CHECK(r.normalizedFiberLength == doctest::Approx(1).epsilon(1e-12));
    else
      CHECK(r.tendonStrain == doctest::Approx(0.609 * e0T).epsilon(1e-9));
    CHECK(std::abs(e.residual) <= 1e-3 * m.getParameters().maxIsometricForce);
    if (positiveFv) CHECK(forceResidual(m, r, vSplit) == doctest::Approx(e.residual).epsilon(1e-6));
    return;
  }
  CHECK(r.fiberVelocity / vScale == doctest::Approx(vSplit / vScale).epsilon(1e-5).scale(1));
  if (positiveFv)
    CHECK(std::abs(forceResidual(m, r, vSplit)) <= 2 * std::max(tol, 1e-12 * r.tendonForce));
}

void checkEquilibrium(const Thelen2003Model& m, double a, double lMT, double vMT, GridStats& stats) {
  ++stats.cases;
  try {
    verifyEquilibrium(m, a, lMT, vMT, m.calcEquilibrium(a, lMT, vMT), stats);
  } catch (const std::exception& x) {
    ++stats.failures;
    FAIL_CHECK(std::string(x.what()));
  }
}

TEST_CASE("Thelen2003 equilibrium over activations, path lengths and speeds") {
  for (V variant : {V::Current, V::Deprecated}) {
    GridStats stats;
    for (const testing::NamedMuscle& muscle : testing::equilibriumMuscles()) {
      const Thelen2003Model m(muscle.params, variant, muscle.name);
      const Thelen2003Parameters& p = muscle.params;
      const double vScale = p.maxContractionVelocity * p.optimalFiberLength;
      for (double a : {0.01, 0.03, 0.1, 0.3, 0.6, 1.0}) {
        // Shortening within the fiber's reach at f_AL = 1 (v~ at Fm = 0): 4.x reaches
        // 0.25 + 0.75a of Vmax at any f_AL; the damped <= 2.4 curve only A/(A + damping),
        // so less at short fibers, hence the smaller fractions.
        const double reach = -m.calcNormalizedFiberVelocity(a, 1, 0) * m.calcMaxFiberVelocity(a);
        const double s1 = variant == V::Current ? 0.7 : 0.1, s2 = variant == V::Current ? 0.2 : 0.03;
        for (double f : {-0.5, 0.2, 0.5, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0}) {
          for (double vMT : {-s1 * reach, -s2 * reach, 0.0, 0.05 * vScale, 0.2 * vScale, 0.5 * vScale}) {
            const double lMT = p.tendonSlackLength + f * p.optimalFiberLength;
            CAPTURE(muscle.name);
            CAPTURE(static_cast<int>(variant));
            CAPTURE(a);
            CAPTURE(lMT);
            CAPTURE(vMT);
            checkEquilibrium(m, a, lMT, vMT, stats);
          }
        }
      }
    }
    MESSAGE("variant " << static_cast<int>(variant) << ": " << stats.cases << " cases, "
                       << stats.atLowerBound << " at the lower bound, " << stats.jumpPoints
                       << " at a stiffness jump, max iterations "
                       << stats.maxIterations << " (isometric " << stats.maxIsometricIterations << ")");
    CHECK(stats.failures == 0);
    CHECK(stats.atLowerBound > 0);  // the slack paths reach it
    CHECK(stats.maxIsometricIterations <= 20);  // OpenSim's Newton limit
  }
}

/// Isometric residual written out from the public curves; v = 0 makes f_V = 1.
double isometricResidual(const Thelen2003Model& m, double a, double lM, double lMT) {
  const Thelen2003Parameters& p = m.getParameters();
  const double phi = m.calcPennationAngle(lM), lN = lM / p.optimalFiberLength;
  const double strain = (lMT - lM * std::cos(phi)) / p.tendonSlackLength - 1;
  return m.calcTendonForce(strain) -
         (a * m.calcActiveForceLength(lN) + m.calcPassiveForceLength(lN)) * std::cos(phi);
}

TEST_CASE("Thelen2003 isometric equilibrium matches an independent bisection") {
  for (const testing::NamedMuscle& muscle : testing::equilibriumMuscles()) {
    const Thelen2003Model m(muscle.params, V::Current, muscle.name);
    const Thelen2003Parameters& p = muscle.params;
    for (double a : {0.02, 0.5, 1.0}) {
      const double lMT = p.tendonSlackLength * 1.02 + p.optimalFiberLength;
      const double h = p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal);
      double lo = m.getMinimumFiberLength() + 1e-12, hi = std::hypot(h, lMT - p.tendonSlackLength);
      REQUIRE(isometricResidual(m, a, lo, lMT) > 0);
      REQUIRE(isometricResidual(m, a, hi, lMT) < 0);
      for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        (isometricResidual(m, a, mid, lMT) > 0 ? lo : hi) = mid;
      }
      CAPTURE(muscle.name);
      CAPTURE(a);
      const Thelen2003Model::Equilibrium e = m.calcEquilibrium(a, lMT, 0);
      CHECK_FALSE(e.atLowerBound);
      CHECK(e.fiberLength == doctest::Approx(0.5 * (lo + hi)).epsilon(1e-9));
    }
  }
}

TEST_CASE("Thelen2003 equilibrium at the lower bound for slack paths") {
  for (V variant : {V::Current, V::Deprecated}) {
    const Thelen2003Model tri(testing::triLong(), variant, "TRIlong");
    const Thelen2003Model bic(testing::bicLong(), variant, "BIClong");
    for (const Thelen2003Model* m : {&tri, &bic}) {
      const double ls = m->getParameters().tendonSlackLength;
      const Thelen2003Model::Equilibrium e = m->calcEquilibrium(0.5, 0.9 * ls, 0);
      CHECK(e.atLowerBound);
      CHECK(e.fiberLength == m->getMinimumFiberLength());
    }
    CHECK(bic.calcEquilibrium(0.5, 0.1, 0).fiberLength == 0);  // unpennated: lM,min = 0
  }
}

TEST_CASE("Thelen2003 equilibrium is robust: a value or a message naming the muscle") {
  int returned = 0, thrown = 0;
  for (V variant : {V::Current, V::Deprecated}) {
    for (const testing::NamedMuscle& muscle : testing::equilibriumMuscles()) {
      const Thelen2003Model m(muscle.params, variant, muscle.name);
      const Thelen2003Parameters& p = muscle.params;
      const double vScale = p.maxContractionVelocity * p.optimalFiberLength;
      for (double a : {-1.0, 0.0, 0.5, 1.0, 2.0}) {
        for (double lMT : {-0.1, 0.0, 0.5 * p.tendonSlackLength, p.tendonSlackLength + 5 * p.optimalFiberLength,
                           p.tendonSlackLength + 20 * p.optimalFiberLength, 10.0, 1e3}) {
          for (double vMT : {-50.0, -5 * vScale, -vScale, 0.0, vScale, 5 * vScale, 50.0}) {
            CAPTURE(muscle.name);
            CAPTURE(a);
            CAPTURE(lMT);
            CAPTURE(vMT);
            try {
              const Thelen2003Model::Equilibrium e = m.calcEquilibrium(a, lMT, vMT);
              ++returned;
              CHECK(std::isfinite(e.fiberLength));
              CHECK(e.fiberLength >= m.getMinimumFiberLength());
              Thelen2003Result r;
              m.calc(a, e.fiberLength, lMT, vMT, r);
              CHECK(std::isfinite(r.tendonForce));
              CHECK(!std::isnan(r.fiberVelocity));
              // Absurd paths give forces of 1e8 N from a fiber whose a f_AL is 1e-7: the
              // split velocity is then lost to cancellation; the force balance is not.
              if (e.atLowerBound)
                CHECK(e.residual <= m.getEquilibriumTolerance());
              else
                CHECK(std::abs(e.residual) <= std::max(m.getEquilibriumTolerance(),
                                                       128 * 2.2e-16 * r.tendonForce));
            } catch (const std::runtime_error& x) {
              ++thrown;
              const std::string what = x.what();
              CHECK(what.find("'" + muscle.name + "'") != std::string::npos);
              CHECK(what.find("activation") != std::string::npos);
              CHECK(what.find("path length") != std::string::npos);
              CHECK(what.find("residual") != std::string::npos);
            }
          }
        }
      }
    }
  }
  MESSAGE(returned << " returned, " << thrown << " threw");
  CHECK(returned > 0);
}

// At a = 0.01 the damped <= 2.4 curve shortens at most A/(A + 0.05) Vmax(a) lo
// <= 0.17 * 0.505 m/s with a non-negative fiber force. A path shortening at 0.5 m/s
// with a short fiber (no passive force) then has r > 0 while the tendon is taut
// and r < 0 once it is slack: no equilibrium.
TEST_CASE("Thelen2003 equilibrium: a path shortening faster than the fiber can has none") {
  const Thelen2003Model m(Thelen2003Parameters::deprecatedDefaults(), V::Deprecated, "fastPath");
  CHECK_THROWS_WITH_AS(m.calcEquilibrium(0.01, 0.25, -0.5),
                       doctest::Contains("Thelen2003Muscle_Deprecated 'fastPath': no fiber "
                                         "equilibrium at activation 0.01, path length 0.25 m, "
                                         "lengthening speed -0.5 m/s; last residual"),
                       std::runtime_error);
  CHECK_THROWS_WITH(m.calcEquilibrium(0.01, 0.25, -0.5), doctest::Contains("tendon goes slack"));
  CHECK_NOTHROW(m.calcEquilibrium(0.01, 0.25, -0.01));
}

TEST_CASE("Thelen2003 equilibrium rejects non-finite inputs, naming the muscle") {
  const Thelen2003Model m(testing::triLong(), V::Current, "TRIlong");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(m.calcEquilibrium(nan, 0.3, 0), std::invalid_argument);
  CHECK_THROWS_AS(m.calcEquilibrium(0.5, inf, 0), std::invalid_argument);
  CHECK_THROWS_WITH(m.calcEquilibrium(0.5, 0.3, nan),
                    doctest::Contains("Thelen2003Muscle 'TRIlong': calcEquilibrium needs finite inputs"));
}

}  // namespace
}  // namespace sinew
