#pragma once
// Fixed-capacity matrices sized by a mobilizer's number of mobilities N
// (0..6, or Eigen::Dynamic with at most 6), so per-body kernels never allocate.
#include "engine/spatial/Spatial.h"

namespace sinew {

inline constexpr int kMaxMobilities = 6;

template <int N>
inline constexpr int kMaxOf = (N == Eigen::Dynamic ? kMaxMobilities : N);

/// 6 x N: columns are the spatial velocities produced by unit mobilities.
template <int N>
using JointMatrix = Eigen::Matrix<double, 6, N, Eigen::ColMajor, 6, kMaxOf<N>>;
template <int N>
using JointVector = Eigen::Matrix<double, N, 1, Eigen::ColMajor, kMaxOf<N>, 1>;
template <int N>
using JointSquare = Eigen::Matrix<double, N, N, Eigen::ColMajor, kMaxOf<N>, kMaxOf<N>>;

using Matrix6x6 = Eigen::Matrix<double, 6, 6>;

/// The first n columns of a 6x6 storage matrix, with a compile-time width when N is fixed.
template <int N, class Derived>
auto firstColumns(Eigen::MatrixBase<Derived>& m, int n) {
  if constexpr (N == Eigen::Dynamic) {
    return m.leftCols(n);
  } else {
    (void)n;
    return m.template leftCols<N>();
  }
}
template <int N, class Derived>
auto firstColumns(const Eigen::MatrixBase<Derived>& m, int n) {
  if constexpr (N == Eigen::Dynamic) {
    return m.leftCols(n);
  } else {
    (void)n;
    return m.template leftCols<N>();
  }
}
/// The leading n x n block of a 6x6 storage matrix.
template <int N, class Derived>
auto leadingBlock(Eigen::MatrixBase<Derived>& m, int n) {
  if constexpr (N == Eigen::Dynamic) {
    return m.topLeftCorner(n, n);
  } else {
    (void)n;
    return m.template topLeftCorner<N, N>();
  }
}
template <int N, class Derived>
auto leadingBlock(const Eigen::MatrixBase<Derived>& m, int n) {
  if constexpr (N == Eigen::Dynamic) {
    return m.topLeftCorner(n, n);
  } else {
    (void)n;
    return m.template topLeftCorner<N, N>();
  }
}
/// The first n entries of a vector segment starting at `start`.
template <int N, class Derived>
auto segmentOf(Eigen::MatrixBase<Derived>& v, int start, int n) {
  if constexpr (N == Eigen::Dynamic) {
    return v.segment(start, n);
  } else {
    (void)n;
    return v.template segment<N>(start);
  }
}
template <int N, class Derived>
auto segmentOf(const Eigen::MatrixBase<Derived>& v, int start, int n) {
  if constexpr (N == Eigen::Dynamic) {
    return v.segment(start, n);
  } else {
    (void)n;
    return v.template segment<N>(start);
  }
}

}  // namespace sinew
