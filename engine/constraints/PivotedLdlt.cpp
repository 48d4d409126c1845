#include "engine/constraints/PivotedLdlt.h"

#include <stdexcept>
#include <utility>

namespace sinew {

void PivotedLdlt::reserve(int n) {
  LD_.setZero(n, n);
  perm_.assign(n, 0);
  work_.setZero(n);
}

void PivotedLdlt::factor(const Matrix& A, int n, double tolerance) {
  if (n > LD_.rows())
    throw std::logic_error("PivotedLdlt::factor: matrix larger than reserved");
  n_ = n;
  for (int j = 0; j < n; ++j) {
    perm_[j] = j;
    for (int i = j; i < n; ++i) LD_(i, j) = A(i, j);
  }
  double maxDiagonal = 0;
  for (int i = 0; i < n; ++i) maxDiagonal = std::max(maxDiagonal, LD_(i, i));
  const double threshold = tolerance * maxDiagonal;
  // Symmetric swap of rows/columns i and j in the lower triangle.
  auto swapSymmetric = [&](int i, int j) {  // i < j
    for (int k = 0; k < i; ++k) std::swap(LD_(i, k), LD_(j, k));
    for (int k = i + 1; k < j; ++k) std::swap(LD_(k, i), LD_(j, k));
    for (int k = j + 1; k < n; ++k) std::swap(LD_(k, i), LD_(k, j));
    std::swap(LD_(i, i), LD_(j, j));
    std::swap(perm_[i], perm_[j]);
  };
  rank_ = 0;
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int i = k + 1; i < n; ++i)
      if (LD_(i, i) > LD_(pivot, pivot)) pivot = i;
    if (!(LD_(pivot, pivot) > threshold) || maxDiagonal == 0) break;
    if (pivot != k) swapSymmetric(k, pivot);
    const double d = LD_(k, k);
    // Schur complement of the trailing block, then L's column k.
    for (int j = k + 1; j < n; ++j) {
      const double ajk = LD_(j, k);
      for (int i = j; i < n; ++i) LD_(i, j) -= LD_(i, k) * ajk / d;
    }
    for (int i = k + 1; i < n; ++i) LD_(i, k) /= d;
    rank_ = k + 1;
  }
}

void PivotedLdlt::solve(const Vector& b, Vector& x) const {
  const int r = rank_;
  // y = P^T b; forward substitution with L (unit lower, first r columns).
  for (int k = 0; k < n_; ++k) work_[k] = b[perm_[k]];
  for (int k = 0; k < r; ++k)
    for (int i = k + 1; i < r; ++i) work_[i] -= LD_(i, k) * work_[k];
  for (int k = 0; k < r; ++k) work_[k] /= LD_(k, k);
  for (int k = r; k < n_; ++k) work_[k] = 0;
  for (int k = r - 1; k >= 0; --k)
    for (int i = k + 1; i < r; ++i) work_[k] -= LD_(i, k) * work_[i];
  for (int k = 0; k < n_; ++k) x[perm_[k]] = work_[k];
}

}  // namespace sinew
