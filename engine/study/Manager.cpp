#include "engine/study/Manager.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sinew {

Manager::Manager(const System& system, Integrator& integrator)
    : system_(system), integrator_(integrator) {
  if (&integrator.getSystem() != &system)
    throw std::invalid_argument(std::string("Manager: the ") + integrator.getMethodName() +
                                " integrator was made for another System; make it with this one");
}

void Manager::setReportInterval(double interval) {
  if (!(interval >= 0) || !std::isfinite(interval)) {
    std::ostringstream out;
    out << "Manager::setReportInterval: the interval must be >= 0 and finite (0 for every "
           "step); got "
        << interval;
    throw std::invalid_argument(out.str());
  }
  interval_ = interval;
}

void Manager::record(const State& s) {
  if (record_) trajectory_.append(s);
  for (Observer* o : observers_) o->step(s);
}

const State& Manager::integrate(const State& initial, double finalTime) {
  system_.requireOwnState(initial, "Manager::integrate");
  const double t0 = initial.getTime();
  if (!(finalTime >= t0)) {
    std::ostringstream out;
    out << "Manager::integrate: the final time " << finalTime << " is before the initial time "
        << t0 << "; give a final time >= the state's time";
    throw std::invalid_argument(out.str());
  }
  const StateLayout& layout = system_.getLayout();
  trajectory_.reset(layout.nq, layout.nu, static_cast<int>(layout.zNames.size()));
  if (record_ && interval_ > 0)
    trajectory_.reserve(static_cast<int>(std::ceil((finalTime - t0) / interval_)) + 2);

  integrator_.initialize(initial);
  const State& start = integrator_.getState();
  system_.realize(start, Stage::Velocity);
  for (Observer* o : observers_) o->begin(start);
  record(start);

  if (interval_ > 0) {
    // Report times closer to tf than this merge with it.
    const double tLast = finalTime - 1e-12 * std::max(1.0, std::abs(finalTime));
    for (long k = 1;; ++k) {
      const double t = t0 + static_cast<double>(k) * interval_;
      if (!(t < tLast)) break;
      record(integrator_.stepTo(t, finalTime));
    }
    if (integrator_.getTime() < finalTime) record(integrator_.stepTo(finalTime, finalTime));
  } else {
    while (integrator_.getTime() < finalTime) record(integrator_.step(finalTime));
  }

  const State& last = integrator_.getState();
  for (Observer* o : observers_) o->end(last);
  return last;
}

}  // namespace sinew
