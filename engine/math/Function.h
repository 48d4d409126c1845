#pragma once
// Functions of one or more arguments with their partial derivatives: the
// mathematics shared by function-based mobilizers, muscles, controllers and the
// modeling layer (prescribed motion, control curves, CustomJoint axes).
#include <memory>
#include <span>

#include "engine/math/FunctionChecks.h"

namespace sinew {

class Function {
 public:
  virtual ~Function() = default;

  /// Number of arguments the function takes.
  virtual int argumentSize() const = 0;
  /// Highest derivative order supported (at least 2 for use in a mobilizer).
  virtual int maxDerivativeOrder() const = 0;
  /// f(x); x.size() == argumentSize().
  virtual double calcValue(std::span<const double> x) const = 0;
  /// Partial derivative d^k f / dx_{c1} ... dx_{ck} for components c = {c1..ck}
  /// (k = c.size() >= 1). Returns 0 for k > maxDerivativeOrder() only if the
  /// function is a polynomial of lower degree; otherwise throws.
  virtual double calcDerivative(std::span<const int> components,
                                std::span<const double> x) const = 0;
  virtual std::unique_ptr<Function> clone() const = 0;
  /// Class name used in error messages, e.g. "SimmSpline".
  virtual const char* typeName() const { return "Function"; }
};

/// Convenience base for functions of a single argument.
class ScalarFunction : public Function {
 public:
  int argumentSize() const final { return 1; }
  /// Throws std::invalid_argument unless x.size() == 1.
  double calcValue(std::span<const double> x) const final {
    requireArgumentCount(typeName(), x.size(), 1);
    return value(x[0]);
  }
  /// Throws std::invalid_argument unless x.size() == 1 and every component is 0.
  double calcDerivative(std::span<const int> components,
                        std::span<const double> x) const final {
    requireArgumentCount(typeName(), x.size(), 1);
    requireComponents(typeName(), components, 1);
    return derivative(static_cast<int>(components.size()), x[0]);
  }
  /// f(x).
  virtual double value(double x) const = 0;
  /// d^order f / dx^order, order >= 1.
  virtual double derivative(int order, double x) const = 0;
};

}  // namespace sinew
