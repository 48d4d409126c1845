// Tests for engine/spatial/Rotation: construction from angle sequences, axis-angle
// and quaternions, the inverse conversions, and orthonormality.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/spatial/Rotation.h"

using namespace sinew;

namespace {

using Sequence = std::array<Axis, 3>;

constexpr Axis X = Axis::X, Y = Axis::Y, Z = Axis::Z;

// The 6 Cardan (Bryant) and 6 Euler sequences.
const std::vector<Sequence> kCardan = {{X, Y, Z}, {X, Z, Y}, {Y, X, Z},
                                       {Y, Z, X}, {Z, X, Y}, {Z, Y, X}};
const std::vector<Sequence> kEuler = {{X, Y, X}, {X, Z, X}, {Y, X, Y},
                                      {Y, Z, Y}, {Z, X, Z}, {Z, Y, Z}};

std::vector<Sequence> allSequences() {
  std::vector<Sequence> all = kCardan;
  all.insert(all.end(), kEuler.begin(), kEuler.end());
  return all;
}

bool isEuler(const Sequence& s) { return s[0] == s[2]; }

std::string name(const Sequence& s) {
  const char letters[] = {'X', 'Y', 'Z'};
  return {letters[static_cast<int>(s[0])], letters[static_cast<int>(s[1])],
          letters[static_cast<int>(s[2])]};
}

Sequence reversed(const Sequence& s) { return {s[2], s[1], s[0]}; }
Vec3 reversed(const Vec3& q) { return Vec3(q(2), q(1), q(0)); }

double maxAbs(const Mat33& m) { return m.cwiseAbs().maxCoeff(); }

// Rotations built from quaternions or axis-angle are orthonormal to a few ulps:
// about 2.3e-15 worst case over 1e5 random samples (R^T R itself rounds ~4e-16).
constexpr double kOrthonormal = 4e-15;

// Deterministic random numbers for all tests in this file.
class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  // From the raw mt19937 stream (fully specified by the standard, unlike the
  // distributions), so the samples are the same with every standard library.
  double uniform(double lo, double hi) { return lo + (hi - lo) * std::ldexp(engine_(), -32); }
  // Entries drawn one statement at a time, so the sequence does not depend on the
  // compiler's order of evaluating function arguments.
  template <int N>
  Eigen::Matrix<double, N, 1> uniformVector(double lo, double hi) {
    Eigen::Matrix<double, N, 1> v;
    for (int k = 0; k < N; ++k) v(k) = uniform(lo, hi);
    return v;
  }
  Vec3 unitVector() {
    Vec3 v;
    do {
      v = uniformVector<3>(-1, 1);
    } while (v.norm() < 0.1 || v.norm() > 1);
    return v.normalized();
  }
  Quaternion unitQuaternion() {
    Quaternion q;
    do {
      q = uniformVector<4>(-1, 1);
    } while (q.norm() < 0.1 || q.norm() > 1);
    return q.normalized();
  }
  // Angles strictly inside the principal ranges, keeping q2 at least `margin` away
  // from the singular values so that q1 and q3 are individually well defined.
  Vec3 principalAngles(const Sequence& s, double margin = 1e-3) {
    Vec3 q;
    q(0) = uniform(-kPi, kPi);
    q(1) = isEuler(s) ? uniform(margin, kPi - margin)
                      : uniform(-kPi / 2 + margin, kPi / 2 - margin);
    q(2) = uniform(-kPi, kPi);
    return q;
  }

 private:
  std::mt19937 engine_;
};

void checkInPrincipalRange(const Sequence& s, const Vec3& q) {
  CHECK(q(0) >= -kPi);
  CHECK(q(0) <= kPi);
  CHECK(q(2) >= -kPi);
  CHECK(q(2) <= kPi);
  if (isEuler(s)) {
    CHECK(q(1) >= 0);
    CHECK(q(1) <= kPi);
  } else {
    CHECK(q(1) >= -kPi / 2);
    CHECK(q(1) <= kPi / 2);
  }
}

}  // namespace

TEST_CASE("Rotation: aboutAxis textbook matrices") {
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  Mat33 Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, c, -s, 0, s, c;
  Ry << c, 0, s, 0, 1, 0, -s, 0, c;
  Rz << c, -s, 0, s, c, 0, 0, 0, 1;
  CHECK(maxAbs(Rotation::aboutAxis(X, a).matrix() - Rx) < 1e-16);
  CHECK(maxAbs(Rotation::aboutAxis(Y, a).matrix() - Ry) < 1e-16);
  CHECK(maxAbs(Rotation::aboutAxis(Z, a).matrix() - Rz) < 1e-16);

  // A quarter turn about z takes B's x axis to A's y axis (columns are B's axes in A).
  const Rotation R_AB = Rotation::aboutAxis(Z, kPi / 2);
  CHECK((R_AB.x() - Vec3(0, 1, 0)).norm() < 1e-15);
  CHECK((R_AB.y() - Vec3(-1, 0, 0)).norm() < 1e-15);
  CHECK((R_AB * Vec3(1, 0, 0) - Vec3(0, 1, 0)).norm() < 1e-15);
  CHECK(maxAbs((R_AB * R_AB.transpose()).matrix() - Mat33::Identity()) < 1e-15);
  CHECK(maxAbs(R_AB.inverse().matrix() - R_AB.matrix().transpose()) == 0);
}

TEST_CASE("Rotation: bodyFixed is the product of aboutAxis, and spaceFixed reverses it") {
  Random random(11);
  for (const Sequence& s : allSequences()) {
    CAPTURE(name(s));
    for (int n = 0; n < 20; ++n) {
      const Vec3 q = random.uniformVector<3>(-4, 4);
      const Mat33 product = (Rotation::aboutAxis(s[0], q(0)) * Rotation::aboutAxis(s[1], q(1)) *
                             Rotation::aboutAxis(s[2], q(2)))
                                .matrix();
      CHECK(maxAbs(Rotation::bodyFixed(s, q).matrix() - product) < 1e-15);
      // Space-fixed: about fixed a1 first, then a2, then a3.
      const Mat33 spaceProduct =
          (Rotation::aboutAxis(s[2], q(2)) * Rotation::aboutAxis(s[1], q(1)) *
           Rotation::aboutAxis(s[0], q(0)))
              .matrix();
      CHECK(maxAbs(Rotation::spaceFixed(s, q).matrix() - spaceProduct) < 1e-15);
      CHECK(maxAbs(Rotation::spaceFixed(s, q).matrix() -
                   Rotation::bodyFixed(reversed(s), reversed(q)).matrix()) < 1e-15);
      CHECK(Rotation::bodyFixed(s, q).orthonormalityError() < 1e-15);
    }
  }
  const Vec3 q(0.1, -0.2, 0.3);
  CHECK(maxAbs(Rotation::bodyFixedXYZ(q).matrix() - Rotation::bodyFixed({X, Y, Z}, q).matrix()) ==
        0);
}

TEST_CASE("Rotation: body-fixed angles round trip for all 12 sequences") {
  Random random(12);
  for (const Sequence& s : allSequences()) {
    CAPTURE(name(s));
    for (int n = 0; n < 500; ++n) {
      const Vec3 q = random.principalAngles(s);
      const Rotation R = Rotation::bodyFixed(s, q);
      const Vec3 back = R.toBodyFixed(s);
      CAPTURE(q.transpose());
      CAPTURE(back.transpose());
      // Angles within 1e-3 of a singularity carry error ~eps/1e-3.
      CHECK((back - q).cwiseAbs().maxCoeff() < 1e-11);
      CHECK(maxAbs(Rotation::bodyFixed(s, back).matrix() - R.matrix()) < 1e-14);
    }
    // And from an arbitrary rotation: the angles are in range and rebuild it.
    for (int n = 0; n < 200; ++n) {
      const Rotation R = Rotation::fromQuaternion(random.unitQuaternion());
      const Vec3 q = R.toBodyFixed(s);
      checkInPrincipalRange(s, q);
      CHECK(maxAbs(Rotation::bodyFixed(s, q).matrix() - R.matrix()) < 1e-14);
    }
  }
  const Vec3 q(0.4, -0.5, 0.6);
  CHECK((Rotation::bodyFixedXYZ(q).toBodyFixedXYZ() - q).norm() < 1e-15);
}

TEST_CASE("Rotation: space-fixed angles round trip for all 12 sequences") {
  Random random(13);
  for (const Sequence& s : allSequences()) {
    CAPTURE(name(s));
    for (int n = 0; n < 500; ++n) {
      const Vec3 q = random.principalAngles(s);
      const Rotation R = Rotation::spaceFixed(s, q);
      const Vec3 back = R.toSpaceFixed(s);
      CAPTURE(q.transpose());
      CAPTURE(back.transpose());
      CHECK((back - q).cwiseAbs().maxCoeff() < 1e-11);
      CHECK(maxAbs(Rotation::spaceFixed(s, back).matrix() - R.matrix()) < 1e-14);
    }
    for (int n = 0; n < 200; ++n) {
      const Rotation R = Rotation::fromQuaternion(random.unitQuaternion());
      const Vec3 q = R.toSpaceFixed(s);
      checkInPrincipalRange(s, q);
      CHECK(maxAbs(Rotation::spaceFixed(s, q).matrix() - R.matrix()) < 1e-14);
    }
  }
}

TEST_CASE("Rotation: gimbal lock sets q3 to 0 and still reproduces the matrix") {
  Random random(14);
  for (const Sequence& s : allSequences()) {
    CAPTURE(name(s));
    const std::vector<double> singular =
        isEuler(s) ? std::vector<double>{0.0, kPi} : std::vector<double>{kPi / 2, -kPi / 2};
    for (double q2 : singular) {
      CAPTURE(q2);
      for (int n = 0; n < 20; ++n) {
        Vec3 q = random.uniformVector<3>(-kPi, kPi);
        q(1) = q2;

        const Rotation Rb = Rotation::bodyFixed(s, q);
        const Vec3 qb = Rb.toBodyFixed(s);
        CHECK(qb(2) == 0);
        CHECK(std::abs(qb(1) - q2) < 1e-15);
        CHECK(maxAbs(Rotation::bodyFixed(s, qb).matrix() - Rb.matrix()) < 1e-14);
        checkInPrincipalRange(s, qb);

        const Rotation Rs = Rotation::spaceFixed(s, q);
        const Vec3 qs = Rs.toSpaceFixed(s);
        CHECK(qs(2) == 0);
        CHECK(std::abs(qs(1) - q2) < 1e-15);
        CHECK(maxAbs(Rotation::spaceFixed(s, qs).matrix() - Rs.matrix()) < 1e-14);
        checkInPrincipalRange(s, qs);
      }
    }
  }
  // Textbook: body-fixed XYZ with q2 = +pi/2 is Rx(q1 + q3) Ry(pi/2), so at the
  // lock the whole rotation about the coincident axes goes into q1.
  const Vec3 q = Rotation::bodyFixedXYZ(Vec3(0.3, kPi / 2, 0.4)).toBodyFixedXYZ();
  CHECK((q - Vec3(0.7, kPi / 2, 0)).norm() < 1e-15);
  // Near (not at) the lock the matrix is still reproduced to working precision.
  for (double gap : {1e-6, 1e-9, 1e-12, 1e-14}) {
    CAPTURE(gap);
    const Rotation R = Rotation::bodyFixedXYZ(Vec3(0.3, kPi / 2 - gap, 0.4));
    CHECK(maxAbs(Rotation::bodyFixedXYZ(R.toBodyFixedXYZ()).matrix() - R.matrix()) < 1e-14);
  }
}

TEST_CASE("Rotation: quaternion round trip and agreement with aboutDirection") {
  Random random(15);
  for (int n = 0; n < 1000; ++n) {
    Quaternion q = random.unitQuaternion();
    if (q(0) < 0) q = -q;
    const Rotation R = Rotation::fromQuaternion(q);
    CHECK(R.orthonormalityError() < kOrthonormal);
    CHECK(R.matrix().determinant() > 0);
    const Quaternion back = R.toQuaternion();
    CHECK(back(0) >= 0);
    CHECK(std::abs(back.norm() - 1) < 1e-15);
    CHECK((back - q).norm() < 1e-15);
    // -q is the same rotation; a scaled quaternion is normalized first.
    CHECK(maxAbs(Rotation::fromQuaternion(-q).matrix() - R.matrix()) < 1e-16);
    CHECK(maxAbs(Rotation::fromQuaternion(3.5 * q).matrix() - R.matrix()) < 4e-15);

    // q = [cos(a/2), sin(a/2) u] is the rotation by a about u.
    const Vec3 u = random.unitVector();
    const double angle = random.uniform(-2 * kPi, 2 * kPi);
    Quaternion qu;
    qu << std::cos(angle / 2), std::sin(angle / 2) * u;
    CHECK(maxAbs(Rotation::fromQuaternion(qu).matrix() -
                 Rotation::aboutDirection(u, angle).matrix()) < 4e-15);
    CHECK(Rotation::aboutDirection(u, angle).orthonormalityError() < kOrthonormal);
    // The direction is normalized: a scaled one gives the same rotation up to the
    // rounding of the normalization (a few ulps; FMA, as in SINEW_NATIVE, rounds it
    // differently from the scalar code).
    CHECK(maxAbs(Rotation::aboutDirection(2.5 * u, angle).matrix() -
                 Rotation::aboutDirection(u, angle).matrix()) < 4e-15);
  }
  // Every branch of Shepperd's method, including half turns where w = 0.
  const Vec3 oblique = Vec3(1, 2, 3).normalized();
  for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), oblique}) {
    for (double angle : {0.0, 0.5, 2.0, kPi - 1e-9, kPi}) {
      CAPTURE(axis.transpose());
      CAPTURE(angle);
      const Rotation R = Rotation::aboutDirection(axis, angle);
      const Quaternion q = R.toQuaternion();
      CHECK(q(0) >= 0);
      CHECK(std::abs(q(0) - std::cos(angle / 2)) < 1e-15);
      CHECK(std::abs(std::abs(q.tail<3>().dot(axis)) - std::sin(angle / 2)) < 1e-15);
      CHECK(maxAbs(Rotation::fromQuaternion(q).matrix() - R.matrix()) < 1e-15);
    }
  }
  CHECK((Rotation().toQuaternion() - Quaternion(1, 0, 0, 0)).norm() == 0);
}

TEST_CASE("Rotation: angle-axis round trip, including angles near 0 and near pi") {
  Random random(16);
  std::vector<double> angles = {0.0,  1e-15, 1e-12, 1e-8, 1e-4, 0.5,
                                2.0,  kPi - 1e-4, kPi - 1e-8, kPi - 1e-12, kPi};
  for (int n = 0; n < 200; ++n) angles.push_back(random.uniform(0, kPi));
  for (double angle : angles) {
    CAPTURE(angle);
    const Vec3 u = random.unitVector();
    const Rotation R = Rotation::aboutDirection(u, angle);
    const Vec4 aa = R.toAngleAxis();
    CHECK(aa(0) >= 0);
    CHECK(aa(0) <= kPi);
    CHECK(std::abs(aa(0) - angle) < 1e-15 * (1 + angle));
    CHECK(std::abs(aa.tail<3>().norm() - 1) < 1e-15);
    CHECK(maxAbs(Rotation::aboutDirection(aa.tail<3>(), aa(0)).matrix() - R.matrix()) < 1e-15);
    if (angle > 0) {
      // The axis is defined to ~eps/angle near 0; near pi its sign is free.
      const Vec3 axis = aa.tail<3>();
      const double axisError =
          angle > kPi - 1e-6 ? std::min((axis - u).norm(), (axis + u).norm()) : (axis - u).norm();
      CHECK(axisError < 1e-15 / std::min(angle, 1.0) + 1e-15);
    }
  }
  // A negative angle about u is a positive one about -u.
  const Vec4 aa = Rotation::aboutDirection(Vec3(0, 0, 1), -0.25).toAngleAxis();
  CHECK((aa - Vec4(0.25, 0, 0, -1)).norm() < 1e-15);
  CHECK((Rotation().toAngleAxis() - Vec4(0, 1, 0, 0)).norm() == 0);
}

TEST_CASE("Rotation: orthonormality survives 1e5 compositions of small rotations") {
  Random random(17);
  Rotation R_GB;
  Quaternion q_GB(1, 0, 0, 0);  // an independent composition, in quaternions
  for (int n = 0; n < 100000; ++n) {
    const Vec3 u = random.unitVector();
    const double angle = random.uniform(0, 1e-2);
    R_GB = R_GB * Rotation::aboutDirection(u, angle);
    const Eigen::Quaterniond step(Eigen::AngleAxisd(angle, u));
    const Eigen::Quaterniond composed =
        Eigen::Quaterniond(q_GB(0), q_GB(1), q_GB(2), q_GB(3)) * step;
    q_GB << composed.w(), composed.x(), composed.y(), composed.z();
    q_GB.normalize();
  }
  // Products of rotations are not re-orthonormalized; rounding errors grow like a
  // random walk and stay far below 1e-12 here. fromApproximateMatrix restores them.
  INFO("orthonormality error after 1e5 products: " << R_GB.orthonormalityError());
  CHECK(R_GB.orthonormalityError() < 1e-12);
  CHECK(maxAbs(R_GB.matrix() - Rotation::fromQuaternion(q_GB).matrix()) < 1e-10);
  CHECK(Rotation::fromApproximateMatrix(R_GB.matrix()).orthonormalityError() < 1e-15);
}

TEST_CASE("Rotation: fromMatrix accepts rotations and explains rejections") {
  const Rotation R = Rotation::bodyFixed({Z, X, Z}, Vec3(0.3, 1.1, -2.0));
  CHECK(maxAbs(Rotation::fromMatrix(R.matrix()).matrix() - R.matrix()) < 1e-15);

  // Within the 1e-9 tolerance the matrix is accepted and cleaned up.
  const Mat33 slightlyOff = R.matrix() * (1 + 1e-11);
  const Rotation cleaned = Rotation::fromMatrix(slightlyOff);
  CHECK(cleaned.orthonormalityError() < 1e-15);
  CHECK(maxAbs(cleaned.matrix() - R.matrix()) < 1e-15);

  CHECK_THROWS_WITH_AS(Rotation::fromMatrix(1.01 * R.matrix()),
                       doctest::Contains("Rotation::fromMatrix: matrix is not orthonormal; "
                                         "||R^T R - 1|| = 0.0201, expected < 1e-09; use "
                                         "fromApproximateMatrix to orthonormalize"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::fromMatrix(-R.matrix()),
                       doctest::Contains("matrix is a reflection, not a rotation; det = -1"),
                       std::invalid_argument);
  Mat33 bad = R.matrix();
  bad(1, 2) = std::nan("");
  CHECK_THROWS_WITH_AS(Rotation::fromMatrix(bad), doctest::Contains("non-finite entries"),
                       std::invalid_argument);
}

TEST_CASE("Rotation: fromApproximateMatrix is the polar decomposition") {
  Random random(18);
  for (int n = 0; n < 200; ++n) {
    const Rotation R = Rotation::fromQuaternion(random.unitQuaternion());
    // R (1 + S) with S small and symmetric is already in polar form, so its
    // orthonormal factor is exactly R.
    Mat33 S;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) S(r, c) = random.uniform(-0.05, 0.05);
    S = 0.5 * (S + S.transpose()).eval();
    const Rotation Q = Rotation::fromApproximateMatrix(R.matrix() * (Mat33::Identity() + S));
    CHECK(Q.orthonormalityError() < 1e-15);
    CHECK(Q.matrix().determinant() > 0);
    CHECK(maxAbs(Q.matrix() - R.matrix()) < 1e-14);
    // A uniformly scaled rotation also has R as its orthonormal factor.
    CHECK(maxAbs(Rotation::fromApproximateMatrix(7.0 * R.matrix()).matrix() - R.matrix()) <
          1e-15);
  }
  CHECK_THROWS_WITH_AS(Rotation::fromApproximateMatrix(-Mat33::Identity()),
                       doctest::Contains("Rotation::fromApproximateMatrix: matrix is singular or "
                                         "a reflection; det = -1, expected > 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::fromApproximateMatrix(Mat33::Zero()),
                       doctest::Contains("det = 0, expected > 0"), std::invalid_argument);
}

TEST_CASE("Rotation: invalid sequences, directions and quaternions are rejected") {
  const Vec3 q(0.1, 0.2, 0.3);
  const std::string expected =
      ": invalid rotation sequence; got XXY, expected axes X, Y or Z with a1 != a2 and "
      "a2 != a3; use a Cardan sequence (e.g. XYZ) or an Euler sequence (e.g. ZXZ)";
  CHECK_THROWS_WITH_AS(Rotation::bodyFixed({X, X, Y}, q),
                       doctest::Contains(("Rotation::bodyFixed" + expected).c_str()),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::spaceFixed({X, X, Y}, q),
                       doctest::Contains(("Rotation::spaceFixed" + expected).c_str()),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation().toBodyFixed({X, X, Y}),
                       doctest::Contains(("Rotation::toBodyFixed" + expected).c_str()),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation().toSpaceFixed({X, X, Y}),
                       doctest::Contains("Rotation::toSpaceFixed: invalid rotation sequence; "
                                         "got XXY"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::bodyFixed({Z, Y, Y}, q), doctest::Contains("got ZYY"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::bodyFixed({Z, static_cast<Axis>(7), Y}, q),
                       doctest::Contains("got Z?Y"), std::invalid_argument);
  CHECK_NOTHROW(Rotation::bodyFixed({Z, Y, Z}, q));  // Euler: a1 == a3 is fine

  CHECK_THROWS_WITH_AS(Rotation::aboutDirection(Vec3::Zero(), 1.0),
                       doctest::Contains("Rotation::aboutDirection: direction has zero or "
                                         "non-finite length; got (0, 0, 0), expected a nonzero "
                                         "finite vector; give the rotation axis"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::fromQuaternion(Quaternion::Zero()),
                       doctest::Contains("Rotation::fromQuaternion: quaternion has zero or "
                                         "non-finite length; got (0, 0, 0, 0)"),
                       std::invalid_argument);
  CHECK_THROWS_AS(Rotation::fromQuaternion(Quaternion(std::nan(""), 0, 0, 1)),
                  std::invalid_argument);
  CHECK_THROWS_WITH_AS(Rotation::aboutAxis(static_cast<Axis>(3), 1.0),
                       doctest::Contains("Rotation::aboutAxis: invalid axis"),
                       std::invalid_argument);
}
