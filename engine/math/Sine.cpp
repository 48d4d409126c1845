#include "engine/math/Sine.h"

#include <cmath>

namespace sinew {

Sine::Sine(double amplitude, double omega, double phase, double offset)
    : amplitude_(amplitude), omega_(omega), phase_(phase), offset_(offset) {
  requireFinite("Sine", "amplitude", amplitude);
  requireFinite("Sine", "omega", omega);
  requireFinite("Sine", "phase", phase);
  requireFinite("Sine", "offset", offset);
}

double Sine::value(double x) const { return amplitude_ * std::sin(omega_ * x + phase_) + offset_; }

// d^k/dx^k sin(w x + p) = w^k sin(w x + p + k pi/2), taken exactly by k mod 4.
double Sine::derivative(int order, double x) const {
  requireDerivativeOrder("Sine", order);
  const double arg = omega_ * x + phase_;
  const double scale = amplitude_ * std::pow(omega_, order);
  switch (order % 4) {
    case 0: return scale * std::sin(arg);
    case 1: return scale * std::cos(arg);
    case 2: return -scale * std::sin(arg);
    default: return -scale * std::cos(arg);
  }
}

std::unique_ptr<Function> Sine::clone() const { return std::make_unique<Sine>(*this); }

}  // namespace sinew
