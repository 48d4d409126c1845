// Every mobilizer kind through the same kinematic checks (finite differences of
// X_FM, H_FM u and N u along an integrated path; q <-> u round trips; default pose;
// normalization), then each kind's known poses and FunctionBased's validation.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/math/Constant.h"
#include "engine/math/LinearFunction.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/SimmSpline.h"
#include "engine/math/Sine.h"
#include "engine/tree/Mobilizer.h"

namespace sinew {
namespace {

// ---------------------------------------------------------------------------------
// Test-local functions with hand-written partials.

/// f(x0, x1) = sin(x0) x1 + 0.3 x0^2 x1 + 0.2 x1^2: coupled, with a mixed partial.
class CoupledFunction final : public Function {
 public:
  int argumentSize() const override { return 2; }
  int maxDerivativeOrder() const override { return 2; }
  double calcValue(std::span<const double> x) const override {
    return std::sin(x[0]) * x[1] + 0.3 * x[0] * x[0] * x[1] + 0.2 * x[1] * x[1];
  }
  double calcDerivative(std::span<const int> c, std::span<const double> x) const override {
    if (c.size() == 1)
      return c[0] == 0 ? std::cos(x[0]) * x[1] + 0.6 * x[0] * x[1]
                       : std::sin(x[0]) + 0.3 * x[0] * x[0] + 0.4 * x[1];
    if (c.size() == 2) {
      if (c[0] == 0 && c[1] == 0) return -std::sin(x[0]) * x[1] + 0.6 * x[1];
      if (c[0] == 1 && c[1] == 1) return 0.4;
      return std::cos(x[0]) + 0.6 * x[0];
    }
    throw std::invalid_argument("CoupledFunction: order > 2");
  }
  std::unique_ptr<Function> clone() const override { return std::make_unique<CoupledFunction>(); }
};

/// A function with first derivatives only (for the validation error).
class FirstOrderOnly final : public ScalarFunction {
 public:
  int maxDerivativeOrder() const override { return 1; }
  double value(double x) const override { return x; }
  double derivative(int, double) const override { return 1; }
  std::unique_ptr<Function> clone() const override { return std::make_unique<FirstOrderOnly>(); }
};

/// f(x0, x1, x2) = x0 + x1 x2 (argument-count errors).
class ThreeArguments final : public Function {
 public:
  int argumentSize() const override { return 3; }
  int maxDerivativeOrder() const override { return kUnboundedDerivativeOrder; }
  double calcValue(std::span<const double> x) const override { return x[0] + x[1] * x[2]; }
  double calcDerivative(std::span<const int>, std::span<const double>) const override { return 0; }
  std::unique_ptr<Function> clone() const override { return std::make_unique<ThreeArguments>(); }
};

// ---------------------------------------------------------------------------------
// Helpers over any kind K.

std::string str(const Eigen::MatrixXd& m) {
  std::ostringstream out;
  out << m.transpose().format(Eigen::IOFormat(10, 0, ", ", "; ", "", "", "[", "]"));
  return out.str();
}

/// ||a - b||_inf <= tol (1 + ||b||_inf), with both printed on failure.
void checkClose(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol,
                const char* what) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  const double scale = 1 + (b.size() ? b.cwiseAbs().maxCoeff() : 0.0);
  const double err = (a.size() ? (a - b).cwiseAbs().maxCoeff() : 0.0);
  INFO(what, "\n  got      ", str(a), "\n  expected ", str(b), "\n  error ", err);
  CHECK(err <= tol * scale);
}

template <class K>
Eigen::MatrixXd hOf(const K& mob, const Vector& q) {
  JointMatrix<K::kNu> H;
  if constexpr (K::kNu == Eigen::Dynamic) H.resize(6, mob.nu());
  mob.calcH_FM(q.data(), H);
  return Eigen::MatrixXd(H);
}

template <class K>
Vector qDotOf(const K& mob, const Vector& q, const Vector& u) {
  Vector qdot(mob.nq());
  mob.calcQDot(q.data(), u.data(), qdot.data());
  return qdot;
}

template <class K>
Vector qDotDotOf(const K& mob, const Vector& q, const Vector& u, const Vector& udot) {
  Vector qdd(mob.nq());
  mob.calcQDotDot(q.data(), u.data(), udot.data(), qdd.data());
  return qdd;
}

template <class K>
Vector uFromQDotOf(const K& mob, const Vector& q, const Vector& qdot) {
  Vector u(mob.nu());
  mob.calcUFromQDot(q.data(), qdot.data(), u.data());
  return u;
}

template <class K>
SpatialVec hDotUOf(const K& mob, const Vector& q, const Vector& u) {
  return mob.calcHDotU_FM(q.data(), u.data());
}

/// q(t) from q(0) = q0 by RK4 of qdot = N(q) u(t), u(t) = u0 + udot t (t may be < 0).
template <class K>
Vector integrateQ(const K& mob, const Vector& q0, const Vector& u0, const Vector& udot, double t,
                  int steps = 4) {
  const double dt = t / steps;
  auto f = [&](double time, const Vector& q) {
    return qDotOf(mob, q, Vector(u0 + time * udot));
  };
  Vector q = q0;
  for (int s = 0; s < steps; ++s) {
    const double t0 = s * dt;
    const Vector k1 = f(t0, q);
    const Vector k2 = f(t0 + dt / 2, q + dt / 2 * k1);
    const Vector k3 = f(t0 + dt / 2, q + dt / 2 * k2);
    const Vector k4 = f(t0 + dt, q + dt * k3);
    q += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return q;
}

/// w from the skew-symmetric part of Rdot R^T.
Vec3 vee(const Mat33& W) {
  const Mat33 S = 0.5 * (W - W.transpose());
  return Vec3(S(2, 1), S(0, 2), S(1, 0));
}

Vector randomVector(std::mt19937& rng, int n, double range) {
  std::uniform_real_distribution<double> dist(-range, range);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = dist(rng);
  return v;
}

/// A kind with nq = nu + 1 keeps a quaternion in q[0..3].
template <class K>
constexpr bool kHasQuaternion = (K::kNq != Eigen::Dynamic && K::kNq == K::kNu + 1);

struct CheckOptions {
  int trials = 6;
  double qRange = 1.2;  ///< |q_i| <= this (Euler kinds stay clear of q1 = +-pi/2)
  Vec3 defaultP = Vec3::Zero();  ///< p_FM at setDefaultQ (Ellipsoid: (0, 0, c))
  /// R_FM = 1 and p_FM = defaultP at setDefaultQ (not so for a FunctionBased whose
  /// functions are non-zero at q = 0).
  bool checkDefaultPose = true;
};

/// The checks every kind must pass (the brief's items 1-5).
template <class K>
void checkKinematics(const K& mob, std::mt19937& rng, const CheckOptions& options = {}) {
  INFO("kind ", mob.kindName());
  const int nq = mob.nq(), nu = mob.nu();
  if constexpr (K::kNq != Eigen::Dynamic) CHECK(nq == K::kNq);
  if constexpr (K::kNu != Eigen::Dynamic) CHECK(nu == K::kNu);
  CHECK(nu <= nq);
  CHECK(nu <= kMaxMobilities);
  const double h = 3e-5;     // time step of the central differences (error ~ h^2)
  const double tol = 1e-7;   // relative to 1 + |expected|; all pass at 1e-8

  for (int trial = 0; trial < options.trials; ++trial) {
    Vector q = randomVector(rng, nq, options.qRange);
    mob.normalizeQ(q.data());
    const Vector u = randomVector(rng, nu, 1.0);
    const Vector udot = randomVector(rng, nu, 1.0);
    INFO("trial ", trial, "\n  q    ", str(q), "\n  u    ", str(u), "\n  udot ", str(udot));

    // 5. X_FM is a proper rotation.
    const Transform X0 = mob.calcX_FM(q.data());
    CHECK(X0.R().orthonormalityError() < 1e-12);
    CHECK(X0.R().matrix().determinant() == doctest::Approx(1.0).epsilon(1e-12));

    // The path q(t), u(t) around t = 0.
    const Vector qPlus = integrateQ(mob, q, u, udot, h);
    const Vector qMinus = integrateQ(mob, q, u, udot, -h);
    const Vector uPlus = u + h * udot, uMinus = u - h * udot;

    // 1. V_FM = H u equals the rate of X_FM(q(t)).
    const Eigen::MatrixXd H0 = hOf(mob, q);
    REQUIRE(H0.rows() == 6);
    REQUIRE(H0.cols() == nu);
    const SpatialVec V0 = H0 * u;
    const Transform Xp = mob.calcX_FM(qPlus.data()), Xm = mob.calcX_FM(qMinus.data());
    const Mat33 Rdot = (Xp.R().matrix() - Xm.R().matrix()) / (2 * h);
    const SpatialVec Vfd = spatialVec(vee(Rdot * X0.R().matrix().transpose()),
                                      (Xp.p() - Xm.p()) / (2 * h));
    checkClose(V0, Vfd, tol, "V_FM = H_FM u vs d/dt X_FM(q(t))");

    // 2. A_FM = H udot + HDotU equals the rate of H(q(t)) u(t).
    const SpatialVec Vp = hOf(mob, qPlus) * uPlus, Vm = hOf(mob, qMinus) * uMinus;
    const SpatialVec A = H0 * udot + hDotUOf(mob, q, u);
    checkClose(A, (Vp - Vm) / (2 * h), tol, "H_FM udot + HDotU vs d/dt [H_FM(q(t)) u(t)]");

    // 3. qdotdot equals the rate of N(q(t)) u(t).
    const Vector qdd = qDotDotOf(mob, q, u, udot);
    const Vector qddFd = (qDotOf(mob, qPlus, uPlus) - qDotOf(mob, qMinus, uMinus)) / (2 * h);
    checkClose(qdd, qddFd, tol, "calcQDotDot vs d/dt [N(q(t)) u(t)]");

    // 4. calcUFromQDot inverts calcQDot.
    const Vector qdot = qDotOf(mob, q, u);
    checkClose(uFromQDotOf(mob, q, qdot), u, 1e-12, "calcUFromQDot(calcQDot(u))");
    if constexpr (kHasQuaternion<K>) {
      // qdot of a unit quaternion is tangent; a radial part is discarded.
      const Vec4 quat = q.head<4>(), quatDot = qdot.head<4>();
      CHECK(std::abs(quat.dot(quatDot)) < 1e-14);
      Vector radial = qdot;
      radial.head<4>() += 0.7 * quat;
      checkClose(uFromQDotOf(mob, q, radial), u, 1e-12, "calcUFromQDot drops the radial part");
    } else {
      checkClose(qDotOf(mob, q, uFromQDotOf(mob, q, qdot)), qdot, 1e-12,
                 "calcQDot(calcUFromQDot(qdot))");
    }

    // 4. normalizeQ: true and a unit quaternion for quaternion kinds, else q untouched.
    Vector scaled = q;
    if constexpr (kHasQuaternion<K>) scaled.head<4>() *= 2.5;
    const Vector before = scaled;
    const bool normalized = mob.normalizeQ(scaled.data());
    CHECK(normalized == kHasQuaternion<K>);
    if constexpr (kHasQuaternion<K>) {
      CHECK(scaled.head<4>().norm() == doctest::Approx(1.0).epsilon(1e-15));
      checkClose(scaled.head<4>(), before.head<4>() / 2.5, 1e-15, "normalizeQ rescales");
      checkClose(scaled.tail(nq - 4), before.tail(nq - 4), 0, "normalizeQ keeps the rest");
    } else {
      checkClose(scaled, before, 0, "normalizeQ leaves q unchanged");
    }
  }

  // 4. setDefaultQ gives the identity rotation (and p = defaultP, zero for all but
  // the Ellipsoid).
  Vector q0 = Vector::Constant(nq, 0.37);
  mob.setDefaultQ(q0.data());
  if (!options.checkDefaultPose) return;
  const Transform X = mob.calcX_FM(q0.data());
  checkClose(X.R().matrix(), Mat33::Identity(), 1e-15, "setDefaultQ: R_FM = 1");
  checkClose(X.p(), options.defaultP, 1e-15, "setDefaultQ: p_FM");
  if constexpr (kHasQuaternion<K>) checkClose(q0.head<4>(), Vec4(1, 0, 0, 0), 0, "identity quaternion");
}

Mat33 rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat33 ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat33 rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

std::shared_ptr<const Function> linearFn(double slope = 1, double intercept = 0) {
  return std::make_shared<LinearFunction>(slope, intercept);
}

/// Rotations about X, Y, Z by q0, q1, q2 with slope-1 linear functions: a Gimbal.
FunctionBasedMobilizer gimbalAsFunctionBased() {
  auto axes = FunctionBasedMobilizer::unitAxes();
  for (int i = 0; i < 3; ++i) {
    axes[i].function = linearFn();
    axes[i].coordinates = {i};
  }
  return FunctionBasedMobilizer(3, axes);
}

/// A knee-like CustomJoint: one coordinate driving a rotation and two spline translations.
FunctionBasedMobilizer kneeLike() {
  auto axes = FunctionBasedMobilizer::unitAxes();
  axes[0].function = linearFn();
  axes[0].coordinates = {0};
  axes[0].axis = Vec3(0, 0, 1);
  axes[3].function = std::make_shared<SimmSpline>(
      std::vector<double>{-2.0, -1.2, -0.5, 0.0, 0.4, 1.0, 2.1},
      std::vector<double>{-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031});
  axes[3].coordinates = {0};
  axes[4].function = std::make_shared<SimmSpline>(
      std::vector<double>{-2.0, -1.0, 0.0, 1.0, 2.1},
      std::vector<double>{-0.4226, -0.4082, -0.3960, -0.3940, -0.3999});
  axes[4].coordinates = {0};
  return FunctionBasedMobilizer(1, axes);
}

/// Three coordinates, skewed non-unit axes, coupled and nonlinear functions, a
/// coordinate used by several axes and twice by one function, an empty axis.
FunctionBasedMobilizer coupled() {
  std::array<FunctionBasedAxis, 6> axes;
  axes[0] = {std::make_shared<CoupledFunction>(), {0, 2}, Vec3(0.3, -1.0, 2.0)};
  axes[1] = {std::make_shared<Sine>(0.8, 1.3, 0.2, 0.1), {1}, Vec3(1.0, 0.5, 0.0)};
  axes[2] = {std::make_shared<PolynomialFunction>(std::vector<double>{0.2, -0.5, 1.1, 0.3}),
             {2}, Vec3(-0.2, 0.1, 3.0)};
  axes[3] = {std::make_shared<CoupledFunction>(), {1, 1}, Vec3(2.0, 0.0, 0.0)};
  axes[4] = {nullptr, {}, Vec3(0, 1, 0)};
  axes[5] = {std::make_shared<CoupledFunction>(), {2, 0}, Vec3(0.4, 0.4, 1.0)};
  return FunctionBasedMobilizer(3, axes);
}

/// Six coordinates, one per axis, rotation axes not orthogonal: a general CustomJoint.
FunctionBasedMobilizer sixCoordinates() {
  std::array<FunctionBasedAxis, 6> axes;
  const std::array<Vec3, 6> directions = {Vec3(0, 0, 1), Vec3(1, 0.2, 0), Vec3(0.1, 1, 0.3),
                                          Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.3, 0.3, 1)};
  for (int i = 0; i < 6; ++i) {
    axes[i].function = (i % 2 == 0) ? linearFn(1.0 - 0.1 * i, 0.05 * i)
                                    : std::shared_ptr<const Function>(
                                          std::make_shared<Sine>(0.7, 1.1, 0.1 * i));
    axes[i].coordinates = {i};
    axes[i].axis = directions[i];
  }
  return FunctionBasedMobilizer(6, axes);
}

// ---------------------------------------------------------------------------------

TEST_CASE("Mobilizers: every kind passes the finite-difference and round-trip checks") {
  std::mt19937 rng(20240611);
  checkKinematics(WeldMobilizer{}, rng);
  checkKinematics(PinMobilizer{}, rng);
  checkKinematics(SliderMobilizer{}, rng);
  ScrewMobilizer screw;
  screw.pitch = 0.035;
  checkKinematics(screw, rng);
  checkKinematics(UniversalMobilizer{}, rng);
  checkKinematics(PlanarMobilizer{}, rng);
  checkKinematics(TranslationMobilizer{}, rng);
  checkKinematics(GimbalMobilizer{}, rng);
  checkKinematics(BallMobilizer{}, rng);
  checkKinematics(BallEulerMobilizer{}, rng);
  checkKinematics(FreeMobilizer{}, rng);
  checkKinematics(FreeEulerMobilizer{}, rng);
  const Vec3 radii(0.12, 0.2, 0.07);
  CheckOptions ellipsoid;
  ellipsoid.defaultP = Vec3(0, 0, radii.z());
  checkKinematics(EllipsoidMobilizer(radii), rng, ellipsoid);
  checkKinematics(EllipsoidMobilizer(radii, EllipsoidPlacement::kTrueNormal), rng, ellipsoid);
  checkKinematics(gimbalAsFunctionBased(), rng);
  // The knee's spline translations are (0.0041, -0.3960) at q = 0, its knot values.
  checkKinematics(kneeLike(), rng, {6, 1.9, Vec3(0.0041, -0.3960, 0)});
  checkKinematics(coupled(), rng, {6, 1.2, Vec3::Zero(), false});
  checkKinematics(sixCoordinates(), rng, {6, 1.2, Vec3::Zero(), false});
}

TEST_CASE("Mobilizers: the variant lists every kind with its sizes and name") {
  const std::vector<Mobilizer> kinds = {
      WeldMobilizer{},        PinMobilizer{},        SliderMobilizer{},  ScrewMobilizer{},
      UniversalMobilizer{},   PlanarMobilizer{},     TranslationMobilizer{}, GimbalMobilizer{},
      BallMobilizer{},        BallEulerMobilizer{},  FreeMobilizer{},    FreeEulerMobilizer{},
      EllipsoidMobilizer{},   kneeLike()};
  const std::vector<std::array<int, 2>> sizes = {{0, 0}, {1, 1}, {1, 1}, {1, 1}, {2, 2},
                                                 {3, 3}, {3, 3}, {3, 3}, {4, 3}, {3, 3},
                                                 {7, 6}, {6, 6}, {3, 3}, {1, 1}};
  const std::vector<std::string> names = {
      "Weld", "Pin",  "Slider",    "Screw",     "Universal", "Planar", "Translation",
      "Gimbal", "Ball", "BallEuler", "Free", "FreeEuler", "Ellipsoid", "FunctionBased"};
  REQUIRE(kinds.size() == std::variant_size_v<Mobilizer>);
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    CHECK(kinds[k].index() == k);
    CHECK(mobilizerNq(kinds[k]) == sizes[k][0]);
    CHECK(mobilizerNu(kinds[k]) == sizes[k][1]);
    CHECK(std::string(mobilizerKindName(kinds[k])) == names[k]);
  }
}

TEST_CASE("Mobilizers: single-axis kinds move as documented") {
  const double angle = 0.5 * kPi;
  SUBCASE("Pin at pi/2 maps Fx to Fy") {
    const Transform X = PinMobilizer{}.calcX_FM(&angle);
    checkClose(X.R() * Vec3::UnitX(), Vec3::UnitY(), 1e-15, "R_FM x");
    checkClose(X.R() * Vec3::UnitZ(), Vec3::UnitZ(), 1e-15, "R_FM z");
    checkClose(X.p(), Vec3::Zero(), 0, "p_FM");
  }
  SUBCASE("Slider moves along Fx") {
    const double x = -0.3;
    const Transform X = SliderMobilizer{}.calcX_FM(&x);
    checkClose(X.p(), Vec3(-0.3, 0, 0), 0, "p_FM");
    checkClose(X.R().matrix(), Mat33::Identity(), 0, "R_FM");
  }
  SUBCASE("Screw advances pitch per radian along Fz while turning about it") {
    ScrewMobilizer screw;
    screw.pitch = 0.01;
    const Transform X = screw.calcX_FM(&angle);
    checkClose(X.R() * Vec3::UnitX(), Vec3::UnitY(), 1e-15, "R_FM x");
    checkClose(X.p(), Vec3(0, 0, 0.01 * angle), 1e-16, "p_FM");
  }
  SUBCASE("Translation puts Mo at q") {
    const double q[3] = {0.1, -0.2, 0.3};
    checkClose(TranslationMobilizer{}.calcX_FM(q).p(), Vec3(0.1, -0.2, 0.3), 0, "p_FM");
  }
  SUBCASE("Planar turns about Fz and translates in F, unrotated") {
    const double q[3] = {angle, 0.4, -0.7};
    const Transform X = PlanarMobilizer{}.calcX_FM(q);
    checkClose(X.R() * Vec3::UnitX(), Vec3::UnitY(), 1e-15, "R_FM x");
    checkClose(X.p(), Vec3(0.4, -0.7, 0), 0, "p_FM");
  }
  SUBCASE("Universal is Rx then Ry about the new y") {
    const double q[2] = {0.7, -0.4};
    checkClose(UniversalMobilizer{}.calcX_FM(q).R().matrix(), rx(0.7) * ry(-0.4), 1e-15, "R_FM");
    // The second axis is the once-turned y.
    checkClose(hOf(UniversalMobilizer{}, Vector(Eigen::Vector2d(0.7, -0.4))).col(1).head<3>(),
               rx(0.7) * Vec3::UnitY(), 1e-15, "H column 2");
  }
}

TEST_CASE("Mobilizers: Euler-angle kinds use body-fixed X-Y-Z") {
  const Vec3 q(0.4, -0.9, 1.3);
  const Mat33 expected = rx(q(0)) * ry(q(1)) * rz(q(2));
  const Mat33 R = Rotation::bodyFixedXYZ(q).matrix();
  checkClose(R, expected, 1e-15, "Rotation::bodyFixedXYZ");
  checkClose(GimbalMobilizer{}.calcX_FM(q.data()).R().matrix(), R, 1e-15, "Gimbal");
  checkClose(BallEulerMobilizer{}.calcX_FM(q.data()).R().matrix(), R, 1e-15, "BallEuler");
  const Vector q6 = (Vector(6) << q, 0.5, -0.25, 2.0).finished();
  const Transform Xfree = FreeEulerMobilizer{}.calcX_FM(q6.data());
  checkClose(Xfree.R().matrix(), R, 1e-15, "FreeEuler R_FM");
  checkClose(Xfree.p(), Vec3(0.5, -0.25, 2.0), 0, "FreeEuler p_FM");

  // BallEuler's u is Gimbal's H u: w_FM = W(q) qdot, the Gimbal's angular rows.
  const Vec3 qdot(0.3, -1.1, 0.6);
  const Eigen::MatrixXd Hg = hOf(GimbalMobilizer{}, Vector(q));
  checkClose(uFromQDotOf(BallEulerMobilizer{}, Vector(q), Vector(qdot)), Hg.topRows<3>() * qdot,
             1e-14, "BallEuler u = w_FM in F = Gimbal's H u");
  checkClose(uFromQDotOf(FreeEulerMobilizer{}, q6, (Vector(6) << qdot, 1, 2, 3).finished()),
             (Vector(6) << Hg.topRows<3>() * qdot, 1, 2, 3).finished(), 1e-14,
             "FreeEuler u = [w_FM; v] in F");
  // N grows without bound towards gimbal lock (q1 -> pi/2).
  const double nearLock[3] = {0.2, 0.5 * kPi - 1e-6, 0.1};
  const double w[3] = {0, 0, 1};  // about Fz, which the first two axes cannot give
  double rates[3];
  BallEulerMobilizer{}.calcQDot(nearLock, w, rates);
  CHECK(std::abs(rates[0]) > 1e5);
  CHECK(std::abs(rates[2]) > 1e5);
}

TEST_CASE("Mobilizers: quaternion kinds use Rotation::fromQuaternion, w in F") {
  Vec4 quat(0.3, -0.5, 0.7, 0.2);
  quat.normalize();
  const Mat33 expected = Eigen::Quaterniond(quat(0), quat(1), quat(2), quat(3)).toRotationMatrix();
  checkClose(Rotation::fromQuaternion(quat).matrix(), expected, 1e-15, "fromQuaternion");
  checkClose(BallMobilizer{}.calcX_FM(quat.data()).R().matrix(), expected, 1e-15, "Ball");
  const Vector q7 = (Vector(7) << quat, 1.5, -0.5, 0.25).finished();
  const Transform X = FreeMobilizer{}.calcX_FM(q7.data());
  checkClose(X.R().matrix(), expected, 1e-15, "Free R_FM");
  checkClose(X.p(), Vec3(1.5, -0.5, 0.25), 0, "Free p_FM");

  // A non-unit quaternion gives the same rotation.
  const Vec4 big = 3.0 * quat;
  checkClose(BallMobilizer{}.calcX_FM(big.data()).R().matrix(), expected, 1e-15, "Ball, |q| = 3");

  // u is w_FM expressed in F: a rotation about Fz at the current pose changes the
  // quaternion by qdot = 1/2 [0; w] (x) q.
  const double w[3] = {0, 0, 2.0};
  Vec4 qdot;
  BallMobilizer{}.calcQDot(quat.data(), w, qdot.data());
  const Eigen::Quaterniond product =
      Eigen::Quaterniond(0, 0, 0, 2.0) * Eigen::Quaterniond(quat(0), quat(1), quat(2), quat(3));
  checkClose(qdot, 0.5 * Vec4(product.w(), product.x(), product.y(), product.z()), 1e-15,
             "qdot = 1/2 w (x) q");
}

TEST_CASE("Mobilizers: Ellipsoid keeps Mo on the surface") {
  const Vec3 radii(0.12, 0.2, 0.07);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    const Vector q = randomVector(rng, 3, 1.3);
    INFO("q ", str(q));
    // Scaled normal (Simbody): p = diag(a, b, c) z_M, on the surface.
    const Transform Xs = EllipsoidMobilizer(radii).calcX_FM(q.data());
    checkClose(Xs.p(), radii.cwiseProduct(Xs.R().z()), 1e-16, "scaled: p_FM = diag(r) z_M");
    CHECK(Xs.p().cwiseQuotient(radii).squaredNorm() == doctest::Approx(1.0).epsilon(1e-14));
    // True normal: on the surface, with outward normal z_M there.
    const Transform Xt =
        EllipsoidMobilizer(radii, EllipsoidPlacement::kTrueNormal).calcX_FM(q.data());
    CHECK(Xt.p().cwiseQuotient(radii).squaredNorm() == doctest::Approx(1.0).epsilon(1e-14));
    const Vec3 gradient = Xt.p().cwiseQuotient(radii.cwiseAbs2()).normalized();
    checkClose(gradient, Xt.R().z(), 1e-14, "true: surface normal at Mo = z_M");
    checkClose(Xt.R().matrix(), Xs.R().matrix(), 0, "same R_FM");
  }
  SUBCASE("both agree on a sphere and Mo's velocity is tangent") {
    const Vec3 sphere = Vec3::Constant(0.3);
    const Vector q = (Vector(3) << 0.3, -0.8, 0.5).finished();
    const Vector u = (Vector(3) << 0.6, -0.2, 1.1).finished();
    const EllipsoidMobilizer scaled(sphere), trueNormal(sphere, EllipsoidPlacement::kTrueNormal);
    checkClose(scaled.calcX_FM(q.data()).p(), trueNormal.calcX_FM(q.data()).p(), 1e-15, "p");
    checkClose(hOf(scaled, q), hOf(trueNormal, q), 1e-15, "H");
    checkClose(hDotUOf(scaled, q, u), hDotUOf(trueNormal, q, u), 1e-14, "HDotU");
    const EllipsoidMobilizer ellipsoid(radii, EllipsoidPlacement::kTrueNormal);
    const SpatialVec V = hOf(ellipsoid, q) * u;
    CHECK(std::abs(linear(V).dot(ellipsoid.calcX_FM(q.data()).R().z())) < 1e-15);
  }
  SUBCASE("radii are validated") {
    CHECK_THROWS_WITH_AS(EllipsoidMobilizer(Vec3(0.1, 0, 0.2)),
                         "EllipsoidMobilizer: radii must be positive and finite; got (0.1, 0, "
                         "0.2); give the three semi-axis lengths along Fx, Fy, Fz",
                         std::invalid_argument);
  }
}

TEST_CASE("Mobilizers: FunctionBased reproduces Gimbal and follows its functions") {
  SUBCASE("slope-1 rotations about X, Y, Z are a Gimbal") {
    const FunctionBasedMobilizer fb = gimbalAsFunctionBased();
    const GimbalMobilizer gimbal;
    std::mt19937 rng(11);
    for (int trial = 0; trial < 5; ++trial) {
      const Vector q = randomVector(rng, 3, 1.4), u = randomVector(rng, 3, 1.0);
      INFO("q ", str(q));
      checkClose(fb.calcX_FM(q.data()).R().matrix(), gimbal.calcX_FM(q.data()).R().matrix(),
                 1e-15, "R_FM");
      checkClose(fb.calcX_FM(q.data()).p(), Vec3::Zero(), 0, "p_FM");
      checkClose(hOf(fb, q), hOf(gimbal, q), 1e-15, "H_FM");
      checkClose(hDotUOf(fb, q, u), hDotUOf(gimbal, q, u), 1e-15, "HDotU");
    }
  }
  SUBCASE("a spline translation moves Mo as the spline says") {
    const std::vector<double> x = {-1.0, -0.3, 0.0, 0.5, 1.2};
    const std::vector<double> y = {0.02, -0.01, 0.0, 0.03, 0.01};
    auto axes = FunctionBasedMobilizer::unitAxes();
    axes[5].function = std::make_shared<SimmSpline>(x, y);
    axes[5].coordinates = {0};
    axes[5].axis = Vec3(0, 3, 4);  // normalized to (0, 0.6, 0.8)
    const FunctionBasedMobilizer fb(1, axes);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const Transform X = fb.calcX_FM(&x[k]);
      checkClose(X.p(), y[k] * Vec3(0, 0.6, 0.8), 1e-15, "p_FM at a knot");
      checkClose(X.R().matrix(), Mat33::Identity(), 0, "R_FM");
    }
    const SimmSpline spline(x, y);
    const double q = 0.2, u = 1.5;
    checkClose(hOf(fb, Vector::Constant(1, q)).col(0),
               spatialVec(Vec3::Zero(), spline.derivative(1, q) * Vec3(0, 0.6, 0.8)), 1e-15,
               "H = [0; f'(q) b]");
    checkClose(fb.calcHDotU_FM(&q, &u),
               spatialVec(Vec3::Zero(), spline.derivative(2, q) * u * u * Vec3(0, 0.6, 0.8)),
               1e-15, "HDotU = [0; f''(q) u^2 b]");
    checkClose(fb.axisDirection(5), Vec3(0, 0.6, 0.8), 1e-16, "normalized axis");
  }
  SUBCASE("copies share the functions and agree") {
    const FunctionBasedMobilizer original = coupled();
    const FunctionBasedMobilizer copy = original;
    const Mobilizer inVariant = copy;
    const Vector q = (Vector(3) << 0.3, -0.2, 0.9).finished();
    const Vector u = (Vector(3) << 0.5, 0.1, -0.7).finished();
    checkClose(hOf(copy, q), hOf(original, q), 0, "H");
    checkClose(hDotUOf(copy, q, u), hDotUOf(original, q, u), 0, "HDotU");
    const auto& fromVariant = std::get<FunctionBasedMobilizer>(inVariant);
    checkClose(fromVariant.calcX_FM(q.data()).p(), original.calcX_FM(q.data()).p(), 0, "p");
  }
  SUBCASE("the default q of a function-based mobilizer is zeros") {
    const FunctionBasedMobilizer fb = coupled();
    Vector q = Vector::Constant(3, 9.0);
    fb.setDefaultQ(q.data());
    checkClose(q, Vector::Zero(3), 0, "q");
  }
}

TEST_CASE("Mobilizers: FunctionBased validation names the axis and the fix") {
  auto axes = FunctionBasedMobilizer::unitAxes();
  SUBCASE("coordinate count") {
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(0, axes),
                         "FunctionBasedMobilizer: number of coordinates must be 1 to 6; got 0; "
                         "give between 1 and 6 coordinates (use a Weld for none)",
                         std::invalid_argument);
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(7, axes),
                         "FunctionBasedMobilizer: number of coordinates must be 1 to 6; got 7; "
                         "give between 1 and 6 coordinates (use a Weld for none)",
                         std::invalid_argument);
  }
  SUBCASE("argument count") {
    axes[1].function = std::make_shared<CoupledFunction>();
    axes[1].coordinates = {0};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(2, axes),
                         "FunctionBasedMobilizer: rotation2 function takes 2 arguments; got 1 "
                         "coordinate index; give one coordinate per argument",
                         std::invalid_argument);
    axes[1].function = linearFn();
    axes[1].coordinates = {0, 1};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(2, axes),
                         "FunctionBasedMobilizer: rotation2 function takes 1 argument; got 2 "
                         "coordinate indices; give one coordinate per argument",
                         std::invalid_argument);
    axes[1] = FunctionBasedAxis{};
    axes[4].function = std::make_shared<ThreeArguments>();
    axes[4].coordinates = {};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(2, axes),
                         "FunctionBasedMobilizer: translation2 function takes 3 arguments; got 0 "
                         "coordinate indices; give one coordinate per argument",
                         std::invalid_argument);
  }
  SUBCASE("index range") {
    axes[3].function = linearFn();
    axes[3].coordinates = {2};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(2, axes),
                         "FunctionBasedMobilizer: translation1 coordinate index 2 (argument 0) is "
                         "out of range; expected 0 to 1 (the mobilizer has 2 coordinates); use "
                         "indices within this mobilizer",
                         std::invalid_argument);
    axes[3].coordinates = {-1};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(1, axes),
                         "FunctionBasedMobilizer: translation1 coordinate index -1 (argument 0) is "
                         "out of range; expected 0 to 0 (the mobilizer has 1 coordinate); use "
                         "indices within this mobilizer",
                         std::invalid_argument);
  }
  SUBCASE("zero axis") {
    axes[2].axis = Vec3::Zero();
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(1, axes),
                         "FunctionBasedMobilizer: rotation3 axis must be a non-zero finite "
                         "direction; got (0, 0, 0); give the direction in F",
                         std::invalid_argument);
  }
  SUBCASE("coordinates without a function") {
    axes[5].coordinates = {0};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(1, axes),
                         "FunctionBasedMobilizer: translation3 has no function but 1 coordinate "
                         "index; give a function of those coordinates, or no coordinates for a "
                         "zero displacement",
                         std::invalid_argument);
  }
  SUBCASE("second derivatives required") {
    axes[0].function = std::make_shared<FirstOrderOnly>();
    axes[0].coordinates = {0};
    CHECK_THROWS_WITH_AS(FunctionBasedMobilizer(1, axes),
                         "FunctionBasedMobilizer: rotation1 function has derivatives up to order "
                         "1; expected at least 2 (H and its rate need first and second "
                         "partials); use a smoother function",
                         std::invalid_argument);
  }
  SUBCASE("a constant axis without arguments is accepted") {
    axes[3].function = std::make_shared<Constant>(0.25, 0);
    axes[0].function = linearFn();
    axes[0].coordinates = {0};
    const FunctionBasedMobilizer fb(1, axes);
    const double q = 0.3;
    checkClose(fb.calcX_FM(&q).p(), Vec3(0.25, 0, 0), 0, "constant translation");
  }
}

}  // namespace
}  // namespace sinew
