#pragma once
// Functions as model components (OpenSim's Function types): each holds its
// OpenSim properties and builds the engine function (engine/math) on demand.
//   Constant                  value (0)
//   LinearFunction            coefficients (slope intercept = 1 0)
//   PolynomialFunction        coefficients (highest order first; none by default)
//   PiecewiseLinearFunction   x, y
//   PiecewiseConstantFunction x, y
//   SimmSpline                x, y
//   NaturalCubicSpline        x, y
//   GCVSpline                 half_order (3), error_variance (0), x, y, weights,
//                             coefficients (kept for the round trip, refitted)
//   StepFunction              transition_start_time (0.99), transition_end_time (1.01),
//                             start_value (0), end_value (1)
//   Sine                      amplitude (1), omega (1), phase (0), offset (0)
//   MultiplierFunction        function (Object, Function), scale (1)
#include <memory>
#include <vector>

#include "engine/math/Function.h"
#include "model/Component.h"

namespace sinew::model {

/// Base of every function component (category "Function").
class FunctionComponent : public Component {
 public:
  const char* category() const override { return "Function"; }
  /// Validates and builds the engine function. Throws std::invalid_argument
  /// naming the component and the property.
  virtual std::unique_ptr<sinew::Function> createFunction() const = 0;
  /// createFunction() as a shared immutable function (what mobilizers and
  /// constraints hold).
  std::shared_ptr<const sinew::Function> createSharedFunction() const { return createFunction(); }
  void validate() const override;

 protected:
  using Component::Component;
};

class Constant final : public ComponentBase<Constant, FunctionComponent> {
 public:
  explicit Constant(double value = 0.0);
  const char* typeName() const override { return "Constant"; }
  double getValue() const { return getDouble(value_); }
  void setValue(double v) { setDouble(value_, v); }
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int value_;
};

class LinearFunction final : public ComponentBase<LinearFunction, FunctionComponent> {
 public:
  explicit LinearFunction(double slope = 1.0, double intercept = 0.0);
  const char* typeName() const override { return "LinearFunction"; }
  double getSlope() const { return getDoubleList(coefficients_).at(0); }
  double getIntercept() const { return getDoubleList(coefficients_).at(1); }
  void setCoefficients(double slope, double intercept) { setDoubleList(coefficients_, {slope, intercept}); }
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int coefficients_;
};

class PolynomialFunction final : public ComponentBase<PolynomialFunction, FunctionComponent> {
 public:
  PolynomialFunction();
  /// Highest order first.
  explicit PolynomialFunction(std::vector<double> coefficients);
  const char* typeName() const override { return "PolynomialFunction"; }
  const std::vector<double>& getCoefficients() const { return getDoubleList(coefficients_); }
  void setCoefficients(std::vector<double> c) { setDoubleList(coefficients_, std::move(c)); }
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int coefficients_;
};

/// Shared by the (x, y) tabulated functions.
class XYFunction : public FunctionComponent {
 public:
  const std::vector<double>& getX() const { return getDoubleList(x_); }
  const std::vector<double>& getY() const { return getDoubleList(y_); }
  void setXY(std::vector<double> x, std::vector<double> y) {
    setDoubleList(x_, std::move(x));
    setDoubleList(y_, std::move(y));
  }

 protected:
  explicit XYFunction(int minimumPoints);
  /// Sizes match, at least the minimum number of points, finite, x increasing.
  void validateShape() const;
  int x_, y_;
  int minimumPoints_;
};

class PiecewiseLinearFunction final : public ComponentBase<PiecewiseLinearFunction, XYFunction> {
 public:
  PiecewiseLinearFunction() : ComponentBase(2) {}
  PiecewiseLinearFunction(std::vector<double> x, std::vector<double> y) : ComponentBase(2) { setXY(std::move(x), std::move(y)); }
  const char* typeName() const override { return "PiecewiseLinearFunction"; }
  std::unique_ptr<sinew::Function> createFunction() const override;
};

class PiecewiseConstantFunction final : public ComponentBase<PiecewiseConstantFunction, XYFunction> {
 public:
  PiecewiseConstantFunction() : ComponentBase(1) {}
  PiecewiseConstantFunction(std::vector<double> x, std::vector<double> y) : ComponentBase(1) { setXY(std::move(x), std::move(y)); }
  const char* typeName() const override { return "PiecewiseConstantFunction"; }
  std::unique_ptr<sinew::Function> createFunction() const override;
};

class SimmSpline final : public ComponentBase<SimmSpline, XYFunction> {
 public:
  SimmSpline() : ComponentBase(2) {}
  SimmSpline(std::vector<double> x, std::vector<double> y) : ComponentBase(2) { setXY(std::move(x), std::move(y)); }
  const char* typeName() const override { return "SimmSpline"; }
  std::unique_ptr<sinew::Function> createFunction() const override;
};

class NaturalCubicSpline final : public ComponentBase<NaturalCubicSpline, XYFunction> {
 public:
  NaturalCubicSpline() : ComponentBase(2) {}
  NaturalCubicSpline(std::vector<double> x, std::vector<double> y) : ComponentBase(2) { setXY(std::move(x), std::move(y)); }
  const char* typeName() const override { return "NaturalCubicSpline"; }
  std::unique_ptr<sinew::Function> createFunction() const override;
};

class GCVSpline final : public ComponentBase<GCVSpline, XYFunction> {
 public:
  GCVSpline();
  GCVSpline(int halfOrder, std::vector<double> x, std::vector<double> y);
  const char* typeName() const override { return "GCVSpline"; }
  int getHalfOrder() const { return getInt(halfOrder_); }
  void setHalfOrder(int m) { setInt(halfOrder_, m); }
  double getErrorVariance() const { return getDouble(errorVariance_); }
  void setErrorVariance(double v) { setDouble(errorVariance_, v); }
  void validate() const override;
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int halfOrder_, errorVariance_, weights_, coefficients_;
};

class StepFunction final : public ComponentBase<StepFunction, FunctionComponent> {
 public:
  explicit StepFunction(double transitionStartTime = 0.99, double transitionEndTime = 1.01,
                        double startValue = 0.0, double endValue = 1.0);
  const char* typeName() const override { return "StepFunction"; }
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int start_, end_, startValue_, endValue_;
};

class Sine final : public ComponentBase<Sine, FunctionComponent> {
 public:
  explicit Sine(double amplitude = 1.0, double omega = 1.0, double phase = 0.0, double offset = 0.0);
  const char* typeName() const override { return "Sine"; }
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int amplitude_, omega_, phase_, offset_;
};

class MultiplierFunction final : public ComponentBase<MultiplierFunction, FunctionComponent> {
 public:
  MultiplierFunction();
  MultiplierFunction(std::unique_ptr<FunctionComponent> function, double scale);
  const char* typeName() const override { return "MultiplierFunction"; }
  double getScale() const { return getDouble(scale_); }
  void setScale(double s) { setDouble(scale_, s); }
  void setFunction(std::unique_ptr<FunctionComponent> f);
  std::unique_ptr<sinew::Function> createFunction() const override;

 private:
  int function_, scale_;
};

/// The function held by an Object property (throws naming `owner` and the
/// property when it is absent).
const FunctionComponent& getFunctionProperty(const Component& owner, const Property& p);

}  // namespace sinew::model
