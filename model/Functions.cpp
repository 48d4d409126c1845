#include "model/Functions.h"

#include <cmath>
#include <stdexcept>

#include "engine/math/Constant.h"
#include "engine/math/GCVSpline.h"
#include "engine/math/LinearFunction.h"
#include "engine/math/MultiplierFunction.h"
#include "engine/math/NaturalCubicSpline.h"
#include "engine/math/PiecewiseConstantFunction.h"
#include "engine/math/PiecewiseLinearFunction.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/SimmSpline.h"
#include "engine/math/Sine.h"
#include "engine/math/StepFunction.h"

namespace sinew::model {
namespace {

/// Runs an engine constructor, re-throwing its complaint with the component named.
template <class Make>
std::unique_ptr<sinew::Function> build(const Component& owner, Make make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    owner.fail(e.what());
  }
}

}  // namespace

void FunctionComponent::validate() const { createFunction(); }

const FunctionComponent& getFunctionProperty(const Component& owner, const Property& p) {
  if (!p.hasObject()) owner.failProperty(p.getName(), "no function given");
  return static_cast<const FunctionComponent&>(p.getObject());
}

// Constant -------------------------------------------------------------------------
Constant::Constant(double value) {
  value_ = addProperty(Property::makeDouble("value", 0.0));
  if (value != 0.0) setValue(value);
}
std::unique_ptr<sinew::Function> Constant::createFunction() const {
  requireFinite(value_);
  return std::make_unique<sinew::Constant>(getValue());
}

// LinearFunction ---------------------------------------------------------------------
LinearFunction::LinearFunction(double slope, double intercept) {
  coefficients_ = addProperty(Property::makeDoubleList("coefficients", {1.0, 0.0}));
  if (slope != 1.0 || intercept != 0.0) setCoefficients(slope, intercept);
}
std::unique_ptr<sinew::Function> LinearFunction::createFunction() const {
  const auto& c = getDoubleList(coefficients_);
  if (c.size() != 2) failProperty("coefficients", "expected 2 values (slope, intercept)");
  requireFinite(coefficients_);
  return std::make_unique<sinew::LinearFunction>(c[0], c[1]);
}

// PolynomialFunction -------------------------------------------------------------------
PolynomialFunction::PolynomialFunction() {
  coefficients_ = addProperty(Property::makeDoubleList("coefficients", {}));
}
PolynomialFunction::PolynomialFunction(std::vector<double> coefficients) : PolynomialFunction() {
  setCoefficients(std::move(coefficients));
}
std::unique_ptr<sinew::Function> PolynomialFunction::createFunction() const {
  if (getCoefficients().empty()) failProperty("coefficients", "needs at least one coefficient");
  requireFinite(coefficients_);
  return build(*this, [&] { return std::make_unique<sinew::PolynomialFunction>(getCoefficients()); });
}

// (x, y) functions ----------------------------------------------------------------------
XYFunction::XYFunction(int minimumPoints) : minimumPoints_(minimumPoints) {
  x_ = addProperty(Property::makeDoubleList("x", {}));
  y_ = addProperty(Property::makeDoubleList("y", {}));
}
void XYFunction::validateShape() const {
  const auto& x = getX();
  const auto& y = getY();
  if (static_cast<int>(x.size()) < minimumPoints_)
    failProperty("x", "got " + std::to_string(x.size()) + " points, expected at least " +
                          std::to_string(minimumPoints_));
  if (y.size() != x.size())
    failProperty("y", "got " + std::to_string(y.size()) + " values, expected " +
                          std::to_string(x.size()) + " (the size of 'x')");
  requireFinite(x_);
  requireFinite(y_);
  for (size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      failProperty("x", "must be strictly increasing (x[" + std::to_string(i) + "] <= x[" +
                            std::to_string(i - 1) + "])");
}

#define SINEW_XY_CREATE(Class)                                                           \
  std::unique_ptr<sinew::Function> Class::createFunction() const {                      \
    validateShape();                                                                     \
    return build(*this, [&] { return std::make_unique<sinew::Class>(getX(), getY()); }); \
  }
SINEW_XY_CREATE(PiecewiseLinearFunction)
SINEW_XY_CREATE(PiecewiseConstantFunction)
SINEW_XY_CREATE(SimmSpline)
SINEW_XY_CREATE(NaturalCubicSpline)
#undef SINEW_XY_CREATE

// GCVSpline ---------------------------------------------------------------------------
GCVSpline::GCVSpline() : ComponentBase(2) {
  // OpenSim's order: half_order, error_variance, x, weights, coefficients; x and y
  // were added by XYFunction (the table order only affects how a writer orders them).
  halfOrder_ = addProperty(Property::makeInt("half_order", 3));
  errorVariance_ = addProperty(Property::makeDouble("error_variance", 0.0));
  weights_ = addProperty(Property::makeDoubleList("weights", {}));
  coefficients_ = addProperty(Property::makeDoubleList("coefficients", {}));
}
GCVSpline::GCVSpline(int halfOrder, std::vector<double> x, std::vector<double> y) : GCVSpline() {
  setHalfOrder(halfOrder);
  setXY(std::move(x), std::move(y));
}
void GCVSpline::validate() const { createFunction(); }
std::unique_ptr<sinew::Function> GCVSpline::createFunction() const {
  validateShape();
  const int m = getHalfOrder();
  if (m < 1 || m > 4) failProperty("half_order", "supported half orders are 1..4");
  if (static_cast<int>(getX().size()) < 2 * m)
    failProperty("x", "got " + std::to_string(getX().size()) + " points, expected at least " +
                          std::to_string(2 * m) + " (2 half_order)");
  if (getErrorVariance() != 0.0)
    failProperty("error_variance", "only interpolating splines (0) are supported");
  const auto& w = getDoubleList(weights_);
  if (!w.empty() && w.size() != getX().size())
    failProperty("weights", "expected " + std::to_string(getX().size()) + " values (one per x) or none");
  return build(*this, [&] { return std::make_unique<sinew::GCVSpline>(m, getX(), getY(), w, 0.0); });
}

// StepFunction ---------------------------------------------------------------------------
StepFunction::StepFunction(double t0, double t1, double v0, double v1) {
  start_ = addProperty(Property::makeDouble("transition_start_time", 0.99));
  end_ = addProperty(Property::makeDouble("transition_end_time", 1.01));
  startValue_ = addProperty(Property::makeDouble("start_value", 0.0));
  endValue_ = addProperty(Property::makeDouble("end_value", 1.0));
  if (t0 != 0.99) setDouble(start_, t0);
  if (t1 != 1.01) setDouble(end_, t1);
  if (v0 != 0.0) setDouble(startValue_, v0);
  if (v1 != 1.0) setDouble(endValue_, v1);
}
std::unique_ptr<sinew::Function> StepFunction::createFunction() const {
  for (int p : {start_, end_, startValue_, endValue_}) requireFinite(p);
  if (getDouble(start_) == getDouble(end_))
    failProperty("transition_end_time", "must differ from transition_start_time");
  return std::make_unique<sinew::StepFunction>(getDouble(start_), getDouble(end_),
                                               getDouble(startValue_), getDouble(endValue_));
}

// Sine -------------------------------------------------------------------------------------
Sine::Sine(double amplitude, double omega, double phase, double offset) {
  amplitude_ = addProperty(Property::makeDouble("amplitude", 1.0));
  omega_ = addProperty(Property::makeDouble("omega", 1.0));
  phase_ = addProperty(Property::makeDouble("phase", 0.0));
  offset_ = addProperty(Property::makeDouble("offset", 0.0));
  if (amplitude != 1.0) setDouble(amplitude_, amplitude);
  if (omega != 1.0) setDouble(omega_, omega);
  if (phase != 0.0) setDouble(phase_, phase);
  if (offset != 0.0) setDouble(offset_, offset);
}
std::unique_ptr<sinew::Function> Sine::createFunction() const {
  for (int p : {amplitude_, omega_, phase_, offset_}) requireFinite(p);
  return std::make_unique<sinew::Sine>(getDouble(amplitude_), getDouble(omega_),
                                       getDouble(phase_), getDouble(offset_));
}

// MultiplierFunction --------------------------------------------------------------------------
MultiplierFunction::MultiplierFunction() {
  function_ = addProperty(Property::makeObject("function", "Function", false));
  scale_ = addProperty(Property::makeDouble("scale", 1.0));
}
MultiplierFunction::MultiplierFunction(std::unique_ptr<FunctionComponent> f, double scale)
    : MultiplierFunction() {
  setFunction(std::move(f));
  if (scale != 1.0) setScale(scale);
}
void MultiplierFunction::setFunction(std::unique_ptr<FunctionComponent> f) {
  updProperty(function_).setObject(std::move(f));
}
std::unique_ptr<sinew::Function> MultiplierFunction::createFunction() const {
  requireFinite(scale_);
  auto inner = getFunctionProperty(*this, getProperty(function_)).createFunction();
  return build(*this, [&] { return std::make_unique<sinew::MultiplierFunction>(std::move(inner), getScale()); });
}

}  // namespace sinew::model
