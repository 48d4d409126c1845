#include "engine/integrators/DormandPrince54Integrator.h"

namespace sinew {
namespace {

// Butcher tableau (Hairer, Norsett & Wanner I, table 5.2).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                 a64 = 49.0 / 176, a65 = -5103.0 / 18656;
// 5th-order weights (also row 7 of the tableau: first same as last).
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// b - bhat, bhat the embedded 4th-order weights.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                 e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
// Dense output (Hairer, Norsett & Wanner I, section II.6, after Shampine 1986).
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

}  // namespace

DormandPrince54Integrator::DormandPrince54Integrator(const System& system) : Integrator(system) {
  for (Vector* v : {&ytmp_, &y1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &r2_, &r3_, &r4_, &r5_})
    v->setZero(ny());
}

void DormandPrince54Integrator::attemptStep(double t0, double t1) {
  const double h = t1 - t0;
  const Vector& y0 = getY0();
  const Vector& k1 = getF0();
  ytmp_.noalias() = y0 + (h * a21) * k1;
  evaluate(t0 + c2 * h, ytmp_, k2_);
  ytmp_.noalias() = y0 + h * (a31 * k1 + a32 * k2_);
  evaluate(t0 + c3 * h, ytmp_, k3_);
  ytmp_.noalias() = y0 + h * (a41 * k1 + a42 * k2_ + a43 * k3_);
  evaluate(t0 + c4 * h, ytmp_, k4_);
  ytmp_.noalias() = y0 + h * (a51 * k1 + a52 * k2_ + a53 * k3_ + a54 * k4_);
  evaluate(t0 + c5 * h, ytmp_, k5_);
  ytmp_.noalias() = y0 + h * (a61 * k1 + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
  evaluate(t1, ytmp_, k6_);
  y1_.noalias() = y0 + h * (b1 * k1 + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
  evaluate(t1, y1_, k7_);  // the candidate, and next step's k1
  setEndDerivative(k7_);
  updErrorEstimate() =
      (h * (e1 * k1 + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_)).cwiseAbs();
}

// y(t0 + s h) = y0 + s (r2 + (1 - s) (r3 + s (r4 + (1 - s) r5))): a cubic Hermite on
// (y0, k1) and (y1, k7) plus the quartic correction r5.
void DormandPrince54Integrator::acceptStep() {
  const double h = getAdvancedState().getTime() - getT0();
  const Vector& y0 = getY0();
  const Vector& k1 = getF0();
  r2_.noalias() = y1_ - y0;
  r3_.noalias() = h * k1 - r2_;
  r4_.noalias() = r2_ - h * k7_ - r3_;
  r5_.noalias() = h * (d1 * k1 + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
}

void DormandPrince54Integrator::interpolate(double t, Vector& y) const {
  const double h = getAdvancedState().getTime() - getT0();
  const double s = (t - getT0()) / h, s1 = 1 - s;
  y.noalias() = getY0() + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
}

}  // namespace sinew
