#pragma once
// Comparing a run with a reference table recorded at other times: the value at t
// of the cubic through the four samples nearest t (4-point Lagrange). Unlike a
// spline it has no end conditions, so the fast first milliseconds of a muscle's
// activation are not bent by a boundary condition.
#include <algorithm>
#include <vector>

namespace sinew::testing {

/// `valueAt(i)` is sample i's value, `times` ascending with at least 4 entries.
template <class ValueAt>
double lagrangeCubicAt(const std::vector<double>& times, ValueAt&& valueAt, double t) {
  const int n = static_cast<int>(times.size());
  const int after = static_cast<int>(std::lower_bound(times.begin(), times.end(), t) - times.begin());
  const int first = std::clamp(after - 2, 0, n - 4);
  double value = 0;
  for (int i = first; i < first + 4; ++i) {
    double weight = 1;
    for (int j = first; j < first + 4; ++j)
      if (j != i) weight *= (t - times[j]) / (times[i] - times[j]);
    value += weight * valueAt(i);
  }
  return value;
}

}  // namespace sinew::testing
