#pragma once
// The classical 4th-order Runge-Kutta method at a fixed step (no error control):
//   k1 = f0, k2 = f(t0 + h/2, y0 + h/2 k1), k3 = f(t0 + h/2, y0 + h/2 k2),
//   k4 = f(t0 + h, y0 + h k3),  y1 = y0 + h/6 (k1 + 2 k2 + 2 k3 + k4).
// The step is the initial step size (the constructor's); the last step before the final
// time may be shorter (Integrator.h). Derivative evaluations (exact):
//   1 + 4 stepsTaken  (3 per attempt, plus the end-of-step derivative, the next k1).
// (FixedStepIntegrator is the older, stand-alone form of the same method.)
#include "engine/integrators/Integrator.h"

namespace sinew {

class RungeKutta4Integrator final : public Integrator {
 public:
  RungeKutta4Integrator(const System& system, double stepSize);
  const char* getMethodName() const override { return "RungeKutta4"; }
  bool hasErrorControl() const override { return false; }
  int getErrorOrder() const override { return 4; }

 protected:
  void attemptStep(double t0, double t1) override;

 private:
  Vector ytmp_, k2_, k3_, k4_;
};

}  // namespace sinew
