#pragma once
// Dormand-Prince 5(4) with error control (Dormand & Prince 1980; Hairer, Norsett &
// Wanner I, table 5.2): seven stages, first-same-as-last (the 7th stage is f at the
// 5th-order result y1, which is propagated), the error of the embedded 4th-order
// result as the estimate (error order 5), and Hairer's 4th-order continuous
// extension (dense output) for reported states inside a step.
// Derivative evaluations (exact): 1 + 6 stepsAttempted + (taken steps whose projection
// changed the state, e.g. every step of a model with quaternions, which projection
// normalizes: their end derivative is evaluated afresh).
// Error norm, step-size control, projection and reporting: Integrator.h.
#include "engine/integrators/Integrator.h"

namespace sinew {

class DormandPrince54Integrator final : public Integrator {
 public:
  explicit DormandPrince54Integrator(const System& system);
  const char* getMethodName() const override { return "DormandPrince54"; }
  bool hasErrorControl() const override { return true; }
  int getErrorOrder() const override { return 5; }

 protected:
  void attemptStep(double t0, double t1) override;
  void acceptStep() override;
  void interpolate(double t, Vector& y) const override;

 private:
  Vector ytmp_, y1_, k2_, k3_, k4_, k5_, k6_, k7_;
  Vector r2_, r3_, r4_, r5_;  ///< dense-output coefficients of the last accepted step
};

}  // namespace sinew
