// The scalar 3x3 kernels of the per-body passes against plain Eigen products.
#include <doctest/doctest.h>

#include <random>

#include "engine/spatial/Rotation.h"
#include "engine/spatial/SmallKernels.h"

using namespace sinew;

namespace {

Mat33 randomMatrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1, 1);
  Mat33 m;
  for (int i = 0; i < 9; ++i) m(i) = d(rng);
  return m;
}

Vec3 randomVector(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1, 1);
  return Vec3(d(rng), d(rng), d(rng));
}

Rotation randomRotation(std::mt19937& rng) {
  return Rotation::fromQuaternion(Quaternion(randomVector(rng).homogeneous()));
}

}  // namespace

TEST_CASE("rotateDiagonal and rotateSymmetric equal R I R^T") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat33 R = randomRotation(rng).matrix();
    const Vec3 d = randomVector(rng).cwiseAbs();
    Mat33 out;
    rotateDiagonal(R, d, out);
    const Mat33 expectedDiagonal = R * d.asDiagonal() * R.transpose();
    CHECK((out - expectedDiagonal).norm() < 1e-14);
    CHECK(out == out.transpose());

    const Mat33 M = randomMatrix(rng);
    const Mat33 I = M + M.transpose();
    rotateSymmetric(R, I, out);
    CHECK((out - R * I * R.transpose()).norm() < 1e-14);
    CHECK(out == out.transpose());
  }
}

TEST_CASE("downdate and symmetricDowndate equal S - g y^T, also in place") {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat33 M = randomMatrix(rng);
    const Vec3 g = randomVector(rng), y = randomVector(rng);
    Mat33 out;
    downdate(M, g, y, out);
    CHECK((out - (M - g * y.transpose())).norm() < 1e-15);
    Mat33 inPlace = M;
    downdate(inPlace, g, y, inPlace);
    CHECK(inPlace == out);

    const Mat33 S = M + M.transpose();
    const Vec3 gParallel = 0.3 * y;  // the ABA's G = y / D
    symmetricDowndate(S, gParallel, y, out);
    CHECK((out - (S - gParallel * y.transpose())).norm() < 1e-15);
    CHECK(out == out.transpose());
  }
}

TEST_CASE("mul, mulTransposed and mulSymmetric equal the Eigen products") {
  std::mt19937 rng(9);
  const Mat33 M = randomMatrix(rng);
  const Mat33 S = M + M.transpose();
  const Vec3 v = randomVector(rng);
  CHECK((mul(M, v) - M * v).norm() < 1e-15);
  CHECK((mulTransposed(M, v) - M.transpose() * v).norm() < 1e-15);
  CHECK((mulSymmetric(S, v) - S * v).norm() < 1e-15);
}
