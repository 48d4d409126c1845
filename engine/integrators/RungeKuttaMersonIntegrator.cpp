#include "engine/integrators/RungeKuttaMersonIntegrator.h"

namespace sinew {

RungeKuttaMersonIntegrator::RungeKuttaMersonIntegrator(const System& system)
    : Integrator(system) {
  for (Vector* v : {&ytmp_, &ysave_, &fa_, &fb_}) v->setZero(ny());
}

// The stages in the header; fa and fb hold f1..f4 in turn (Simbody's two temporaries).
void RungeKuttaMersonIntegrator::attemptStep(double t0, double t1) {
  const double h = t1 - t0;
  const Vector& y0 = getY0();
  const Vector& f0 = getF0();
  ytmp_.noalias() = y0 + (h / 3) * f0;
  evaluate(t0 + h / 3, ytmp_, fa_);  // f1
  ytmp_.noalias() = y0 + (h / 6) * (f0 + fa_);
  evaluate(t0 + h / 3, ytmp_, fa_);  // f2
  ytmp_.noalias() = y0 + (h / 8) * (f0 + 3 * fa_);
  evaluate(t0 + h / 2, ytmp_, fb_);  // f3
  ysave_.noalias() = y0 + (h / 2) * (f0 - 3 * fa_ + 4 * fb_);
  evaluate(t1, ysave_, fa_);  // f4
  ytmp_.noalias() = y0 + (h / 6) * (f0 + 4 * fb_ + fa_);
  setCandidate(t1, ytmp_);
  updErrorEstimate() = 0.2 * (ytmp_ - ysave_).cwiseAbs();
}

}  // namespace sinew
