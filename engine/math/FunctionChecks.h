#pragma once
// Validation and knot lookup shared by the Function implementations. Every
// check throws std::invalid_argument whose message starts with the class name,
// e.g. "SimmSpline: x must be strictly increasing; got x[3] = 0.2 after
// x[2] = 0.5; sort the points and remove duplicates". The inline checks cost a
// compare on the hot path; the message is only built when they fail.
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>

namespace sinew {

/// maxDerivativeOrder() of a function whose derivatives of every order exist.
inline constexpr int kUnboundedDerivativeOrder = std::numeric_limits<int>::max();

[[noreturn]] void throwArgumentCount(std::string_view type, std::size_t got, int expected);
[[noreturn]] void throwDerivativeOrder(std::string_view type, int order);
[[noreturn]] void throwComponent(std::string_view type, int component, int argumentSize);

/// x.size() == expected.
inline void requireArgumentCount(std::string_view type, std::size_t got, int expected) {
  if (got != static_cast<std::size_t>(expected)) throwArgumentCount(type, got, expected);
}

/// order >= 1.
inline void requireDerivativeOrder(std::string_view type, int order) {
  if (order < 1) throwDerivativeOrder(type, order);
}

/// At least one component, each in [0, argumentSize).
inline void requireComponents(std::string_view type, std::span<const int> components,
                              int argumentSize) {
  if (components.empty()) throwDerivativeOrder(type, 0);
  for (int c : components)
    if (c < 0 || c >= argumentSize) throwComponent(type, c, argumentSize);
}

/// A finite property value.
void requireFinite(std::string_view type, std::string_view property, double value);
/// Every entry finite.
void requireAllFinite(std::string_view type, std::string_view property,
                      std::span<const double> values);
/// Knot data: same sizes, at least minPoints, finite, x strictly increasing.
void requireKnots(std::string_view type, std::span<const double> x,
                  std::span<const double> y, int minPoints);

/// Interval k with x[k] <= t < x[k+1], clamped to [0, n-2]; needs n >= 2.
/// Binary search, no allocation.
int findInterval(std::span<const double> x, double t);

}  // namespace sinew
