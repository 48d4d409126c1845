// Tests for engine/spatial/Inertia: rotational inertias, mass properties, spatial and
// articulated-body inertias. Reference values come from sums over point masses and
// from numerical integration over voxel grids, never from the formulas under test.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

#include "engine/spatial/Inertia.h"

using namespace sinew;

namespace {

struct Particle {
  double mass;
  Vec3 r;  // from the reference point O
};
using Particles = std::vector<Particle>;

double maxAbs(const Eigen::Ref<const Matrix>& m) { return m.cwiseAbs().maxCoeff(); }

double totalMass(const Particles& ps) {
  double m = 0;
  for (const Particle& p : ps) m += p.mass;
  return m;
}

Vec3 massCenter(const Particles& ps) {
  Vec3 sum = Vec3::Zero();
  for (const Particle& p : ps) sum += p.mass * p.r;
  return sum / totalMass(ps);
}

// sum m_i (|r_i - s|^2 1 - (r_i - s)(r_i - s)^T): the inertia about the point s.
Mat33 inertiaAbout(const Particles& ps, const Vec3& s) {
  Mat33 I = Mat33::Zero();
  for (const Particle& p : ps) {
    const Vec3 d = p.r - s;
    I += p.mass * (d.squaredNorm() * Mat33::Identity() - d * d.transpose());
  }
  return I;
}

Particles shifted(const Particles& ps, const Vec3& p_newOldO) {
  Particles out = ps;
  for (Particle& p : out) p.r += p_newOldO;
  return out;
}

// Six equal point masses with the given mass center and central inertia: the
// second-moment matrix S = tr(I)/2 1 - I has eigenvalues s_k >= 0 (the triangle
// inequality) along the principal axes q_k; masses m/6 at c +- a_k q_k with
// a_k = sqrt(3 s_k / m) reproduce it.
Particles particlesWith(const MassProperties& mp) {
  const Mat33& I = mp.I_Bc_B.matrix();
  const Eigen::SelfAdjointEigenSolver<Mat33> eig(0.5 * I.trace() * Mat33::Identity() - I);
  Particles ps;
  for (int k = 0; k < 3; ++k) {
    const double a = std::sqrt(3 * std::max(eig.eigenvalues()(k), 0.0) / mp.mass);
    for (double sign : {-1.0, 1.0})
      ps.push_back({mp.mass / 6, mp.p_BBc + sign * a * eig.eigenvectors().col(k)});
  }
  return ps;
}

SpatialInertia spatialInertiaAboutOrigin(const Particles& ps) {
  SpatialInertia M;
  M.mass = totalMass(ps);
  M.c = massCenter(ps);
  M.I_O = inertiaAbout(ps, Vec3::Zero());
  return M;
}

// Jain's phi(p) = [1 [p]x; 0 1] as an explicit 6x6 matrix.
SpatialMat phi(const Vec3& p) {
  SpatialMat m = SpatialMat::Identity();
  m.topRightCorner<3, 3>() = crossMatrix(p);
  return m;
}

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  // From the raw mt19937 stream (fully specified by the standard, unlike the
  // distributions), so the samples are the same with every standard library.
  double uniform(double lo, double hi) { return lo + (hi - lo) * std::ldexp(engine_(), -32); }
  // One draw per statement: the sequence must not depend on argument evaluation order.
  Vec3 vector(double size = 1) {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v(k) = uniform(-size, size);
    return v;
  }
  SpatialVec spatial() {
    const Vec3 w = vector();
    return spatialVec(w, vector());
  }
  Rotation rotation() {
    Vec3 angles = vector(kPi);
    angles(1) *= 0.5;  // q2 in [-pi/2, pi/2]
    return Rotation::bodyFixedXYZ(angles);
  }
  Particles particles(int count) {
    Particles ps;
    for (int n = 0; n < count; ++n) {
      const double mass = uniform(0.1, 3);
      ps.push_back({mass, vector(2)});
    }
    return ps;
  }
  // A body with general (rotated, offset) mass properties.
  MassProperties massProperties() {
    const double mass = uniform(1, 5);
    const Vec3 halfLengths = vector().cwiseAbs() + Vec3::Constant(0.1);
    const Rotation R_BS = rotation();  // the box's axes S in B
    const Vec3 p_BBc = vector();
    return MassProperties(mass, p_BBc, Inertia::solidBox(mass, halfLengths).reexpress(R_BS));
  }

 private:
  std::mt19937 engine_;
};

// Uniform-density inertia about the origin of a solid parametrized over the unit
// cube, u -> point r(u) with volume element J(u) du; `map` writes r and returns J.
// Midpoint rule on an n^3 grid (error ~1/n^2), then one Richardson step with the
// n/2 grid so the result is accurate to ~1/n^4.
using Parametrization = std::function<double(const Vec3& u, Vec3& r)>;

Mat33 midpointInertia(double mass, int n, const Parametrization& map) {
  Mat33 S = Mat33::Zero();  // sum J r r^T: second moments
  double volume = 0;
  Vec3 r;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const Vec3 u((a + 0.5) / n, (b + 0.5) / n, (c + 0.5) / n);
        const double J = map(u, r);
        S += J * r * r.transpose();
        volume += J;
      }
  S *= mass / volume;
  return S.trace() * Mat33::Identity() - S;
}

Mat33 integratedInertia(double mass, const Parametrization& map) {
  const int n = 40;
  return (4 * midpointInertia(mass, n, map) - midpointInertia(mass, n / 2, map)) / 3;
}

}  // namespace

TEST_CASE("Inertia: entries, products and point masses") {
  const Inertia I(2, 3, 4, 0.1, 0.2, 0.3);
  Mat33 expected;
  expected << 2, 0.1, 0.2, 0.1, 3, 0.3, 0.2, 0.3, 4;
  CHECK(maxAbs(I.matrix() - expected) == 0);
  CHECK((I.moments() - Vec3(2, 3, 4)).norm() == 0);
  CHECK((I.products() - Vec3(0.1, 0.2, 0.3)).norm() == 0);
  CHECK(maxAbs((I + Inertia(1, 1, 1)).matrix() - (expected + Mat33::Identity())) == 0);

  const Vec3 p(0.3, -1.2, 0.7);
  CHECK(maxAbs(Inertia::pointMass(2.5, p).matrix() - inertiaAbout({{2.5, p}}, Vec3::Zero())) <
        1e-15);
  // Textbook: a unit mass at (1, 0, 0) has Iyy = Izz = 1 and Ixx = 0.
  CHECK(maxAbs(Inertia::pointMass(1, Vec3(1, 0, 0)).matrix() -
               Vec3(0, 1, 1).asDiagonal().toDenseMatrix()) == 0);
}

TEST_CASE("Inertia: parallel-axis shifts match point-mass sums") {
  Random random(31);
  for (int n = 0; n < 100; ++n) {
    const Particles ps = random.particles(5);
    const double m = totalMass(ps);
    const Vec3 c = massCenter(ps);
    const Vec3 s = random.vector(3);
    const Mat33 I_c = inertiaAbout(ps, c);
    const Mat33 I_s = inertiaAbout(ps, s);

    const Inertia central = Inertia::fromMatrix(I_c);
    const Inertia aboutS = central.shiftFromMassCenter(s - c, m);
    CHECK(maxAbs(aboutS.matrix() - I_s) < 1e-12 * maxAbs(I_s));
    const Inertia back = Inertia::fromMatrix(I_s).shiftToMassCenter(s - c, m);
    CHECK(maxAbs(back.matrix() - I_c) < 1e-12 * maxAbs(I_s));

    const MassProperties mp(m, c, central);
    const Mat33 I_o = inertiaAbout(ps, Vec3::Zero());
    CHECK(maxAbs(mp.inertiaAboutOrigin().matrix() - I_o) < 1e-12 * maxAbs(I_o));
  }
}

TEST_CASE("Inertia: reexpress matches rotating the particles") {
  Random random(32);
  for (int n = 0; n < 100; ++n) {
    const Particles ps_B = random.particles(4);
    const Rotation R_AB = random.rotation();
    Particles ps_A = ps_B;
    for (Particle& p : ps_A) p.r = R_AB * p.r;
    const Inertia I_B = Inertia::fromMatrix(inertiaAbout(ps_B, Vec3::Zero()));
    const Mat33 I_A = inertiaAbout(ps_A, Vec3::Zero());
    CHECK(maxAbs(I_B.reexpress(R_AB).matrix() - I_A) < 1e-13 * maxAbs(I_A));
    CHECK(maxAbs(I_B.reexpress(R_AB).reexpress(R_AB.inverse()).matrix() - I_B.matrix()) <
          1e-13 * maxAbs(I_A));
  }
}

TEST_CASE("Inertia: non-physical inertias are rejected with a reason") {
  Mat33 unsymmetric;
  unsymmetric << 1, 0.1, 0, 0.2, 1, 0, 0, 0, 1;
  CHECK_THROWS_WITH_AS(Inertia::fromMatrix(unsymmetric, "body 'femur'"),
                       doctest::Contains("body 'femur': inertia matrix is not symmetric"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Inertia(1, 1, 1, 2, 0, 0),
                       doctest::Contains("Inertia: inertia is not positive semi-definite; "
                                         "smallest principal moment -1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Inertia(-1, 1, 1), doctest::Contains("not positive semi-definite"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Inertia(1, 1, 3),
                       doctest::Contains("Inertia: inertia violates the triangle inequality; "
                                         "principal moment 3 exceeds the sum of the other two 2"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(Inertia(1, std::nan(""), 1), doctest::Contains("non-finite entries"),
                       std::invalid_argument);
  // Shifting "to" the mass center from a point that is not where the mass is.
  CHECK_THROWS_WITH_AS(Inertia(1, 1, 1).shiftToMassCenter(Vec3(2, 0, 0), 1),
                       doctest::Contains("Inertia::shiftToMassCenter: inertia is not positive"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(MassProperties(-1, Vec3::Zero(), Inertia()),
                       doctest::Contains("MassProperties: mass must be finite and non-negative; "
                                         "got -1"),
                       std::invalid_argument);
  // Physical limits are accepted: a rod (triangle equality) and a point mass.
  CHECK_NOTHROW(Inertia(0, 1, 1));
  CHECK_NOTHROW(Inertia::fromMatrix(Inertia::pointMass(2, Vec3(1, 2, 3)).matrix()));
}

TEST_CASE("Inertia: solid shapes against textbook values and numerical integration") {
  // Textbook values.
  CHECK(maxAbs(Inertia::solidSphere(2, 0.5).matrix() - 0.2 * Mat33::Identity()) < 1e-15);
  CHECK(maxAbs(Inertia::solidBox(12, Vec3(1, 2, 3)).matrix() -
               Vec3(52, 40, 20).asDiagonal().toDenseMatrix()) < 1e-13);
  CHECK(maxAbs(Inertia::solidCylinderAlongY(6, 1, 2).matrix() -
               Vec3(9.5, 3, 9.5).asDiagonal().toDenseMatrix()) < 1e-14);
  CHECK(maxAbs(Inertia::thinRod(3, 2, Axis::Z).matrix() -
               Vec3(1, 1, 0).asDiagonal().toDenseMatrix()) < 1e-15);

  // Numerical integration: the box over a Cartesian voxel grid, the sphere in
  // spherical and the cylinder in cylindrical coordinates.
  const Vec3 h(0.3, 0.5, 0.8);
  const Mat33 box = integratedInertia(2.0, [&](const Vec3& u, Vec3& r) {
    r = h.cwiseProduct(2 * u - Vec3::Ones());
    return 1.0;
  });
  CHECK(maxAbs(Inertia::solidBox(2.0, h).matrix() - box) < 1e-5 * maxAbs(box));

  const double radius = 0.7;
  const Mat33 sphere = integratedInertia(3.0, [&](const Vec3& u, Vec3& r) {
    const double rho = radius * u(0), theta = kPi * u(1), azimuth = 2 * kPi * u(2);
    r = rho * Vec3(std::sin(theta) * std::cos(azimuth), std::sin(theta) * std::sin(azimuth),
                   std::cos(theta));
    return rho * rho * std::sin(theta);
  });
  CHECK(maxAbs(Inertia::solidSphere(3.0, radius).matrix() - sphere) < 1e-5 * maxAbs(sphere));

  const double halfHeight = 0.9;
  const Mat33 cylinder = integratedInertia(1.5, [&](const Vec3& u, Vec3& r) {
    const double rho = radius * u(0), theta = 2 * kPi * u(1);
    r = Vec3(rho * std::cos(theta), halfHeight * (2 * u(2) - 1), rho * std::sin(theta));
    return rho;
  });
  CHECK(maxAbs(Inertia::solidCylinderAlongY(1.5, radius, halfHeight).matrix() - cylinder) <
        1e-5 * maxAbs(cylinder));

  // A rod as many point masses along its axis.
  const double length = 1.7;
  for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
    Particles rod;
    const int count = 2000;
    for (int k = 0; k < count; ++k) {
      Vec3 r = Vec3::Zero();
      r(static_cast<int>(axis)) = -length / 2 + (k + 0.5) * length / count;
      rod.push_back({4.0 / count, r});
    }
    const Mat33 expected = inertiaAbout(rod, Vec3::Zero());
    CHECK(maxAbs(Inertia::thinRod(4.0, length, axis).matrix() - expected) < 1e-6);
  }
}

TEST_CASE("SpatialInertia: M * V is the momentum of the particles") {
  Random random(33);
  for (int n = 0; n < 100; ++n) {
    const MassProperties mp = random.massProperties();
    const Particles ps = particlesWith(mp);
    // The particles do reproduce the mass properties.
    REQUIRE(std::abs(totalMass(ps) - mp.mass) < 1e-14);
    REQUIRE((massCenter(ps) - mp.p_BBc).norm() < 1e-14);
    REQUIRE(maxAbs(inertiaAbout(ps, mp.p_BBc) - mp.I_Bc_B.matrix()) < 1e-13);

    SpatialInertia M;
    M.mass = mp.mass;
    M.c = mp.p_BBc;
    M.I_O = mp.inertiaAboutOrigin().matrix();

    const SpatialVec V = random.spatial();  // [w; v_O]
    const Vec3 w = angular(V), v = linear(V);
    Vec3 h = Vec3::Zero(), l = Vec3::Zero();
    double kinetic = 0;
    for (const Particle& p : ps) {
      const Vec3 vi = v + w.cross(p.r);
      l += p.mass * vi;
      h += p.r.cross(p.mass * vi);
      kinetic += 0.5 * p.mass * vi.squaredNorm();
    }
    const SpatialVec momentum = spatialVec(h, l);
    CHECK((M * V - momentum).norm() < 1e-12 * momentum.norm());
    CHECK((M.toMatrix() * V - momentum).norm() < 1e-12 * momentum.norm());
    CHECK(std::abs(0.5 * V.dot(M * V) - kinetic) < 1e-12 * kinetic);
    CHECK(maxAbs(M.toMatrix() - M.toMatrix().transpose()) < 1e-15);

    const ArticulatedInertia P = ArticulatedInertia::fromSpatialInertia(M);
    CHECK(maxAbs(P.toMatrix() - M.toMatrix()) < 1e-15);
    CHECK((P * V - momentum).norm() < 1e-12 * momentum.norm());
  }
}

TEST_CASE("ArticulatedInertia: shiftedToParent is phi P phi^T and moves the particles") {
  Random random(34);
  for (int n = 0; n < 100; ++n) {
    const Vec3 p_PoBo = random.vector(2);

    // A general symmetric P (not a rigid-body inertia: C is not m 1).
    Eigen::Matrix<double, 6, 6> G;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) G(r, c) = random.uniform(-1, 1);
    const SpatialMat Pm = G * G.transpose();
    ArticulatedInertia P;
    P.A = Pm.topLeftCorner<3, 3>();
    P.B = Pm.topRightCorner<3, 3>();
    P.C = Pm.bottomRightCorner<3, 3>();
    REQUIRE(maxAbs(P.toMatrix() - Pm) == 0);
    const SpatialMat expected = phi(p_PoBo) * Pm * phi(p_PoBo).transpose();
    CHECK(maxAbs(P.shiftedToParent(p_PoBo).toMatrix() - expected) < 1e-13 * maxAbs(expected));
    const SpatialVec V = random.spatial();
    CHECK((P * V - Pm * V).norm() < 1e-14 * (Pm * V).norm());

    // A rigid body: shifting its spatial inertia from Bo to Po gives the spatial
    // inertia of the same particles measured from Po.
    const Particles ps_Bo = particlesWith(random.massProperties());
    const Particles ps_Po = shifted(ps_Bo, p_PoBo);
    const SpatialMat M_Bo = spatialInertiaAboutOrigin(ps_Bo).toMatrix();
    const SpatialMat M_Po = spatialInertiaAboutOrigin(ps_Po).toMatrix();
    const ArticulatedInertia P_Bo =
        ArticulatedInertia::fromSpatialInertia(spatialInertiaAboutOrigin(ps_Bo));
    CHECK(maxAbs(P_Bo.shiftedToParent(p_PoBo).toMatrix() - M_Po) < 1e-12 * maxAbs(M_Po));
    // Same statement through the shift operators: h_Po = phi h_Bo, V_Bo = phi^T V_Po.
    const SpatialVec V_Po = random.spatial();
    const SpatialVec h_Po = shiftForce(SpatialVec(M_Bo * shiftVelocity(V_Po, p_PoBo)), p_PoBo);
    CHECK((M_Po * V_Po - h_Po).norm() < 1e-12 * h_Po.norm());
  }
}
