#pragma once
// Scalar 3x3 kernels for the per-body passes. Eigen's fixed 3x3 expressions are
// not vectorized without AVX and are often left out of line in large kernels;
// these are written entry by entry so the compiler keeps them in registers.
// Matrices are column-major Mat33 (M(i, j) = row i, column j).
#include "engine/spatial/Spatial.h"

/// For these small products and the inertia updates of the per-body passes: GCC
/// otherwise leaves some out of line in the larger kernels, and the call costs
/// about as much as the arithmetic (argument set-up, spills of the 3x3 blocks).
#if defined(__GNUC__)
#define SINEW_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define SINEW_ALWAYS_INLINE inline
#endif

namespace sinew {

/// out = [a00 a01 a02; a01 a11 a12; a02 a12 a22], entry by entry (Eigen's comma
/// initializer is often left out of line in the larger kernels).
SINEW_ALWAYS_INLINE void setSymmetric(double a00, double a01, double a02, double a11, double a12,
                                      double a22, Mat33& out) {
  out(0, 0) = a00, out(0, 1) = a01, out(0, 2) = a02;
  out(1, 0) = a01, out(1, 1) = a11, out(1, 2) = a12;
  out(2, 0) = a02, out(2, 1) = a12, out(2, 2) = a22;
}

/// M v.
SINEW_ALWAYS_INLINE Vec3 mul(const Mat33& M, const Vec3& v) {
  return Vec3(M(0, 0) * v.x() + M(0, 1) * v.y() + M(0, 2) * v.z(),
              M(1, 0) * v.x() + M(1, 1) * v.y() + M(1, 2) * v.z(),
              M(2, 0) * v.x() + M(2, 1) * v.y() + M(2, 2) * v.z());
}

/// M^T v.
SINEW_ALWAYS_INLINE Vec3 mulTransposed(const Mat33& M, const Vec3& v) {
  return Vec3(M(0, 0) * v.x() + M(1, 0) * v.y() + M(2, 0) * v.z(),
              M(0, 1) * v.x() + M(1, 1) * v.y() + M(2, 1) * v.z(),
              M(0, 2) * v.x() + M(1, 2) * v.y() + M(2, 2) * v.z());
}

/// S v for a symmetric S (reads only the upper triangle).
SINEW_ALWAYS_INLINE Vec3 mulSymmetric(const Mat33& S, const Vec3& v) {
  return Vec3(S(0, 0) * v.x() + S(0, 1) * v.y() + S(0, 2) * v.z(),
              S(0, 1) * v.x() + S(1, 1) * v.y() + S(1, 2) * v.z(),
              S(0, 2) * v.x() + S(1, 2) * v.y() + S(2, 2) * v.z());
}

/// out = R I R^T for a symmetric I (reads its upper triangle): T = R I, then the
/// six unique entries out(i, j) = T.row(i) . R.row(j), mirrored.
SINEW_ALWAYS_INLINE void rotateSymmetric(const Mat33& R, const Mat33& I, Mat33& out) {
  // All reads happen before the first write, so `out` may alias R or I and the
  // compiler needs no alias checks.
  double T[3][3];
  for (int i = 0; i < 3; ++i) {
    T[i][0] = R(i, 0) * I(0, 0) + R(i, 1) * I(0, 1) + R(i, 2) * I(0, 2);
    T[i][1] = R(i, 0) * I(0, 1) + R(i, 1) * I(1, 1) + R(i, 2) * I(1, 2);
    T[i][2] = R(i, 0) * I(0, 2) + R(i, 1) * I(1, 2) + R(i, 2) * I(2, 2);
  }
  const auto entry = [&](int i, int j) {
    return T[i][0] * R(j, 0) + T[i][1] * R(j, 1) + T[i][2] * R(j, 2);
  };
  const double o00 = entry(0, 0), o01 = entry(0, 1), o02 = entry(0, 2);
  const double o11 = entry(1, 1), o12 = entry(1, 2), o22 = entry(2, 2);
  setSymmetric(o00, o01, o02, o11, o12, o22, out);
}

/// out = R diag(d) R^T: T = R diag(d), then out(i, j) = T.row(i) . R.row(j),
/// mirrored. `out` may alias R.
SINEW_ALWAYS_INLINE void rotateDiagonal(const Mat33& R, const Vec3& d, Mat33& out) {
  double T[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) T[i][k] = R(i, k) * d(k);
  const auto entry = [&](int i, int j) {
    return T[i][0] * R(j, 0) + T[i][1] * R(j, 1) + T[i][2] * R(j, 2);
  };
  const double o00 = entry(0, 0), o01 = entry(0, 1), o02 = entry(0, 2);
  const double o11 = entry(1, 1), o12 = entry(1, 2), o22 = entry(2, 2);
  setSymmetric(o00, o01, o02, o11, o12, o22, out);
}

/// out = M - g y^T (general). `out` may alias M.
SINEW_ALWAYS_INLINE void downdate(const Mat33& M, const Vec3& g, const Vec3& y, Mat33& out) {
  for (int j = 0; j < 3; ++j) out.col(j) = M.col(j) - y(j) * g;
}

/// out = S - g y^T for a symmetric result (g parallel to y; reads the upper
/// triangle of S): the six unique entries, mirrored. `out` may alias S.
SINEW_ALWAYS_INLINE void symmetricDowndate(const Mat33& S, const Vec3& g, const Vec3& y,
                                           Mat33& out) {
  const double o00 = S(0, 0) - g(0) * y(0), o01 = S(0, 1) - g(0) * y(1),
               o02 = S(0, 2) - g(0) * y(2), o11 = S(1, 1) - g(1) * y(1),
               o12 = S(1, 2) - g(1) * y(2), o22 = S(2, 2) - g(2) * y(2);
  setSymmetric(o00, o01, o02, o11, o12, o22, out);
}

}  // namespace sinew
