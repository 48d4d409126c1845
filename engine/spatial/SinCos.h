#pragma once
// sin and cos of one angle together, for the rotations the mobilizers form from
// q on every position pass (about half the cost of the library's sincos).
// The angle is reduced to r in [-pi/4, pi/4] with pi/2 split in three parts
// (Cody and Waite 1980): the first two carry 33 bits, so k * part is exact for
// |k| < 2^20. sin r and cos r are their Taylor series through r^15 and r^16,
// whose first omitted terms (pi/4)^17 / 17! and (pi/4)^18 / 18! are below
// 5e-17. Angles beyond 1e5 rad, and non-finite ones, go to std::sin/std::cos.
#include <cmath>

namespace sinew {

struct SinCos {
  double sin = 0, cos = 1;
};

// The reduction and the series, for one angle (double) or, lane by lane, for
// several (the AVX2 position kernels' four at a time, KinematicsKernels.inc).
namespace sincos_detail {
inline constexpr double kLimit = 1e5;  // beyond it (and for NaN): std::sin, std::cos
inline constexpr double kTwoOverPi = 0.63661977236758134308;
inline constexpr double kHalfPi1 = 1.5707963267341256;  // pi/2 = kHalfPi1 + kHalfPi2 + kHalfPi3
inline constexpr double kHalfPi2 = 6.077100506303966e-11;
inline constexpr double kHalfPi3 = 2.0222662487959506e-21;

/// r = angle - k pi/2, for the nearest integer k (given as a double).
template <class T>
inline T reduce(const T& angle, const T& k) {
  return ((angle - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;
}

/// sin r and cos r for |r| <= pi/4: Horner in r^2 with the coefficients
/// (-1)^n / (2n+1)! and (-1)^n / (2n)!.
template <class T>
inline void series(const T& r, T& s, T& c) {
  const T r2 = r * r;
  s = r + r * r2 *
              (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
              r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
              r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 +
              r2 * (1.0 / 20922789888000))))))));
}
}  // namespace sincos_detail

inline SinCos sinCos(double angle) {
  using namespace sincos_detail;
  if (!(std::abs(angle) <= kLimit)) return {std::sin(angle), std::cos(angle)};
  const long k = static_cast<long>(angle * kTwoOverPi + std::copysign(0.5, angle));
  double s, c;
  series(reduce(angle, static_cast<double>(k)), s, c);
  // angle = k pi/2 + r: the quadrant k mod 4 swaps and negates (sin r, cos r),
  // chosen by indexing rather than branching (k varies unpredictably with q).
  const double sinCosR[2] = {s, c};
  const auto sign = [](long j) { return 1.0 - static_cast<double>(j & 2); };
  return {sign(k) * sinCosR[k & 1], sign(k + 1) * sinCosR[(k + 1) & 1]};
}

}  // namespace sinew
