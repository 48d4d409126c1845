#include "engine/integrators/RungeKutta4Integrator.h"

namespace sinew {

RungeKutta4Integrator::RungeKutta4Integrator(const System& system, double stepSize)
    : Integrator(system) {
  setInitialStepSize(stepSize);
  for (Vector* v : {&ytmp_, &k2_, &k3_, &k4_}) v->setZero(ny());
}

void RungeKutta4Integrator::attemptStep(double t0, double t1) {
  const double h = t1 - t0;
  const Vector& y0 = getY0();
  const Vector& k1 = getF0();
  ytmp_.noalias() = y0 + (h / 2) * k1;
  evaluate(t0 + h / 2, ytmp_, k2_);
  ytmp_.noalias() = y0 + (h / 2) * k2_;
  evaluate(t0 + h / 2, ytmp_, k3_);
  ytmp_.noalias() = y0 + h * k3_;
  evaluate(t1, ytmp_, k4_);
  ytmp_.noalias() = y0 + (h / 6) * (k1 + 2 * k2_ + 2 * k3_ + k4_);
  setCandidate(t1, ytmp_);
}

}  // namespace sinew
