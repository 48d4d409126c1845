// The rank-revealing LDL^T: full rank against Eigen's Cholesky, rank-deficient
// consistent systems solved exactly, the rank found, the zero matrix.
#include <doctest/doctest.h>

#include <random>

#include <Eigen/Cholesky>

#include "engine/constraints/PivotedLdlt.h"

using namespace sinew;

namespace {

Matrix randomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  Matrix A(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) A(i, j) = d(rng);
  return A;
}

}  // namespace

TEST_CASE("pivoted LDLT solves a positive definite system as Cholesky does") {
  const Matrix B = randomMatrix(6, 9, 1);
  const Matrix S = B * B.transpose();
  const Vector b = randomMatrix(6, 1, 2);
  PivotedLdlt f;
  f.reserve(8);
  f.factor(S, 6);
  CHECK(f.rank() == 6);
  Vector x(6);
  f.solve(b, x);
  const Vector reference = S.llt().solve(b);
  CHECK((x - reference).norm() <= 1e-12 * reference.norm());
}

TEST_CASE("pivoted LDLT finds the rank and solves consistent redundant systems") {
  // Rows 2 and 4 of G are combinations of the others: S = G G^T has rank 3.
  Matrix G = randomMatrix(5, 7, 3);
  G.row(2) = 0.5 * G.row(0) - 2.0 * G.row(1);
  G.row(4) = G.row(3) + G.row(1);
  const Matrix S = G * G.transpose();
  const Vector r = G * randomMatrix(7, 1, 4);  // consistent: r in the range of G
  PivotedLdlt f;
  f.reserve(5);
  f.factor(S, 5);
  CHECK(f.rank() == 3);
  Vector y(5);
  f.solve(r, y);
  CHECK((S * y - r).norm() <= 1e-12 * r.norm());
  // G^T y is then the minimum-norm solution of G du = r.
  const Vector du = G.transpose() * y;
  const Vector minimumNorm = G.completeOrthogonalDecomposition().pseudoInverse() * r;
  CHECK((du - minimumNorm).norm() <= 1e-10 * minimumNorm.norm());
}

TEST_CASE("pivoted LDLT of a zero or partly zero matrix") {
  PivotedLdlt f;
  f.reserve(3);
  Matrix S = Matrix::Zero(3, 3);
  f.factor(S, 3);
  CHECK(f.rank() == 0);
  Vector x(3), b = Vector::Ones(3);
  f.solve(b, x);
  CHECK(x.isZero(0));
  // One zero row and column (a Ball's out-of-plane row in a planar linkage).
  S << 2, 0, 1, 0, 0, 0, 1, 0, 3;
  f.factor(S, 3);
  CHECK(f.rank() == 2);
  b << 1, 0, 2;
  f.solve(b, x);
  CHECK(x[1] == 0);
  CHECK((S * x - b).norm() <= 1e-14);
  CHECK_THROWS_WITH_AS(f.factor(Matrix::Zero(4, 4), 4), doctest::Contains("larger than reserved"),
                       std::logic_error);
}
