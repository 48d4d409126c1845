#include "engine/integrators/FixedStepIntegrator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sinew {

FixedStepIntegrator::FixedStepIntegrator(const System& system, FixedStepMethod method)
    : system_(system), method_(method) {
  const StateLayout& layout = system.getLayout();
  nq_ = layout.nq;
  nu_ = layout.nu;
  nz_ = static_cast<int>(layout.zNames.size());
  const int n = nq_ + nu_ + nz_;
  for (Vector* v : {&y0_, &y_, &k1_, &k2_, &k3_, &k4_}) v->setZero(n);
}

void FixedStepIntegrator::readY(const State& s, Vector& y) const {
  y.segment(0, nq_) = s.getQ();
  y.segment(nq_, nu_) = s.getU();
  y.segment(nq_ + nu_, nz_) = s.getZ();
}

void FixedStepIntegrator::writeY(State& s, const Vector& y, double t) const {
  s.setTime(t);
  s.updQ() = y.segment(0, nq_);
  s.updU() = y.segment(nq_, nu_);
  s.updZ() = y.segment(nq_ + nu_, nz_);
}

void FixedStepIntegrator::evaluate(const State& s, Vector& ydot) {
  system_.realize(s, Stage::Acceleration);
  ++evaluations_;
  ydot.segment(0, nq_) = s.getQDot();
  ydot.segment(nq_, nu_) = s.getUDot();
  ydot.segment(nq_ + nu_, nz_) = s.getZDot();
}

void FixedStepIntegrator::stepEuler(State& s, double h) {
  const double t0 = s.getTime();
  readY(s, y0_);
  evaluate(s, k1_);
  y_ = y0_ + h * k1_;
  writeY(s, y_, t0 + h);
}

void FixedStepIntegrator::stepRungeKutta4(State& s, double h) {
  const double t0 = s.getTime();
  readY(s, y0_);
  evaluate(s, k1_);
  y_ = y0_ + 0.5 * h * k1_;
  writeY(s, y_, t0 + 0.5 * h);
  evaluate(s, k2_);
  y_ = y0_ + 0.5 * h * k2_;
  writeY(s, y_, t0 + 0.5 * h);
  evaluate(s, k3_);
  y_ = y0_ + h * k3_;
  writeY(s, y_, t0 + h);
  evaluate(s, k4_);
  y_ = y0_ + (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  writeY(s, y_, t0 + h);
}

void FixedStepIntegrator::step(State& s, double h) {
  system_.requireOwnState(s, "FixedStepIntegrator::step");
  if (!(h > 0) || !std::isfinite(h)) {
    std::ostringstream out;
    out << "FixedStepIntegrator::step: step size must be positive and finite; got " << h;
    throw std::invalid_argument(out.str());
  }
  if (method_ == FixedStepMethod::ExplicitEuler)
    stepEuler(s, h);
  else
    stepRungeKutta4(s, h);
  Vector& q = s.updQ();
  system_.getTree().normalizeQ(q);
  if (!y_.allFinite()) {
    std::ostringstream out;
    out << "FixedStepIntegrator::step: the state became non-finite at t = " << s.getTime()
        << "; reduce the step size or check the model's forces";
    throw std::runtime_error(out.str());
  }
}

void FixedStepIntegrator::integrateTo(State& s, double finalTime, double h) {
  const double t0 = s.getTime();
  if (!(finalTime >= t0)) {
    std::ostringstream out;
    out << "FixedStepIntegrator::integrateTo: final time " << finalTime
        << " is before the current time " << t0;
    throw std::invalid_argument(out.str());
  }
  const long steps = static_cast<long>(std::ceil((finalTime - t0) / h - 1e-12));
  for (long i = 0; i < steps; ++i) {
    const double target = (i + 1 == steps) ? finalTime : t0 + (i + 1) * h;
    step(s, target - s.getTime());
  }
}

}  // namespace sinew
