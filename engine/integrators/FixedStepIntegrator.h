#pragma once
// Fixed-step integrators over the State's continuous variables y = (q, u, z):
// explicit Euler and the classical 4th-order Runge-Kutta. Buffers are sized
// once, at construction, so stepping allocates nothing. Quaternions are
// normalized after every step. (Error-controlled integrators are separate.)
#include "engine/system/System.h"

namespace sinew {

enum class FixedStepMethod { ExplicitEuler, RungeKutta4 };

class FixedStepIntegrator {
 public:
  FixedStepIntegrator(const System& system, FixedStepMethod method);

  /// Advances s by one step of size h (> 0); s is left realized to Time.
  void step(State& s, double h);
  /// Steps from s.getTime() to finalTime with steps of at most h, hitting finalTime exactly.
  void integrateTo(State& s, double finalTime, double h);
  long getNumDerivativeEvaluations() const { return evaluations_; }

 private:
  void evaluate(const State& s, Vector& ydot);
  void readY(const State& s, Vector& y) const;
  void writeY(State& s, const Vector& y, double t) const;
  void stepEuler(State& s, double h);
  void stepRungeKutta4(State& s, double h);

  const System& system_;
  FixedStepMethod method_;
  int nq_, nu_, nz_;
  Vector y0_, y_, k1_, k2_, k3_, k4_;
  long evaluations_ = 0;
};

}  // namespace sinew
