#pragma once
// Integrator: the base of Sinew's integrators over a State's continuous variables
// y = (q, u, z), with Simbody's stepping, reporting, error-norm and step-size
// semantics (as Simbody 3.7's AbstractIntegratorRep and IntegratorRep behave), so
// that results are comparable step for step. A method (RungeKuttaMerson,
// DormandPrince54, RungeKutta4, SemiExplicitEuler) only supplies attemptStep().
//
// Use:
//   RungeKuttaMersonIntegrator integ(system);
//   integ.setAccuracy(1e-6);
//   integ.initialize(s0);                         // copies s0, realizes its derivatives
//   for (int k = 1; k <= 100; ++k)
//     report(integ.stepTo(0.1 * k, 10.0));        // the state at t = 0.1 k, hitting 10 exactly
//
// Stepping. The integrator owns an "advanced" state, the end of its last step. A step
// is never limited by a report time, only by the final time, so reporting at any
// interval leaves the step sequence (and the final state) unchanged: a report time
// inside the last step gets an interpolated state (cubic Hermite on y and ydot at both
// ends, or the method's own dense output), projected onto the constraints. The step
// end is chosen as in Simbody: t1 = tFinal if tFinal < t0 + 0.95 h (the step is then
// "artificially limited" and may not grow), t1 = t0 + h if tFinal > t0 + 1.001 h, else
// t1 = tFinal. The final time is hit exactly.
//
// Error norm (error-controlled methods), of the method's estimate e = (eq, eu, ez):
//   norm = max(|Wq eq|, |Wu' eu|, |Wz' ez|)
// each part an RMS over its variables, sqrt(sum(x_i^2) / n), or a max |x_i| with
// setUseInfinityNorm(true); an empty part counts 0. Unit weights are 1 (as Simbody's
// defaults). For u and z the weight is relative for large values and absolute for
// small ones, frozen at the start of the step from its initial values v_i:
//   w'_i = min(1, 1 / |v_i|)   (1/|v_i| when |v_i| > 1)
// so the test is on relative error where |v| > 1 and on absolute error elsewhere.
// For q the weights come from the u weights through the kinematic map qdot = N(q) u,
// Wq = N Wu N^+, evaluated at the step's end: eq is mapped to u space with N^+
// (MultibodyTree::calcUFromQDot, exact for pins and sliders, discarding a quaternion's
// radial part), scaled by Wu = 1, and mapped back with N (calcQDot); so q errors are
// absolute, and a quaternion's error is measured in its tangent space.
//
// Step-size control (Simbody's adjustStepSize), with p = getErrorOrder(), acc the
// accuracy: h_new = 0.9 h (acc/err)^(1/p); 5h if err = 0; 0.1h if err is NaN or
// infinite. Growth is refused when the step was artificially limited or h_new < 1.2h;
// if err <= acc, h is never shrunk; otherwise h_new = min(h_new, 0.9h). Then h_new is
// clamped to [0.1h, 5h] and to [minimum, maximum] step. A step is accepted iff
// h_new >= h (in practice iff err <= acc); a rejected attempt is retried with h_new.
// Before projecting, an attempt with err > 2^p acc is rejected unprojected.
//
// Projection. After each candidate (and for every interpolated state reported),
// System::projectQ then projectU, with the constraint tolerance (default accuracy/10)
// and, for a candidate, the q and u parts of the error estimate, which lose their
// constraint-normal parts when (and only when) the candidate is projected, as in
// Simbody (engine/constraints/ConstraintSet.h). A candidate whose RMS constraint
// error exceeds Simbody's projection limit max(2 tol, sqrt(tol)) is not projected.
// A projection that does not converge rejects the attempt (h shrinks 10x), and is
// counted as a projection failure. After projection the error norm is recomputed.
// A candidate of a System with nothing to project (ConstraintSet::isProjectionIdentity:
// no enabled constraint, no quaternion) is left as it is, which projecting it would do.
// Initial and interpolated states are projected without the limit (Simbody forces a
// projection of the initial state even when it is within tolerance; Sinew projects
// it only when needed, a difference below 0.1 tol).
//
// Statistics: every attempt is either taken, an error-test failure or a projection
// failure: stepsAttempted = stepsTaken + errorTestFailures + projectionFailures
// (Simbody also counts a projection failure as an error-test failure).
// derivativeEvaluations counts realizations to Acceleration: one in initialize() (f0
// of the first step), the method's per attempt, and one per taken step for the
// derivative at its end (which is the next step's f0 and the interpolant's end slope)
// unless the method already has it (first-same-as-last). Each method states its formula.
//
// Failure is explicit, as an IntegrationError (a std::runtime_error) naming the method,
// the time and the cause, with the integrator left at its last good state:
//   - step-size underflow: "Unable to advance time past t = ..." when t0 + h == t0,
//     or when the error test fails at the minimum step size (Simbody would accept
//     that step silently; Sinew stops);
//   - a non-finite state or derivative, naming the variable: "the time derivative of
//     u[3] (body 'rod4', mobility 0) is NaN at t = 1.25". Inside an error-controlled
//     step a non-finite stage only rejects the attempt (h shrinks 10x, as in Simbody);
//     if the run then fails, the message names the first non-finite value seen;
//   - too many consecutive failed attempts (default 100);
//   - the maximum number of steps (default: no limit).
// Nothing in stepping allocates: every buffer is sized by the constructor.
#include <limits>
#include <string>
#include <vector>

#include "engine/integrators/IntegrationError.h"
#include "engine/system/System.h"

namespace sinew {

/// Counts since the last initialize(). attempted = taken + errorTestFailures + projectionFailures.
struct IntegratorStatistics {
  long stepsAttempted = 0;
  long stepsTaken = 0;
  long errorTestFailures = 0;
  long projectionFailures = 0;
  long derivativeEvaluations = 0;  ///< realizations to Stage::Acceleration
};

class Integrator {
 public:
  explicit Integrator(const System& system);
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  virtual const char* getMethodName() const = 0;
  virtual bool hasErrorControl() const = 0;
  /// The power of h in the error estimate's leading term (step-size control uses 1/p).
  virtual int getErrorOrder() const = 0;
  const System& getSystem() const { return system_; }

  // Settings; they take effect at the next initialize() ----------------------------
  /// Relative accuracy of each step, > 0 (default 1e-3).
  void setAccuracy(double accuracy);
  double getAccuracy() const { return accuracy_; }
  /// Constraint tolerance (weighted RMS of the constraint errors); default accuracy/10.
  void setConstraintTolerance(double tolerance);
  double getConstraintTolerance() const;
  /// First step (default 0.01 s: Simbody's time scale 0.1 / 10); the step of fixed-step methods.
  void setInitialStepSize(double h);
  double getInitialStepSize() const;
  /// Bounds on the step (default none). The final step may be shorter than the minimum.
  void setMinimumStepSize(double h);
  void setMaximumStepSize(double h);
  double getMinimumStepSize() const { return minStep_; }
  double getMaximumStepSize() const { return maxStep_; }
  /// Most steps taken before an IntegrationError (StepLimit); 0 (default) for no limit.
  void setMaximumNumberOfSteps(long n);
  /// Most consecutive rejected attempts before an IntegrationError (TooManyFailures).
  void setMaximumConsecutiveFailures(int n);
  /// Max norm instead of RMS in the error norm (default false).
  void setUseInfinityNorm(bool useInfinityNorm) { useInfinityNorm_ = useInfinityNorm; }
  /// Project interpolated (reported) states onto the constraints (default true).
  void setProjectInterpolatedStates(bool project) { projectInterpolated_ = project; }

  // Running ----------------------------------------------------------------------
  /// Starts from a copy of `initial` (made by this integrator's System): projects it,
  /// realizes its derivatives (one evaluation) and resets the statistics. Throws
  /// IntegrationError (NonFinite) when the state or its derivative is not finite.
  void initialize(const State& initial);
  bool isInitialized() const { return initialized_; }
  /// Steps (never past finalTime, which is hit exactly) until the advanced time reaches
  /// reportTime, and returns the state at reportTime (clamped to finalTime): the
  /// advanced state itself when a step ends there, else an interpolated one. Needs
  /// getTime() <= reportTime and getAdvancedTime() <= finalTime.
  const State& stepTo(double reportTime, double finalTime);
  /// Takes one step (never past finalTime) and returns the advanced state; if the last
  /// state returned was interpolated behind the advanced one, returns the advanced
  /// state without stepping. At finalTime it returns the advanced state.
  const State& step(double finalTime);

  /// The state last returned (initially the initialized state), realized to Velocity
  /// at least.
  const State& getState() const;
  double getTime() const { return getState().getTime(); }
  /// The end of the last step (realized to Velocity when step() or stepTo() return it;
  /// methods that reuse their last stage's derivative leave it below Acceleration).
  const State& getAdvancedState() const;
  double getAdvancedTime() const { return getAdvancedState().getTime(); }
  double getPreviousStepSizeTaken() const { return lastStepTaken_; }
  /// The step size the next attempt will try.
  double getPredictedNextStepSize() const { return h_; }
  const IntegratorStatistics& getStatistics() const { return stats_; }

 protected:
  // For the methods ----------------------------------------------------------------
  /// One trial step from (t0, y0, f0) (getY0(), getF0()) to t1 (use t1 itself, not
  /// t0 + h, for the end time): leave the candidate y1 in the advanced state at t1
  /// (setCandidate, or the last evaluate()) and, for error-controlled methods,
  /// |error estimate| in updErrorEstimate().
  virtual void attemptStep(double t0, double t1) = 0;
  /// The accepted step is final (before projection and the end-of-step derivative).
  virtual void acceptStep() {}
  /// y at t within the last step [t0, t1]: cubic Hermite on (y0, f0) and (y1, f1).
  virtual void interpolate(double t, Vector& y) const;

  int nq() const { return nq_; }
  int nu() const { return nu_; }
  int nz() const { return nz_; }
  int ny() const { return ny_; }
  const MultibodyTree& getTree() const { return system_.getTree(); }
  /// Start of the current (or last) step: time, y and ydot.
  double getT0() const { return t0_; }
  const Vector& getY0() const { return y0_; }
  const Vector& getF0() const { return f0_; }
  /// End of the last accepted step: y (projected) and ydot.
  const Vector& getY1() const { return yAdv_; }
  const Vector& getF1() const { return fAdv_; }
  /// |error estimate| of the attempt, in y's layout.
  Vector& updErrorEstimate() { return yErr_; }
  /// Writes (t, y) into the advanced state and realizes it to Acceleration (counted).
  void evaluate(double t, const Vector& y, Vector& ydot);
  /// Writes the candidate (t, y) into the advanced state without realizing it.
  void setCandidate(double t, const Vector& y);
  /// ydot at the (unprojected) candidate, already computed: reused as the end-of-step
  /// derivative when projection leaves the candidate unchanged (first-same-as-last).
  void setEndDerivative(const Vector& f1);
  /// Calls calcQDot with the advanced state's q (needs the state's q only).
  void calcQDotAtAdvancedQ(const Vector& u, Vector& qdot) const;
  State& updAdvancedState() { return advanced_; }

 private:
  struct NonFiniteValue {
    bool found = false;
    bool derivative = false;
    int index = -1;  ///< in y's layout
    double time = 0;
    double value = 0;
  };

  void takeOneStep(double tMax);
  void beginStep(double tMax);
  double chooseStepEnd(double tMax, bool& limited) const;
  bool tryStep(double t1, bool limited, bool& changed);
  void finishStep(double t1, bool changed);
  /// withinStep: a step's candidate (its error estimate projected too, the
  /// projection limit applied); else initial or interpolated states.
  bool project(State& s, bool withinStep, bool& changed);
  bool adjustStepSize(double err, bool artificiallyLimited);
  double calcErrorNorm();
  double partNorm(const Vector& scale, const Vector& values) const;
  void splitErrorEstimate();
  void joinErrorEstimate();
  void readY(const State& s, Vector& y) const;
  void writeY(State& s, double t, const Vector& y) const;
  void realizeDerivatives(Vector& ydot);
  void recordNonFinite(const Vector& values, bool derivative, double t);
  void makeInterpolatedState(double t);
  void restoreStepStart();
  void requireInitialized(const char* caller) const;

  std::string describeVariable(int yIndex) const;
  std::string describeNonFinite(const NonFiniteValue& v) const;
  std::string causeSuffix() const;
  [[noreturn]] void fail(IntegrationError::Kind kind, double time, const std::string& what) const;

  const System& system_;
  int nq_, nu_, nz_, ny_;
  std::vector<int> qBody_, uBody_;  ///< body of each q and u

  // Settings.
  double accuracy_ = 1e-3;
  double constraintTolerance_ = -1;  ///< -1: accuracy / 10
  double initialStep_ = -1;          ///< -1: 0.01
  double minStep_ = 0;
  double maxStep_ = std::numeric_limits<double>::infinity();
  long maxSteps_ = 0;
  int maxConsecutiveFailures_ = 100;
  bool useInfinityNorm_ = false;
  bool projectInterpolated_ = true;

  // Run.
  bool initialized_ = false;
  State advanced_, interp_;
  bool interpStale_ = true;  ///< interp_ has not been made from this run's states yet
  const State* current_ = nullptr;
  double h_ = 0, lastStepTaken_ = 0;
  double t0_ = 0;
  Vector y0_, f0_, yAdv_, fAdv_, fsal_, yErr_, yInterp_;
  Vector qErr_, uErr_, zErr_;
  Vector uWeights_, zWeights_, uScale_, zScale_;
  Vector du_, dqw_;
  bool fsalValid_ = false;
  NonFiniteValue nonFinite_;
  IntegratorStatistics stats_;
};

}  // namespace sinew
