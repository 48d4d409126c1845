#include "engine/spatial/Rotation.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

namespace sinew {
namespace {

// fromMatrix accepts ||R^T R - 1||max up to this (Rotation.h).
constexpr double kOrthonormalityTolerance = 1e-9;
// Below this value of cos(q2) (Cardan) or sin(q2) (Euler) the sequence is treated
// as singular (gimbal lock) and q3 is set to 0. Larger values still
// give angles that reproduce the matrix to working precision; only the split
// between q1 and q3 becomes ill-conditioned as the singularity is approached.
constexpr double kGimbalLockTolerance = 16 * std::numeric_limits<double>::epsilon();

// An angle sequence resolved into matrix indices: rotations about axes a1, a2, a3
// where i = a1, j = a2, k is the remaining axis, and e = +1 if (i, j, k) is a
// cyclic permutation of (0, 1, 2), -1 otherwise. Cardan: a3 == k; Euler: a3 == i.
struct Sequence {
  int i, j, k, a3;
  double e;
  bool euler;
};

char axisName(Axis a) {
  switch (a) {
    case Axis::X: return 'X';
    case Axis::Y: return 'Y';
    case Axis::Z: return 'Z';
  }
  return '?';
}

bool isAxis(Axis a) { return a == Axis::X || a == Axis::Y || a == Axis::Z; }

// Throws for sequences that do not define three independent rotations.
Sequence resolveSequence(const char* where, const std::array<Axis, 3>& axes) {
  if (!isAxis(axes[0]) || !isAxis(axes[1]) || !isAxis(axes[2]) || axes[0] == axes[1] ||
      axes[1] == axes[2]) {
    std::ostringstream out;
    out << where << ": invalid rotation sequence; got " << axisName(axes[0])
        << axisName(axes[1]) << axisName(axes[2])
        << ", expected axes X, Y or Z with a1 != a2 and a2 != a3; use a Cardan sequence"
        << " (e.g. XYZ) or an Euler sequence (e.g. ZXZ)";
    throw std::invalid_argument(out.str());
  }
  Sequence s{};
  s.i = static_cast<int>(axes[0]);
  s.j = static_cast<int>(axes[1]);
  s.k = 3 - s.i - s.j;
  s.a3 = static_cast<int>(axes[2]);
  s.e = ((s.j - s.i + 3) % 3 == 1) ? 1.0 : -1.0;
  s.euler = (s.a3 == s.i);
  return s;
}

std::array<Axis, 3> reversed(const std::array<Axis, 3>& axes) {
  return {axes[2], axes[1], axes[0]};
}

Mat33 axisMatrix(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat33 m;
  switch (axis) {
    case 0: m << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case 1: m << c, 0, s, 0, 1, 0, -s, 0, c; break;
    default: m << c, -s, 0, s, c, 0, 0, 0, 1; break;
  }
  return m;
}

double maxDeviationFromIdentity(const Mat33& R) {
  return (R.transpose() * R - Mat33::Identity()).cwiseAbs().maxCoeff();
}

// One Newton-Schulz step towards the polar factor, R <- R (3 - R^T R) / 2: squares
// the orthonormality error of a nearly orthonormal matrix (Higham, Functions of
// Matrices, 2008, ch. 8).
Mat33 polished(const Mat33& R) {
  return 0.5 * R * (3.0 * Mat33::Identity() - R.transpose() * R);
}

// The middle angle q2, common to both variants below. Cardan: row i of R is
// [c2 c3, -e c2 s3, e s2] in the (i, j, k) columns; Euler: [c2, s2 s3, e s2 c3].
// Returns q2 and writes cos q2 >= 0 (Cardan) or sin q2 >= 0 (Euler) to offAxis.
double middleAngle(const Sequence& s, const Mat33& R, double& offAxis) {
  if (s.euler) {
    offAxis = std::hypot(R(s.i, s.j), R(s.i, s.k));
    return std::atan2(offAxis, R(s.i, s.i));
  }
  offAxis = std::hypot(R(s.i, s.i), R(s.i, s.j));
  return std::atan2(s.e * R(s.i, s.k), offAxis);
}

// Body-fixed angles of R = R_a1(q1) R_a2(q2) R_a3(q3) with q3 = 0 at a singularity.
// q3 comes from row i (entries of size offAxis); q1 then comes from the O(1)
// entries of R R_a3(q3)^T = R_i(q1) R_j(q2), whose column j is column j of
// R_i(q1) = [c1 e_j + e s1 e_k], so q1 absorbs any error in q3.
Vec3 anglesZeroLast(const Sequence& s, const Mat33& R) {
  double offAxis = 0;
  const double q2 = middleAngle(s, R, offAxis);
  double q3 = 0;
  if (offAxis > kGimbalLockTolerance)
    q3 = s.euler ? std::atan2(R(s.i, s.j), s.e * R(s.i, s.k))
                 : std::atan2(-s.e * R(s.i, s.j), R(s.i, s.i));
  const Mat33 N = R * axisMatrix(s.a3, q3).transpose();
  const double q1 = std::atan2(s.e * N(s.k, s.j), N(s.j, s.j));
  return Vec3(q1, q2, q3);
}

// The same with q1 = 0 at a singularity (used for space-fixed sequences, whose
// last angle is the first of the reversed body-fixed sequence). q1 comes from
// column a3; q3 from row j of R_i(q1)^T R = R_j(q2) R_a3(q3), which is row j of
// R_a3(q3).
Vec3 anglesZeroFirst(const Sequence& s, const Mat33& R) {
  double offAxis = 0;
  const double q2 = middleAngle(s, R, offAxis);
  double q1 = 0;
  if (offAxis > kGimbalLockTolerance)
    q1 = s.euler ? std::atan2(R(s.j, s.i), -s.e * R(s.k, s.i))
                 : std::atan2(-s.e * R(s.j, s.k), R(s.k, s.k));
  const Mat33 M = axisMatrix(s.i, q1).transpose() * R;
  const double q3 = s.euler ? std::atan2(-s.e * M(s.j, s.k), M(s.j, s.j))
                            : std::atan2(s.e * M(s.j, s.i), M(s.j, s.j));
  return Vec3(q1, q2, q3);
}

std::string formatVector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream out;
  out << "(";
  for (Eigen::Index n = 0; n < v.size(); ++n) out << (n ? ", " : "") << v(n);
  out << ")";
  return out.str();
}

}  // namespace

Rotation Rotation::fromMatrix(const Mat33& R) {
  if (!R.allFinite())
    throw std::invalid_argument(
        "Rotation::fromMatrix: matrix has non-finite entries; expected an orthonormal "
        "matrix; check how it was computed");
  const double error = maxDeviationFromIdentity(R);
  if (error > kOrthonormalityTolerance) {
    std::ostringstream out;
    out << "Rotation::fromMatrix: matrix is not orthonormal; ||R^T R - 1|| = " << error
        << ", expected < " << kOrthonormalityTolerance
        << "; use fromApproximateMatrix to orthonormalize";
    throw std::invalid_argument(out.str());
  }
  const double det = R.determinant();
  if (det < 0) {
    std::ostringstream out;
    out << "Rotation::fromMatrix: matrix is a reflection, not a rotation; det = " << det
        << ", expected +1; check the handedness of the axes";
    throw std::invalid_argument(out.str());
  }
  // An accepted matrix may be off by up to 1e-9; one polishing step brings it to
  // rounding level (it moves an already exact rotation by ~1e-16).
  return Rotation(polished(R), Trusted{});
}

Rotation Rotation::fromApproximateMatrix(const Mat33& R) {
  if (!R.allFinite())
    throw std::invalid_argument(
        "Rotation::fromApproximateMatrix: matrix has non-finite entries; expected a "
        "near-rotation; check how it was computed");
  const double det = R.determinant();
  if (!(det > 0)) {
    std::ostringstream out;
    out << "Rotation::fromApproximateMatrix: matrix is singular or a reflection; det = "
        << det << ", expected > 0; check the handedness of the axes";
    throw std::invalid_argument(out.str());
  }
  // Polar decomposition R = Q S via the SVD R = U Sigma V^T: Q = U V^T is the
  // orthonormal matrix nearest to R in the Frobenius norm. The sign correction
  // keeps det(Q) = +1 should rounding leave U V^T a reflection.
  const Eigen::JacobiSVD<Mat33> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat33 U = svd.matrixU();
  const Mat33& V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0) U.col(2) = -U.col(2);
  return Rotation(polished(U * V.transpose()), Trusted{});
}

Rotation Rotation::aboutAxis(Axis axis, double angle) {
  if (!isAxis(axis))
    throw std::invalid_argument(
        "Rotation::aboutAxis: invalid axis; expected Axis::X, Axis::Y or Axis::Z");
  return Rotation(axisMatrix(static_cast<int>(axis), angle), Trusted{});
}

Rotation Rotation::aboutDirection(const Vec3& direction, double angle) {
  const double length = direction.norm();
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("Rotation::aboutDirection: direction has zero or non-finite "
                                "length; got " + formatVector(direction) +
                                ", expected a nonzero finite vector; give the rotation axis");
  // Rodrigues: R = 1 + sin(a) [u]x + (1 - cos a) [u]x^2, with 1 - cos a written as
  // 2 sin^2(a/2) to avoid cancellation at small angles.
  const Vec3 u = direction / length;
  const double h = std::sin(0.5 * angle);
  const Mat33 ux = crossMatrix(u);
  return Rotation(Mat33::Identity() + std::sin(angle) * ux + (2 * h * h) * (ux * ux), Trusted{});
}

Rotation Rotation::bodyFixed(const std::array<Axis, 3>& axes, const Vec3& angles) {
  const Sequence s = resolveSequence("Rotation::bodyFixed", axes);
  return Rotation(axisMatrix(s.i, angles(0)) * axisMatrix(s.j, angles(1)) *
                      axisMatrix(s.a3, angles(2)),
                  Trusted{});
}

Rotation Rotation::spaceFixed(const std::array<Axis, 3>& axes, const Vec3& angles) {
  const Sequence s = resolveSequence("Rotation::spaceFixed", axes);
  return Rotation(axisMatrix(s.a3, angles(2)) * axisMatrix(s.j, angles(1)) *
                      axisMatrix(s.i, angles(0)),
                  Trusted{});
}

Rotation Rotation::fromQuaternion(const Quaternion& quaternion) {
  const double length = quaternion.norm();
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("Rotation::fromQuaternion: quaternion has zero or non-finite "
                                "length; got " + formatVector(quaternion) +
                                ", expected a nonzero [w x y z]; use [1 0 0 0] for the identity");
  const Quaternion q = quaternion / length;
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Mat33 m;
  m << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return Rotation(m, Trusted{});
}

Vec3 Rotation::toBodyFixed(const std::array<Axis, 3>& axes) const {
  return anglesZeroLast(resolveSequence("Rotation::toBodyFixed", axes), m_);
}

Vec3 Rotation::toSpaceFixed(const std::array<Axis, 3>& axes) const {
  // R = R_a3(q3) R_a2(q2) R_a1(q1) is the body-fixed sequence (a3, a2, a1) with
  // angles (q3, q2, q1); its first angle is our q3, zeroed at a singularity.
  resolveSequence("Rotation::toSpaceFixed", axes);  // reports the caller's order
  const Vec3 q = anglesZeroFirst(resolveSequence("Rotation::toSpaceFixed", reversed(axes)), m_);
  return Vec3(q(2), q(1), q(0));
}

Quaternion Rotation::toQuaternion() const {
  // Shepperd (1978): take the square root of the largest of 4w^2, 4x^2, 4y^2, 4z^2
  // (found from the trace and diagonal) and the rest from off-diagonal sums and
  // differences divided by it, so no division is by a small number.
  const Mat33& R = m_;
  const double trace = R.trace();
  int largest = 0;  // 0: w, 1 + n: component n of the vector part
  double best = trace;
  for (int n = 0; n < 3; ++n) {
    if (R(n, n) > best) {
      best = R(n, n);
      largest = n + 1;
    }
  }
  Quaternion q;
  if (largest == 0) {
    const double r = std::sqrt(1 + trace);
    q << 0.5 * r, (R(2, 1) - R(1, 2)) / (2 * r), (R(0, 2) - R(2, 0)) / (2 * r),
        (R(1, 0) - R(0, 1)) / (2 * r);
  } else {
    const int a = largest - 1, b = (a + 1) % 3, c = (a + 2) % 3;
    const double r = std::sqrt(1 + 2 * R(a, a) - trace);
    q(0) = (R(c, b) - R(b, c)) / (2 * r);
    q(1 + a) = 0.5 * r;
    q(1 + b) = (R(a, b) + R(b, a)) / (2 * r);
    q(1 + c) = (R(a, c) + R(c, a)) / (2 * r);
  }
  q.normalize();
  return q(0) < 0 ? Quaternion(-q) : q;
}

Vec4 Rotation::toAngleAxis() const {
  // From the quaternion [cos(a/2); sin(a/2) u] with w >= 0: atan2 is accurate at
  // every angle, and near pi the axis comes from Shepperd's well-conditioned branch.
  const Quaternion q = toQuaternion();
  const Vec3 v = q.tail<3>();
  const double s = v.norm();
  Vec4 result;
  if (s == 0)
    result << 0, 1, 0, 0;
  else
    result << 2 * std::atan2(s, q(0)), v / s;
  return result;
}

double Rotation::orthonormalityError() const { return maxDeviationFromIdentity(m_); }

}  // namespace sinew
