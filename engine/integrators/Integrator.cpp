#include "engine/integrators/Integrator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sinew {
namespace {

// Simbody's step-size controller constants (AbstractIntegratorRep::adjustStepSize).
constexpr double kSafety = 0.9;
constexpr double kMinShrink = 0.1;
constexpr double kMaxGrow = 5;
constexpr double kHysteresisLow = 0.9;
constexpr double kHysteresisHigh = 1.2;
// The default first step: Simbody's default system time scale (0.1 s) / 10.
constexpr double kDefaultInitialStep = 0.01;

// y = (a, b, c), three State vectors one after another (plain copies: y has their sizes).
void concatenate(const Vector& a, const Vector& b, const Vector& c, Vector& y) {
  double* out = y.data();
  for (const Vector* part : {&a, &b, &c})
    out = std::copy(part->data(), part->data() + part->size(), out);
}

std::string formatNumber(double x) {
  std::ostringstream out;
  out << std::setprecision(12) << x;
  return out.str();
}

void requirePositive(const char* caller, const char* what, double value) {
  if (value > 0 && std::isfinite(value)) return;
  std::ostringstream out;
  out << caller << ": " << what << " must be positive and finite; got " << value;
  throw std::invalid_argument(out.str());
}

}  // namespace

Integrator::Integrator(const System& system)
    : system_(system),
      nq_(system.getLayout().nq),
      nu_(system.getLayout().nu),
      nz_(static_cast<int>(system.getLayout().zNames.size())) {
  ny_ = nq_ + nu_ + nz_;
  const MultibodyTree& tree = system.getTree();
  qBody_.assign(nq_, 0);
  uBody_.assign(nu_, 0);
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const Body& body = tree.getBody(BodyIndex(b));
    for (int k = 0; k < body.nq; ++k) qBody_[body.qStart + k] = b;
    for (int k = 0; k < body.nu; ++k) uBody_[body.uStart + k] = b;
  }
  for (Vector* v : {&y0_, &f0_, &yAdv_, &fAdv_, &fsal_, &yErr_, &yInterp_}) v->setZero(ny_);
  for (Vector* v : {&qErr_, &dqw_}) v->setZero(nq_);
  for (Vector* v : {&uErr_, &uScale_, &du_}) v->setZero(nu_);
  for (Vector* v : {&zErr_, &zScale_}) v->setZero(nz_);
  uWeights_.setOnes(nu_);
  zWeights_.setOnes(nz_);
}

// Settings -------------------------------------------------------------------------

void Integrator::setAccuracy(double accuracy) {
  requirePositive("Integrator::setAccuracy", "the accuracy", accuracy);
  accuracy_ = accuracy;
}

void Integrator::setConstraintTolerance(double tolerance) {
  requirePositive("Integrator::setConstraintTolerance", "the constraint tolerance", tolerance);
  constraintTolerance_ = tolerance;
}

double Integrator::getConstraintTolerance() const {
  return constraintTolerance_ > 0 ? constraintTolerance_ : accuracy_ / 10;
}

void Integrator::setInitialStepSize(double h) {
  requirePositive("Integrator::setInitialStepSize", "the initial step size", h);
  initialStep_ = h;
}

double Integrator::getInitialStepSize() const {
  return initialStep_ > 0 ? initialStep_ : kDefaultInitialStep;
}

void Integrator::setMinimumStepSize(double h) {
  if (!(h >= 0) || !std::isfinite(h)) {
    std::ostringstream out;
    out << "Integrator::setMinimumStepSize: the minimum step size must be >= 0 and finite; got "
        << h;
    throw std::invalid_argument(out.str());
  }
  minStep_ = h;
}

void Integrator::setMaximumStepSize(double h) {
  if (!(h > 0)) {
    std::ostringstream out;
    out << "Integrator::setMaximumStepSize: the maximum step size must be positive; got " << h;
    throw std::invalid_argument(out.str());
  }
  maxStep_ = h;
}

void Integrator::setMaximumNumberOfSteps(long n) {
  if (n < 0)
    throw std::invalid_argument("Integrator::setMaximumNumberOfSteps: got " + std::to_string(n) +
                                "; expected >= 0 (0 for no limit)");
  maxSteps_ = n;
}

void Integrator::setMaximumConsecutiveFailures(int n) {
  if (n < 1)
    throw std::invalid_argument("Integrator::setMaximumConsecutiveFailures: got " +
                                std::to_string(n) + "; expected >= 1");
  maxConsecutiveFailures_ = n;
}

// Running --------------------------------------------------------------------------

void Integrator::initialize(const State& initial) {
  system_.requireOwnState(initial, "Integrator::initialize");
  if (minStep_ > maxStep_) {
    std::ostringstream out;
    out << getMethodName() << ": the minimum step size " << minStep_
        << " exceeds the maximum step size " << maxStep_ << "; make minimum <= maximum";
    throw std::invalid_argument(out.str());
  }
  advanced_ = initial;
  interpStale_ = true;  // copied from advanced_ when first needed
  current_ = &advanced_;
  stats_ = IntegratorStatistics{};
  nonFinite_ = NonFiniteValue{};
  initialized_ = true;

  readY(advanced_, yAdv_);
  if (!yAdv_.allFinite()) {
    recordNonFinite(yAdv_, false, advanced_.getTime());
    fail(IntegrationError::Kind::NonFinite, advanced_.getTime(),
         describeNonFinite(nonFinite_) + " in the initial state; set a finite initial state");
  }
  bool changed = false;
  if (!project(advanced_, false, changed))
    fail(IntegrationError::Kind::ProjectionFailure, advanced_.getTime(),
         "the initial state does not satisfy the constraints within the tolerance " +
             formatNumber(getConstraintTolerance()) + " and cannot be projected; assemble it first");
  readY(advanced_, yAdv_);
  realizeDerivatives(fAdv_);
  if (nonFinite_.found)
    fail(IntegrationError::Kind::NonFinite, advanced_.getTime(),
         describeNonFinite(nonFinite_) + " in the initial state; check the model's forces");

  h_ = std::clamp(getInitialStepSize(), minStep_, maxStep_);
  lastStepTaken_ = h_;
  t0_ = advanced_.getTime();
  y0_ = yAdv_;
  f0_ = fAdv_;
}

void Integrator::requireInitialized(const char* caller) const {
  if (!initialized_)
    throw std::logic_error(std::string(caller) + ": the integrator has no state; call initialize() first");
}

const State& Integrator::getState() const {
  requireInitialized("Integrator::getState");
  return *current_;
}

const State& Integrator::getAdvancedState() const {
  requireInitialized("Integrator::getAdvancedState");
  return advanced_;
}

const State& Integrator::stepTo(double reportTime, double finalTime) {
  requireInitialized("Integrator::stepTo");
  if (!(finalTime >= advanced_.getTime())) {
    std::ostringstream out;
    out << getMethodName() << "::stepTo: the final time " << formatNumber(finalTime)
        << " is before the integrator's time " << formatNumber(advanced_.getTime());
    throw std::invalid_argument(out.str());
  }
  if (!(reportTime >= current_->getTime())) {
    std::ostringstream out;
    out << getMethodName() << "::stepTo: the report time " << formatNumber(reportTime)
        << " is before the last reported time " << formatNumber(current_->getTime())
        << "; report times must not decrease (initialize() again to restart)";
    throw std::invalid_argument(out.str());
  }
  const double tReport = std::min(reportTime, finalTime);
  while (advanced_.getTime() < tReport) takeOneStep(finalTime);
  if (tReport == advanced_.getTime()) {
    system_.realize(advanced_, Stage::Velocity);
    current_ = &advanced_;
  } else {
    makeInterpolatedState(tReport);
    current_ = &interp_;
  }
  return *current_;
}

const State& Integrator::step(double finalTime) {
  requireInitialized("Integrator::step");
  if (current_ == &advanced_ && advanced_.getTime() < finalTime) takeOneStep(finalTime);
  system_.realize(advanced_, Stage::Velocity);
  current_ = &advanced_;
  return advanced_;
}

// One step -------------------------------------------------------------------------

// AbstractIntegratorRep::takeOneStep: attempts from the frozen start (t0, y0, f0)
// until one is accepted, then the end-of-step derivative. The integrator is restored
// to the step's start if anything throws.
void Integrator::takeOneStep(double tMax) {
  beginStep(tMax);
  double t1 = t0_;
  bool changed = false;
  int consecutiveFailures = 0;
  try {
    for (;;) {
      bool limited = false;
      t1 = chooseStepEnd(tMax, limited);
      if (tryStep(t1, limited, changed)) break;
      if (++consecutiveFailures >= maxConsecutiveFailures_) {
        std::ostringstream out;
        out << getMethodName() << ": too many failed steps: " << consecutiveFailures
            << " consecutive attempts from t = " << formatNumber(t0_)
            << " were rejected (accuracy " << formatNumber(accuracy_) << ", next step size "
            << formatNumber(h_) << ")" << causeSuffix()
            << "; loosen the accuracy, set a smaller initial step, or raise "
               "setMaximumConsecutiveFailures()";
        fail(IntegrationError::Kind::TooManyFailures, t0_, out.str());
      }
    }
  } catch (...) {
    restoreStepStart();
    throw;
  }
  finishStep(t1, changed);
}

// Freezes the step's start and the u and z scaling (IntegratorRep::saveStateAsPrevious,
// calcRelativeScaling).
void Integrator::beginStep(double tMax) {
  if (maxSteps_ > 0 && stats_.stepsTaken >= maxSteps_) {
    std::ostringstream out;
    out << getMethodName() << ": reached the maximum number of steps (" << maxSteps_
        << ") at t = " << formatNumber(advanced_.getTime()) << " before the final time "
        << formatNumber(tMax) << "; raise setMaximumNumberOfSteps() or loosen the accuracy";
    fail(IntegrationError::Kind::StepLimit, advanced_.getTime(), out.str());
  }
  t0_ = advanced_.getTime();
  y0_ = yAdv_;
  f0_ = fAdv_;
  for (int i = 0; i < nu_; ++i) {
    const double v = std::abs(y0_[nq_ + i]);
    uScale_[i] = v * uWeights_[i] > 1 ? 1 / v : uWeights_[i];
  }
  for (int i = 0; i < nz_; ++i) {
    const double v = std::abs(y0_[nq_ + nu_ + i]);
    zScale_[i] = v * zWeights_[i] > 1 ? 1 / v : zWeights_[i];
  }
  nonFinite_ = NonFiniteValue{};
}

// The end of the next attempt (Integrator.h, "Stepping"); throws on underflow.
double Integrator::chooseStepEnd(double tMax, bool& limited) const {
  const double t0 = t0_;
  double t1 = tMax;
  limited = tMax < t0 + 0.95 * h_;
  if (!limited && tMax > t0 + 1.001 * h_) t1 = t0 + h_;
  if (!(t1 > t0))
    fail(IntegrationError::Kind::StepSizeUnderflow, t0,
         "Unable to advance time past t = " + formatNumber(t0) + ": the step size " +
             formatNumber(h_) + " is below the resolution of t" + causeSuffix() +
             "; try a tighter accuracy, or check the model for discontinuities and "
             "non-finite forces");
  return t1;
}

// One attempt to t1 (AbstractIntegratorRep::attemptDAEStep): the method's candidate,
// its error norm, projection, and the accept/reject decision (which sets the next h).
bool Integrator::tryStep(double t1, bool limited, bool& changed) {
  ++stats_.stepsAttempted;
  fsalValid_ = false;
  changed = false;
  attemptStep(t0_, t1);
  readY(advanced_, yAdv_);
  const bool finite = yAdv_.allFinite();
  if (!finite && !nonFinite_.found) recordNonFinite(yAdv_, false, t1);

  if (!hasErrorControl()) {
    if (!finite)
      fail(IntegrationError::Kind::NonFinite, t0_,
           describeNonFinite(nonFinite_) + " after a step of " + formatNumber(t1 - t0_) +
               " from t = " + formatNumber(t0_) +
               "; reduce the step size or check the model's forces");
    if (!project(advanced_, false, changed)) {
      ++stats_.projectionFailures;
      fail(IntegrationError::Kind::ProjectionFailure, t0_,
           "the constraints could not be satisfied within the tolerance " +
               formatNumber(getConstraintTolerance()) + " at t = " + formatNumber(t1) +
               "; reduce the step size or loosen the constraint tolerance");
    }
    if (changed) readY(advanced_, yAdv_);
    return true;
  }

  splitErrorEstimate();
  double err = finite ? calcErrorNorm() : std::numeric_limits<double>::quiet_NaN();
  bool converged = true;
  // Nothing to project (no enabled constraint, no quaternion): the candidate and
  // its error stand as they are.
  if (std::isfinite(err) && err <= std::ldexp(1.0, getErrorOrder()) * accuracy_ &&
      !system_.getConstraints().isProjectionIdentity(advanced_)) {
    converged = project(advanced_, true, changed);
    // A projection that moved the candidate may also have trimmed the error
    // estimate's constraint-normal part (it trims it only when it moves it).
    if (converged && changed) {
      joinErrorEstimate();
      readY(advanced_, yAdv_);
      err = calcErrorNorm();
    }
  }
  if (!converged) {
    ++stats_.projectionFailures;
    err = std::numeric_limits<double>::infinity();
  }
  const bool accepted = adjustStepSize(err, limited);
  if (!accepted && converged) ++stats_.errorTestFailures;
  return accepted;
}

// The accepted step becomes the advanced state; its derivative is the next f0.
void Integrator::finishStep(double t1, bool changed) {
  lastStepTaken_ = t1 - t0_;
  ++stats_.stepsTaken;
  acceptStep();
  if (fsalValid_ && !changed)
    fAdv_.swap(fsal_);
  else
    realizeDerivatives(fAdv_);
  if (!fAdv_.allFinite()) {
    nonFinite_ = NonFiniteValue{};
    recordNonFinite(fAdv_, true, t1);
    fail(IntegrationError::Kind::NonFinite, t1,
         describeNonFinite(nonFinite_) + "; check the model's forces");
  }
}

// AbstractIntegratorRep::adjustStepSize. Returns true if the attempt is accepted;
// leaves the next step size in h_.
bool Integrator::adjustStepSize(double err, bool artificiallyLimited) {
  double hNew;
  if (!std::isfinite(err))
    hNew = kMinShrink * h_;
  else if (err == 0)
    hNew = kMaxGrow * h_;
  else
    hNew = kSafety * h_ * std::pow(accuracy_ / err, 1.0 / getErrorOrder());

  if (hNew > h_ && (artificiallyLimited || hNew < kHysteresisHigh * h_)) hNew = h_;
  if (hNew < h_) hNew = err <= accuracy_ ? h_ : std::min(hNew, kHysteresisLow * h_);
  hNew = std::clamp(hNew, kMinShrink * h_, kMaxGrow * h_);
  const bool rejectedByErrorTest = hNew < h_;
  hNew = std::min(std::max(hNew, minStep_), maxStep_);
  const bool accepted = hNew >= h_;
  if (accepted && rejectedByErrorTest) {
    std::ostringstream out;
    out << "Unable to advance time past t = " << formatNumber(t0_)
        << ": the error test fails at the minimum step size " << formatNumber(minStep_)
        << " (error norm " << formatNumber(err) << ", accuracy " << formatNumber(accuracy_) << ")"
        << causeSuffix() << "; lower the minimum step size or loosen the accuracy";
    fail(IntegrationError::Kind::StepSizeUnderflow, t0_, out.str());
  }
  h_ = hNew;
  return accepted;
}

// q then u, with Simbody's projection limit inside steps (Integrator.h, "Projection").
bool Integrator::project(State& s, bool withinStep, bool& changed) {
  const double tolerance = getConstraintTolerance();
  const double limit = withinStep ? std::max(2 * tolerance, std::sqrt(tolerance))
                                  : System::kNoProjectionLimit;
  const ProjectionResult rq =
      system_.projectQ(s, tolerance, withinStep ? &qErr_ : nullptr, limit);
  if (!rq.converged) return false;
  const ProjectionResult ru =
      system_.projectU(s, tolerance, withinStep ? &uErr_ : nullptr, limit);
  changed = rq.changed || ru.changed;
  return ru.converged;
}

// IntegratorRep::calcErrorNorm; the norm is documented in Integrator.h.
double Integrator::calcErrorNorm() {
  double qNorm = 0;
  if (nq_ > 0) {  // Wq eq = N Wu N^+ eq, at the candidate's q
    getTree().calcUFromQDot(advanced_, qErr_, du_);
    du_.array() *= uWeights_.array();
    getTree().calcQDot(advanced_, du_, dqw_);
    qNorm = useInfinityNorm_ ? dqw_.lpNorm<Eigen::Infinity>() : std::sqrt(dqw_.squaredNorm() / nq_);
  }
  const double uNorm = partNorm(uScale_, uErr_);
  const double zNorm = partNorm(zScale_, zErr_);
  if (!std::isfinite(qNorm) || !std::isfinite(uNorm) || !std::isfinite(zNorm))
    return std::numeric_limits<double>::quiet_NaN();
  return std::max({qNorm, uNorm, zNorm});
}

double Integrator::partNorm(const Vector& scale, const Vector& values) const {
  const Eigen::Index n = values.size();
  if (n == 0) return 0;
  if (useInfinityNorm_) return (scale.array() * values.array()).abs().maxCoeff();
  return std::sqrt((scale.array() * values.array()).square().sum() / static_cast<double>(n));
}

void Integrator::splitErrorEstimate() {
  qErr_ = yErr_.head(nq_);
  uErr_ = yErr_.segment(nq_, nu_);
  zErr_ = yErr_.tail(nz_);
}

void Integrator::joinErrorEstimate() {
  yErr_.head(nq_) = qErr_;
  yErr_.segment(nq_, nu_) = uErr_;
}

void Integrator::restoreStepStart() {
  writeY(advanced_, t0_, y0_);
  yAdv_ = y0_;
  fAdv_ = f0_;
  current_ = &advanced_;
}

// Helpers for the methods -------------------------------------------------------------

// y = (q, u, z) and a State of this System have the same sizes: plain copies.
void Integrator::readY(const State& s, Vector& y) const {
  concatenate(s.getQ(), s.getU(), s.getZ(), y);
}

void Integrator::writeY(State& s, double t, const Vector& y) const {
  s.setTime(t);
  const double* in = y.data();
  for (Vector* part : {&s.updQ(), &s.updU(), &s.updZ()}) {
    std::copy(in, in + part->size(), part->data());
    in += part->size();
  }
}

void Integrator::realizeDerivatives(Vector& ydot) {
  system_.realize(advanced_, Stage::Acceleration);
  ++stats_.derivativeEvaluations;
  concatenate(advanced_.getQDot(), advanced_.getUDot(), advanced_.getZDot(), ydot);
  // A non-finite entry makes the sum non-finite (a sum that overflows records nothing).
  if (!nonFinite_.found && !std::isfinite(ydot.sum()))
    recordNonFinite(ydot, true, advanced_.getTime());
}

void Integrator::evaluate(double t, const Vector& y, Vector& ydot) {
  writeY(advanced_, t, y);
  realizeDerivatives(ydot);
}

void Integrator::setCandidate(double t, const Vector& y) { writeY(advanced_, t, y); }

void Integrator::setEndDerivative(const Vector& f1) {
  fsal_ = f1;
  fsalValid_ = true;
}

void Integrator::calcQDotAtAdvancedQ(const Vector& u, Vector& qdot) const {
  getTree().calcQDot(advanced_, u, qdot);
}

// Cubic Hermite on (t0, y0, f0) and (t1, y1, f1) (AbstractIntegratorRep interpolateOrder3).
void Integrator::interpolate(double t, Vector& y) const {
  const double h = advanced_.getTime() - t0_;
  const double s = (t - t0_) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  y.noalias() = h00 * y0_ + (h10 * h) * f0_ + h01 * yAdv_ + (h11 * h) * fAdv_;
}

// interp_ takes everything but (t, y) from the advanced state, once per run.
void Integrator::makeInterpolatedState(double t) {
  if (interpStale_) {
    interp_ = advanced_;
    interpStale_ = false;
  }
  interpolate(t, yInterp_);
  writeY(interp_, t, yInterp_);
  if (projectInterpolated_) {
    bool changed = false;
    if (!project(interp_, false, changed))
      fail(IntegrationError::Kind::ProjectionFailure, t,
           "the interpolated state at t = " + formatNumber(t) +
               " could not be projected onto the constraints within the tolerance " +
               formatNumber(getConstraintTolerance()) +
               "; tighten the accuracy or call setProjectInterpolatedStates(false)");
  }
  system_.realize(interp_, Stage::Velocity);
}

// Messages ---------------------------------------------------------------------------

void Integrator::recordNonFinite(const Vector& values, bool derivative, double t) {
  for (int i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    nonFinite_.found = true;
    nonFinite_.derivative = derivative;
    nonFinite_.index = i;
    nonFinite_.time = t;
    nonFinite_.value = values[i];
    return;
  }
}

std::string Integrator::describeVariable(int i) const {
  const MultibodyTree& tree = getTree();
  std::ostringstream out;
  if (i < nq_) {
    const Body& b = tree.getBody(BodyIndex(qBody_[i]));
    out << "q[" << i << "] (body '" << b.name << "', coordinate " << i - b.qStart << ")";
  } else if (i < nq_ + nu_) {
    const int k = i - nq_;
    const Body& b = tree.getBody(BodyIndex(uBody_[k]));
    out << "u[" << k << "] (body '" << b.name << "', mobility " << k - b.uStart << ")";
  } else {
    const int k = i - nq_ - nu_;
    out << "z[" << k << "] ('" << system_.getLayout().zNames[k] << "')";
  }
  return out.str();
}

std::string Integrator::describeNonFinite(const NonFiniteValue& v) const {
  std::ostringstream out;
  if (v.derivative) out << "the time derivative of ";
  out << describeVariable(v.index) << " is " << (std::isnan(v.value) ? "NaN" : "infinite")
      << " at t = " << formatNumber(v.time);
  return out.str();
}

std::string Integrator::causeSuffix() const {
  if (!nonFinite_.found) return "";
  return "; the rejected attempts met a non-finite value first: " + describeNonFinite(nonFinite_);
}

void Integrator::fail(IntegrationError::Kind kind, double time, const std::string& what) const {
  const std::string method = getMethodName();
  const bool named = what.compare(0, method.size(), method) == 0;
  throw IntegrationError(kind, time, named ? what : method + ": " + what);
}

}  // namespace sinew
