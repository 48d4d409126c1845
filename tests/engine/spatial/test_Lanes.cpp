// Tests for engine/spatial/Lanes.h: the padded articulated-inertia operations
// of the forward-dynamics kernels, in both register types (Lanes4, as the AVX2
// set computes, and Triple, as the baseline set does), against the 6x6 matrix
// algebra they stand for: phi(p) P phi(p)^T with phi = [1 [p]x; 0 1], P x and
// P - g y^T.
#include <doctest/doctest.h>

#include <random>

#include "engine/spatial/Lanes.h"

using namespace sinew;

namespace {

SpatialMat phi(const Vec3& p) {
  SpatialMat m = SpatialMat::Identity();
  m.topRightCorner<3, 3>() = crossMatrix(p);
  return m;
}

Vec3 randomVec3(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return Vec3(u(rng), u(rng), u(rng));
}

// A symmetric positive definite 6x6 (a random articulated inertia: a spatial
// inertia plus a random Gram matrix, so that no block is special).
SpatialMat randomArticulatedInertia(std::mt19937& rng) {
  SpatialMat R;
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 36; ++i) R(i) = u(rng);
  SpatialInertia M;
  M.mass = 2.5;
  M.c = randomVec3(rng);
  M.I_O = Inertia(1.0, 1.5, 2.0, 0.1, -0.2, 0.3).matrix();
  const SpatialMat P = M.toMatrix() + R * R.transpose();
  return (P + P.transpose()) * 0.5;  // exactly symmetric
}

PaddedArticulatedInertia padded(const SpatialMat& m) {
  PaddedArticulatedInertia P{};
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 3; ++i) P.col[j].w[i] = m(i, j), P.col[j].v[i] = m(3 + i, j);
  return P;
}

SpatialVec toSpatialVec(const SpatialLanes& x) {
  SpatialVec v;
  for (int i = 0; i < 3; ++i) v(i) = x.w[i], v(3 + i) = x.v[i];
  return v;
}

double relativeError(const SpatialMat& a, const SpatialMat& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

bool padsAreZero(const PaddedArticulatedInertia& P) {
  for (const SpatialLanes& c : P.col)
    if (c.w[3] != 0 || c.v[3] != 0) return false;
  return true;
}

}  // namespace

TEST_CASE_TEMPLATE("Lanes: the padded articulated-inertia operations are the 6x6 algebra", L,
                   Lanes4, Triple) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const SpatialMat Pm = randomArticulatedInertia(rng);
    const PaddedArticulatedInertia P = padded(Pm);
    const Vec3 p = randomVec3(rng);
    const SpatialMat shifted = phi(p) * Pm * phi(p).transpose();

    SpatialInertia M;
    M.mass = 1.5;
    M.c = randomVec3(rng);
    M.I_O = Inertia(0.5, 0.7, 0.9, 0.05, 0.02, -0.03).matrix();
    PaddedArticulatedInertia out{};
    setSpatialInertia<L>(M, out);
    CHECK(relativeError(toMatrix(out), M.toMatrix()) < 1e-15);

    shiftInto<L, false>(P, load3<L>(p.data()), out);
    CHECK(relativeError(toMatrix(out), shifted) < 1e-13);
    shiftInto<L, false>(P, load3<L>(p.data()), out, &M);
    CHECK(relativeError(toMatrix(out), shifted + M.toMatrix()) < 1e-13);
    shiftInto<L, true>(P, load3<L>(p.data()), out);
    CHECK(relativeError(toMatrix(out), 2 * shifted + M.toMatrix()) < 1e-13);
    if constexpr (std::is_same_v<L, Lanes4>) CHECK(padsAreZero(out));
    CHECK(toMatrix(out) == toMatrix(out).transpose());  // exactly, as the passes need

    SpatialVec x;
    x << randomVec3(rng), randomVec3(rng);
    SpatialLanes product;
    toStorage(multiply(P, load6<L>(x.data())), product);
    CHECK((toSpatialVec(product) - Pm * x).norm() < 1e-13 * (Pm * x).norm());
    SpatialVec angularOnly = x;
    angularOnly.tail<3>().setZero();
    toStorage(multiplyAngular(P, load3<L>(x.data())), product);
    CHECK((toSpatialVec(product) - Pm * angularOnly).norm() < 1e-13 * (Pm * x).norm());

    // A joint's downdate with one mobility: y = P h, g = y / h^T y.
    const SpatialVec y = Pm * x;
    const SpatialVec g = y / x.dot(y);
    PaddedArticulatedInertia down{};
    downdate(P, load6<L>(g.data()), load6<L>(y.data()), down);
    const SpatialMat expected = Pm - g * y.transpose();
    CHECK(relativeError(toMatrix(down), expected) < 1e-13);
    CHECK((expected * x).norm() < 1e-12 * (Pm * x).norm());  // the mobility is taken out
    PaddedArticulatedInertia one{};
    downdateOne(P, load6<L>(y.data()), 1 / x.dot(y), one);
    CHECK(relativeError(toMatrix(one), expected) < 1e-13);
    CHECK(toMatrix(one) == toMatrix(one).transpose());
    // symmetrize leaves a symmetric P as it is and makes a perturbed one symmetric.
    PaddedArticulatedInertia perturbed = P;
    perturbed.col[1].w[0] += 1e-3, perturbed.col[4].v[2] -= 1e-3, perturbed.col[5].w[1] += 1e-3;
    symmetrize<L>(perturbed);
    if constexpr (std::is_same_v<L, Lanes4>) {
      CHECK(toMatrix(perturbed) == toMatrix(perturbed).transpose());
      CHECK(relativeError(toMatrix(perturbed), Pm) < 1e-3);
    }
  }
}

TEST_CASE_TEMPLATE("Lanes: cross and dot products, and the zero pad", L, Lanes4, Triple) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 a = randomVec3(rng), b = randomVec3(rng);
    Lanes4 stored{};
    toStorage(cross(load3<L>(a.data()), load3<L>(b.data())), stored);
    const Vec3 c(stored[0], stored[1], stored[2]);
    CHECK((c - a.cross(b)).norm() < 1e-15);
    const double pad = stored[3];
    CHECK(pad == 0);
    CHECK(dot(load3<L>(a.data()), load3<L>(b.data())) == doctest::Approx(a.dot(b)).epsilon(1e-15));
  }
  // The over-reading loads take exactly three entries and zero the pad.
  const double column[7] = {1, 2, 3, 4, 5, 6, 7};
  Lanes4 ahead{}, behind{};
  toStorage(load3Ahead<L>(column), ahead);
  toStorage(load3Behind<L>(column + 4), behind);
  CHECK((ahead[0] == 1 && ahead[1] == 2 && ahead[2] == 3 && ahead[3] == 0));
  CHECK((behind[0] == 5 && behind[1] == 6 && behind[2] == 7 && behind[3] == 0));
}
