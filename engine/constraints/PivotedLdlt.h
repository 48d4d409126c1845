#pragma once
// Rank-revealing LDL^T of a symmetric positive semidefinite matrix by diagonal
// pivoting (Golub & Van Loan 2013, sec. 4.2.8, pivoted Cholesky): at step k the
// largest remaining diagonal entry is moved to (k, k); the factorization stops
// when that entry is at most tolerance * max diag(A), and that k is the
// numerical rank r. Then P^T A P = L D L^T on the first r pivots, and solve()
// returns the basic solution: the r independent equations (pivoted order) hold
// exactly and the components of the dependent ones are zero. For a consistent
// system (redundant constraints) every equation then holds.
//
// Storage is allocated by reserve(); factor() and solve() allocate nothing.
#include <vector>

#include "engine/spatial/Spatial.h"

namespace sinew {

class PivotedLdlt {
 public:
  /// Default tolerance on remaining pivots, relative to the largest diagonal
  /// entry of A (for A = G M^-1 G^T: singular values of G below ~3e-7 of the
  /// largest count as dependent).
  static constexpr double kDefaultTolerance = 1e-13;

  /// Room for matrices up to n x n.
  void reserve(int n);
  /// Factors the leading n x n block of A (its lower triangle is read).
  void factor(const Matrix& A, int n, double tolerance = kDefaultTolerance);
  int size() const { return n_; }
  int rank() const { return rank_; }
  /// x = the basic solution of A x = b (first size() entries of b and x used;
  /// x may not alias b).
  void solve(const Vector& b, Vector& x) const;

 private:
  Matrix LD_;              ///< L below the diagonal, D on it (pivoted order)
  std::vector<int> perm_;  ///< row k of the factor is row perm_[k] of A
  mutable Vector work_;
  int n_ = 0, rank_ = 0;
};

}  // namespace sinew
