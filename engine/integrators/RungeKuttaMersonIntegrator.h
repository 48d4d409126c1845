#pragma once
// Runge-Kutta-Merson 4(3) with error control, as Simbody's RungeKuttaMersonIntegrator
// (Hairer, Norsett & Wanner I, table 4.1), with local extrapolation: it propagates the
// 4th-order result and controls the step with the error of the embedded 3rd-order one.
//   c:  0   1/3  1/3  1/2  1
//   f1 = f(t0 + h/3, y0 + h/3 f0)
//   f2 = f(t0 + h/3, y0 + h/6 (f0 + f1))
//   f3 = f(t0 + h/2, y0 + h/8 (f0 + 3 f2))
//   f4 = f(t0 + h,   ysave),  ysave = y0 + h/2 (f0 - 3 f2 + 4 f3)
//   y1 = y0 + h/6 (f0 + 4 f3 + f4)                        (4th order, propagated)
//   error estimate = 0.2 |y1 - ysave|  (= |y1 - y1hat|, y1hat = y0 + h/10 (f0 + 3 f2 + 4 f3
//   + 2 f4), the 3rd-order result); error order 4.
// f0 is the previous step's end derivative. Derivative evaluations (exact):
//   1 + 4 stepsAttempted + stepsTaken.
// Error norm, step-size control, projection and reporting: Integrator.h.
#include "engine/integrators/Integrator.h"

namespace sinew {

class RungeKuttaMersonIntegrator final : public Integrator {
 public:
  explicit RungeKuttaMersonIntegrator(const System& system);
  const char* getMethodName() const override { return "RungeKuttaMerson"; }
  bool hasErrorControl() const override { return true; }
  int getErrorOrder() const override { return 4; }

 protected:
  void attemptStep(double t0, double t1) override;

 private:
  Vector ytmp_, ysave_, fa_, fb_;
};

}  // namespace sinew
