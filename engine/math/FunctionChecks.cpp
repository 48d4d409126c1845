#include "engine/math/FunctionChecks.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sinew {
namespace {

[[noreturn]] void fail(std::string_view type, const std::string& what) {
  throw std::invalid_argument(std::string(type) + ": " + what);
}

std::string str(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

void throwArgumentCount(std::string_view type, std::size_t got, int expected) {
  fail(type, "wrong number of arguments; got " + std::to_string(got) + ", expected " +
                 std::to_string(expected) + "; pass one value per argument");
}

void throwDerivativeOrder(std::string_view type, int order) {
  fail(type, "derivative order must be at least 1; got " + std::to_string(order) +
                 "; use calcValue for the value itself");
}

void throwComponent(std::string_view type, int component, int argumentSize) {
  fail(type, "derivative component out of range; got " + std::to_string(component) +
                 ", expected 0.." + std::to_string(argumentSize - 1) +
                 "; components index the function's arguments");
}

void requireFinite(std::string_view type, std::string_view property, double value) {
  if (!std::isfinite(value))
    fail(type, std::string(property) + " must be finite; got " + str(value) +
                   "; check the model file");
}

void requireAllFinite(std::string_view type, std::string_view property,
                      std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      fail(type, std::string(property) + " must be finite; got " + std::string(property) +
                     "[" + std::to_string(i) + "] = " + str(values[i]) +
                     "; check the model file");
}

void requireKnots(std::string_view type, std::span<const double> x,
                  std::span<const double> y, int minPoints) {
  if (x.size() != y.size())
    fail(type, "x and y must have the same size; got " + std::to_string(x.size()) +
                   " x values and " + std::to_string(y.size()) +
                   " y values; give one y per x");
  if (x.size() < static_cast<std::size_t>(minPoints))
    fail(type, "too few points; got " + std::to_string(x.size()) + ", expected at least " +
                   std::to_string(minPoints) + "; add points");
  requireAllFinite(type, "x", x);
  requireAllFinite(type, "y", y);
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      fail(type, "x must be strictly increasing; got x[" + std::to_string(i) +
                     "] = " + str(x[i]) + " after x[" + std::to_string(i - 1) +
                     "] = " + str(x[i - 1]) + "; sort the points and remove duplicates");
}

int findInterval(std::span<const double> x, double t) {
  const auto last = static_cast<std::ptrdiff_t>(x.size()) - 2;
  const auto k = std::upper_bound(x.begin(), x.end(), t) - x.begin() - 1;
  return static_cast<int>(std::clamp<std::ptrdiff_t>(k, 0, last));
}

}  // namespace sinew
