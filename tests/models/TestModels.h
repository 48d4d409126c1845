#pragma once
// Engine-agnostic descriptions of the test and benchmark models, shared by
// tests/, tests/oracle (which builds the same specs in Simbody) and bench/.
#include <random>
#include <string>
#include <vector>

#include "engine/forces/Gravity.h"
#include "engine/system/System.h"

namespace sinew::testing {

inline constexpr double kStandardGravity = 9.80665;

struct BodySpec {
  std::string name;
  int parent = 0;  ///< 0 = ground; otherwise a 1-based index into ModelSpec::bodies
  Mobilizer mobilizer;
  Transform X_PF;
  Transform X_BM;
  MassProperties massProperties;
};

struct ModelSpec {
  std::string name;
  std::vector<BodySpec> bodies;
  Vec3 gravity = Vec3(0, -kStandardGravity, 0);
};

/// Builds the spec as a Sinew System (bodies in spec order, gravity added),
/// its tree running the given kernel set.
inline std::unique_ptr<System> buildSystem(const ModelSpec& spec,
                                           KernelSet kernels = bestKernelSet()) {
  auto system = std::make_unique<System>();
  MultibodyTree& tree = system->updTree();
  tree.setKernelSet(kernels);
  for (const BodySpec& b : spec.bodies)
    tree.addBody(b.name, BodyIndex(b.parent), b.X_PF, b.mobilizer, b.X_BM, b.massProperties);
  if (spec.gravity.norm() > 0) system->addForce<Gravity>(spec.gravity);
  system->buildSystem();
  return system;
}

/// A uniform thin rod of length 1 m and mass 1 kg hanging along -y from Bo.
inline MassProperties unitRod() {
  return MassProperties(1.0, Vec3(0, -0.5, 0), Inertia(1.0 / 12, 1e-6, 1.0 / 12));
}

/// N pin-jointed rods (Pin about Z), each jointed at the previous rod's end.
inline ModelSpec rodChain(int n) {
  ModelSpec spec;
  spec.name = "chain" + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    BodySpec b;
    b.name = "rod" + std::to_string(i + 1);
    b.parent = i;
    b.mobilizer = PinMobilizer{};
    b.X_PF = i == 0 ? Transform() : Transform(Vec3(0, -1, 0));
    b.massProperties = unitRod();
    spec.bodies.push_back(b);
  }
  return spec;
}

inline MassProperties boxBody(double mass, const Vec3& halfLengths, const Vec3& com) {
  return MassProperties(mass, com, Inertia::solidBox(mass, halfLengths));
}

/// 27 dofs: a free pelvis (quaternion), a torso chain of three ball joints
/// (quaternion) and four limbs of three pin-jointed links.
inline ModelSpec humanoid() {
  ModelSpec spec;
  spec.name = "humanoid";
  auto add = [&](const std::string& name, int parent, Mobilizer mob, const Vec3& p_PF,
                 const Rotation& R_PF, const MassProperties& mp) {
    BodySpec b;
    b.name = name;
    b.parent = parent;
    b.mobilizer = std::move(mob);
    b.X_PF = Transform(R_PF, p_PF);
    b.massProperties = mp;
    spec.bodies.push_back(b);
    return static_cast<int>(spec.bodies.size());
  };
  const Rotation none;
  const int pelvis = add("pelvis", 0, FreeMobilizer{}, Vec3(0, 1, 0), none,
                         boxBody(10, Vec3(0.15, 0.1, 0.1), Vec3(0, 0, 0)));
  int parent = pelvis;
  for (int i = 0; i < 3; ++i)
    parent = add("torso" + std::to_string(i + 1), parent, BallMobilizer{}, Vec3(0, 0.15, 0), none,
                 boxBody(8, Vec3(0.15, 0.1, 0.1), Vec3(0, 0.1, 0)));
  const int chest = parent;
  struct Limb { const char* name; int root; Vec3 p; };
  const Limb limbs[] = {{"arm_r", chest, Vec3(0.2, 0.1, 0)},
                        {"arm_l", chest, Vec3(-0.2, 0.1, 0)},
                        {"leg_r", pelvis, Vec3(0.1, -0.1, 0)},
                        {"leg_l", pelvis, Vec3(-0.1, -0.1, 0)}};
  for (const Limb& limb : limbs) {
    int p = limb.root;
    Vec3 offset = limb.p;
    for (int j = 0; j < 3; ++j) {
      const Rotation tilt = Rotation::aboutAxis(j % 2 == 0 ? Axis::Y : Axis::X, 0.3);
      p = add(std::string(limb.name) + std::to_string(j + 1), p, PinMobilizer{}, offset, tilt,
              MassProperties(2.0, Vec3(0, -0.2, 0), Inertia(0.03, 0.005, 0.03)));
      offset = Vec3(0, -0.4, 0);
    }
  }
  return spec;
}

/// A free 20 kg block (quaternion rotation plus translation).
inline ModelSpec freeBlock() {
  ModelSpec spec;
  spec.name = "block";
  BodySpec b;
  b.name = "block";
  b.parent = 0;
  b.mobilizer = FreeMobilizer{};
  b.massProperties = boxBody(20, Vec3(0.1, 0.05, 0.2), Vec3(0, 0, 0));
  spec.bodies.push_back(b);
  return spec;
}

/// Random q (quaternions normalized) and u in [-1, 1], fixed seed.
inline void randomizeState(const System& system, State& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  Vector& q = s.updQ();
  for (int i = 0; i < q.size(); ++i) q[i] = dist(rng);
  system.getTree().normalizeQ(q);
  Vector& u = s.updU();
  for (int i = 0; i < u.size(); ++i) u[i] = dist(rng);
}

}  // namespace sinew::testing

// ---------------------------------------------------------------------------------
// Random trees (for tests/oracle and stress tests): every mobilizer kind, random
// topology, random frames X_PF / X_BM and random, physical mass properties.
#include <algorithm>
#include <array>
#include <cmath>

#include "engine/math/LinearCombination.h"
#include "engine/math/LinearFunction.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/SimmSpline.h"
#include "engine/math/Sine.h"

namespace sinew::testing {

/// Mobilizer kind names, as mobilizerKindName() spells them.
inline const std::vector<std::string>& allMobilizerKinds() {
  static const std::vector<std::string> kinds = {
      "Weld",   "Pin",  "Slider",    "Screw", "Universal", "Planar",    "Translation",
      "Gimbal", "Ball", "BallEuler", "Free",  "FreeEuler", "Ellipsoid", "FunctionBased"};
  return kinds;
}

/// The axes a FunctionBased body of a random tree was made from (the mobilizer keeps
/// its functions private), for translating the spec to another engine.
struct FunctionBasedAxesSpec {
  int body = 0;  ///< 1-based index into ModelSpec::bodies
  int numCoordinates = 0;
  std::array<FunctionBasedAxis, FunctionBasedMobilizer::kNumAxes> axes;
};

namespace randomtree {

using Rng = std::mt19937;

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline Vec3 uniformVec3(Rng& rng, double lo, double hi) {
  return Vec3(uniform(rng, lo, hi), uniform(rng, lo, hi), uniform(rng, lo, hi));
}
inline Vec3 unitVec3(Rng& rng) {
  std::normal_distribution<double> n;
  Vec3 v(n(rng), n(rng), n(rng));
  while (v.norm() < 1e-3) v = Vec3(n(rng), n(rng), n(rng));
  return v.normalized();
}
inline Rotation rotation(Rng& rng) {
  std::normal_distribution<double> n;
  return Rotation::fromQuaternion(Quaternion(n(rng), n(rng), n(rng), n(rng)));
}
inline Transform frame(Rng& rng) { return Transform(rotation(rng), uniformVec3(rng, -0.5, 0.5)); }

/// Mass 0.5..3 kg, mass center within 0.3 m of Bo, the central inertia of a solid
/// ellipsoid with semi-axes 0.1..0.6 m turned by a random rotation (so physical).
inline MassProperties massProperties(Rng& rng) {
  const double m = uniform(rng, 0.5, 3.0);
  const Vec3 s = uniformVec3(rng, 0.1, 0.6).cwiseAbs2();
  const Vec3 moments = m / 5 * Vec3(s.y() + s.z(), s.x() + s.z(), s.x() + s.y());
  const Mat33 R = rotation(rng).matrix();
  const Mat33 I = R * moments.asDiagonal() * R.transpose();
  return MassProperties(m, uniformVec3(rng, -0.3, 0.3),
                        Inertia::fromMatrix(0.5 * (I + I.transpose()), "randomTree"));
}

/// A smooth function of one coordinate whose slope stays within [0.15, 2] in
/// magnitude for |x| <= 1.5, so that the axis it drives never loses rank.
inline std::shared_ptr<const Function> monotone(Rng& rng) {
  const double sign = uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0:
      return std::make_shared<LinearFunction>(sign * uniform(rng, 0.5, 1.5), uniform(rng, -0.3, 0.3));
    case 1:  // c3 x^3 + c2 x^2 + c1 x + c0, c1 in [0.8, 1.2], |c2| <= 0.1, |c3| <= 0.05
      return std::make_shared<PolynomialFunction>(std::vector<double>{
          uniform(rng, -0.05, 0.05), uniform(rng, -0.1, 0.1), sign * uniform(rng, 0.8, 1.2),
          uniform(rng, -0.2, 0.2)});
    default: {  // spline through increasing knots, slopes 0.6..1.4 between them
      std::vector<double> x, y;
      double yk = uniform(rng, -0.2, 0.2);
      for (int k = 0; k < 6; ++k) {
        x.push_back(-2.0 + 0.8 * k);
        y.push_back(sign * yk);
        yk += 0.8 * uniform(rng, 0.6, 1.4);
      }
      return std::make_shared<SimmSpline>(x, y);
    }
  }
}

/// Any smooth function of one coordinate (may be flat somewhere).
inline std::shared_ptr<const Function> anyScalar(Rng& rng) {
  if (uniform(rng, 0, 1) < 0.5)
    return std::make_shared<Sine>(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2.0),
                                  uniform(rng, -1, 1), uniform(rng, -0.2, 0.2));
  return monotone(rng);
}

/// A FunctionBased mobilizer with 1..6 coordinates. Rotation i (i < 3) is a monotone
/// function of q_i alone, or absent past the coordinate count; coordinates 3.. each
/// drive their own translation axis (monotone, possibly plus a second coordinate
/// through a LinearCombination); remaining translation axes are random functions of
/// random coordinates, or absent. Axis directions are random (never parallel).
inline FunctionBasedAxesSpec functionBased(Rng& rng) {
  FunctionBasedAxesSpec spec;
  const int n = std::uniform_int_distribution<int>(1, 6)(rng);
  spec.numCoordinates = n;
  std::uniform_int_distribution<int> anyCoordinate(0, n - 1);
  for (int i = 0; i < 6; ++i) {
    FunctionBasedAxis& a = spec.axes[i];
    a.axis = unitVec3(rng);
    if (i < 3) {
      if (i < n) {
        a.function = monotone(rng);
        a.coordinates = {i};
      }
      continue;
    }
    const int own = i;  // translation k = i - 3 is owned by coordinate 3 + k = i
    if (own < n) {
      const int other = anyCoordinate(rng);
      if (other != own && uniform(rng, 0, 1) < 0.5) {
        a.function = std::make_shared<LinearCombination>(
            std::vector<double>{uniform(rng, 0.6, 1.4), uniform(rng, -0.5, 0.5)},
            uniform(rng, -0.2, 0.2));
        a.coordinates = {own, other};
      } else {
        a.function = monotone(rng);
        a.coordinates = {own};
      }
    } else if (uniform(rng, 0, 1) < 0.75) {
      a.function = anyScalar(rng);
      a.coordinates = {anyCoordinate(rng)};
    }
  }
  return spec;
}

inline Mobilizer mobilizer(const std::string& kind, Rng& rng, FunctionBasedAxesSpec* fb) {
  if (kind == "Weld") return WeldMobilizer{};
  if (kind == "Pin") return PinMobilizer{};
  if (kind == "Slider") return SliderMobilizer{};
  if (kind == "Screw") {
    ScrewMobilizer m;
    m.pitch = uniform(rng, -0.5, 0.5);
    return m;
  }
  if (kind == "Universal") return UniversalMobilizer{};
  if (kind == "Planar") return PlanarMobilizer{};
  if (kind == "Translation") return TranslationMobilizer{};
  if (kind == "Gimbal") return GimbalMobilizer{};
  if (kind == "Ball") return BallMobilizer{};
  if (kind == "BallEuler") return BallEulerMobilizer{};
  if (kind == "Free") return FreeMobilizer{};
  if (kind == "FreeEuler") return FreeEulerMobilizer{};
  if (kind == "Ellipsoid") return EllipsoidMobilizer(uniformVec3(rng, 0.3, 1.0));
  if (kind == "FunctionBased") {
    *fb = functionBased(rng);
    return FunctionBasedMobilizer(fb->numCoordinates, fb->axes);
  }
  throw std::invalid_argument("randomTree: unknown mobilizer kind '" + kind +
                              "'; use a name from allMobilizerKinds()");
}

}  // namespace randomtree

/// A random tree of nBodies bodies (fixed seed): body i's parent is drawn from
/// ground and bodies 1..i-1; kinds cycle through `kinds` in an order shuffled by the
/// seed, so every kind appears once nBodies >= kinds.size(); X_PF, X_BM and the mass
/// properties are random. `functionBasedAxes`, when given, receives the axes of
/// every FunctionBased body. Gravity is standard, along -y.
inline ModelSpec randomTree(unsigned seed, int nBodies,
                            const std::vector<std::string>& kinds = allMobilizerKinds(),
                            std::vector<FunctionBasedAxesSpec>* functionBasedAxes = nullptr) {
  randomtree::Rng rng(seed);
  std::vector<std::string> order = kinds;
  std::shuffle(order.begin(), order.end(), rng);
  ModelSpec spec;
  spec.name = "random" + std::to_string(seed);
  for (int i = 0; i < nBodies; ++i) {
    BodySpec b;
    b.name = "body" + std::to_string(i + 1);
    b.parent = std::uniform_int_distribution<int>(0, i)(rng);
    FunctionBasedAxesSpec fb;
    b.mobilizer = randomtree::mobilizer(order[i % order.size()], rng, &fb);
    b.X_PF = randomtree::frame(rng);
    b.X_BM = randomtree::frame(rng);
    b.massProperties = randomtree::massProperties(rng);
    spec.bodies.push_back(b);
    if (fb.numCoordinates > 0 && functionBasedAxes) {
      fb.body = i + 1;
      functionBasedAxes->push_back(fb);
    }
  }
  return spec;
}

}  // namespace sinew::testing
