#include "engine/integrators/SemiExplicitEulerIntegrator.h"

namespace sinew {

SemiExplicitEulerIntegrator::SemiExplicitEulerIntegrator(const System& system, double stepSize)
    : Integrator(system) {
  setInitialStepSize(stepSize);
  ytmp_.setZero(ny());
  u1_.setZero(nu());
  qdot_.setZero(nq());
}

void SemiExplicitEulerIntegrator::attemptStep(double t0, double t1) {
  const double h = t1 - t0;
  const Vector& y0 = getY0();
  const Vector& f0 = getF0();
  // u and z first; the candidate then holds q0, so N(q0) is evaluated at the step start.
  ytmp_ = y0;
  ytmp_.tail(nu() + nz()) += h * f0.tail(nu() + nz());
  setCandidate(t0, ytmp_);
  u1_ = ytmp_.segment(nq(), nu());
  calcQDotAtAdvancedQ(u1_, qdot_);
  ytmp_.head(nq()) += h * qdot_;
  setCandidate(t1, ytmp_);
}

}  // namespace sinew
