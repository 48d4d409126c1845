// Tests for engine/spatial/Transform against explicit 4x4 homogeneous matrices
// (guide 5.4.4): X_AB = [R_AB p_AB; 0 0 0 1] acts on points [p; 1] and vectors [v; 0].
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "engine/spatial/Transform.h"

using namespace sinew;

namespace {

using Mat44 = Eigen::Matrix4d;

Mat44 homogeneous(const Transform& X) {
  Mat44 H = Mat44::Identity();
  H.topLeftCorner<3, 3>() = X.R().matrix();
  H.topRightCorner<3, 1>() = X.p();
  return H;
}

class RandomTransforms {
 public:
  explicit RandomTransforms(unsigned seed) : engine_(seed) {}
  // From the raw mt19937 stream (fully specified by the standard, unlike the
  // distributions), so the samples are the same with every standard library.
  double uniform(double lo, double hi) { return lo + (hi - lo) * std::ldexp(engine_(), -32); }
  // One draw per statement: the sequence must not depend on argument evaluation order.
  Vec3 vector() {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v(k) = uniform(-2, 2);
    return v;
  }
  Transform transform() {
    Vec3 angles = vector();
    angles(1) *= 0.25 * kPi;  // keep q2 in [-pi/2, pi/2]
    const Rotation R = Rotation::bodyFixedXYZ(angles);
    return Transform(R, vector());
  }

 private:
  std::mt19937 engine_;
};

double maxAbs(const Mat44& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("Transform: textbook point and vector application") {
  // B is turned a quarter turn about z and its origin sits at (1, 2, 3) in G.
  const Transform X_GB(Rotation::aboutAxis(Axis::Z, kPi / 2), Vec3(1, 2, 3));
  const Vec3 p_BS(1, 0, 0);
  // A point is rotated and shifted; a vector is only rotated.
  CHECK((X_GB * p_BS - Vec3(1, 3, 3)).norm() < 1e-15);
  CHECK((X_GB.rotate(p_BS) - Vec3(0, 1, 0)).norm() < 1e-15);
  // Guide 5.4.4: p_B = ~X_GB * p_G and v_B = ~R_GB * v_G.
  const Vec3 p_G(1, 3, 3);
  CHECK((X_GB.inverse() * p_G - p_BS).norm() < 1e-15);
  CHECK((X_GB.R().transpose() * Vec3(0, 1, 0) - Vec3(1, 0, 0)).norm() < 1e-15);

  const Transform identity;
  CHECK((identity * p_BS - p_BS).norm() == 0);
  const Transform shift(Vec3(4, 5, 6));
  CHECK((shift * p_BS - Vec3(5, 5, 6)).norm() == 0);
  CHECK((shift.rotate(p_BS) - p_BS).norm() == 0);

  Transform X;
  X.setR(X_GB.R());
  X.setP(X_GB.p());
  CHECK(maxAbs(homogeneous(X) - homogeneous(X_GB)) == 0);
}

TEST_CASE("Transform: composition and inverse agree with 4x4 matrices") {
  RandomTransforms random(21);
  for (int n = 0; n < 200; ++n) {
    const Transform X_AB = random.transform();
    const Transform X_BC = random.transform();
    const Transform X_AC = X_AB * X_BC;
    CHECK(maxAbs(homogeneous(X_AC) - homogeneous(X_AB) * homogeneous(X_BC)) < 1e-14);

    const Transform X_BA = X_AB.inverse();
    CHECK(maxAbs(homogeneous(X_BA) - homogeneous(X_AB).inverse()) < 1e-14);
    CHECK(maxAbs(homogeneous(X_AB * X_BA) - Mat44::Identity()) < 1e-14);
    CHECK(maxAbs(homogeneous(X_BA * X_AB) - Mat44::Identity()) < 1e-14);
    CHECK(X_BA.R().orthonormalityError() < 1e-15);

    // Inner letters cancel: X_CA = X_CB * X_BA = (X_AB * X_BC)^-1.
    CHECK(maxAbs(homogeneous(X_BC.inverse() * X_BA) - homogeneous(X_AC.inverse())) < 1e-14);

    // Points are [p; 1], vectors [v; 0].
    const Vec3 p_CS = random.vector();
    const Vec3 v_C = random.vector();
    Vec4 point, vector;
    point << p_CS, 1;
    vector << v_C, 0;
    CHECK((X_AC * p_CS - (homogeneous(X_AC) * point).head<3>()).norm() < 1e-14);
    CHECK((X_AC.rotate(v_C) - (homogeneous(X_AC) * vector).head<3>()).norm() < 1e-14);
    CHECK((X_AB * (X_BC * p_CS) - X_AC * p_CS).norm() < 1e-14);
    // The difference of two points is a vector: shifting cancels.
    const Vec3 q_CS = random.vector();
    CHECK(((X_AC * p_CS - X_AC * q_CS) - X_AC.rotate(p_CS - q_CS)).norm() < 1e-14);
    // Rigid motions preserve distances.
    CHECK(std::abs((X_AC * p_CS - X_AC * q_CS).norm() - (p_CS - q_CS).norm()) < 1e-14);
  }
}
