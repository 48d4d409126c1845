#pragma once
// Semi-explicit (symplectic) Euler at a fixed step: the speeds first, then the
// coordinates with the new speeds,
//   u1 = u0 + h udot(t0, q0, u0),   q1 = q0 + h N(q0) u1,   z1 = z0 + h zdot(t0, y0).
// First order, but for a conservative mechanical system it conserves a nearby
// ("shadow") energy, so the energy error stays bounded over long runs instead of
// drifting. Derivative evaluations (exact): 1 + stepsTaken.
#include "engine/integrators/Integrator.h"

namespace sinew {

class SemiExplicitEulerIntegrator final : public Integrator {
 public:
  SemiExplicitEulerIntegrator(const System& system, double stepSize);
  const char* getMethodName() const override { return "SemiExplicitEuler"; }
  bool hasErrorControl() const override { return false; }
  int getErrorOrder() const override { return 1; }

 protected:
  void attemptStep(double t0, double t1) override;

 private:
  Vector ytmp_, u1_, qdot_;
};

}  // namespace sinew
