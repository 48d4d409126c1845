#pragma once
// Random trees that use every mobilizer kind, with random frames and mass
// properties (fixed seeds), for the cross-checks between algorithms.
#include <algorithm>
#include <memory>

#include "engine/math/LinearCombination.h"
#include "engine/math/PolynomialFunction.h"
#include "engine/math/Sine.h"
#include "tests/models/TestModels.h"

namespace sinew::testing {

inline constexpr int kNumMobilizerKinds = static_cast<int>(std::variant_size_v<Mobilizer>);

/// |a - b| / max(1, |b|): relative for large results, absolute near zero (the
/// cross-checks' measure of agreement between two algorithms or kernel sets).
template <class A, class B>
double scaledError(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

/// A CustomJoint-like mobilizer of two coordinates: coupled rotations and a
/// polynomial translation.
inline FunctionBasedMobilizer sampleFunctionBased() {
  auto axes = FunctionBasedMobilizer::unitAxes();
  axes[0].function = std::make_shared<Sine>(0.8, 1.3, 0.2, 0.1);
  axes[0].coordinates = {0};
  axes[0].axis = Vec3(0.3, 0.1, 1.0);
  axes[1].function = std::make_shared<LinearCombination>(std::vector<double>{0.5, -1.0}, 0.0);
  axes[1].coordinates = {0, 1};
  axes[2].function = std::make_shared<PolynomialFunction>(std::vector<double>{0.2, -0.3, 1.0, 0.0});
  axes[2].coordinates = {1};
  axes[3].function = std::make_shared<PolynomialFunction>(std::vector<double>{0.05, 0.1, 0.0});
  axes[3].coordinates = {1};
  axes[4].function = std::make_shared<Sine>(0.02, 2.0, 0.0, 0.0);
  axes[4].coordinates = {0};
  return FunctionBasedMobilizer(2, axes);
}

/// One mobilizer of kind index `kind` (the order of the Mobilizer variant).
inline Mobilizer mobilizerOfKind(int kind) {
  switch (kind) {
    case 0: return WeldMobilizer{};
    case 1: return PinMobilizer{};
    case 2: return SliderMobilizer{};
    case 3: { ScrewMobilizer m; m.pitch = 0.05; return m; }
    case 4: return UniversalMobilizer{};
    case 5: return PlanarMobilizer{};
    case 6: return TranslationMobilizer{};
    case 7: return GimbalMobilizer{};
    case 8: return BallMobilizer{};
    case 9: return BallEulerMobilizer{};
    case 10: return FreeMobilizer{};
    case 11: return FreeEulerMobilizer{};
    case 12: return EllipsoidMobilizer(Vec3(0.3, 0.2, 0.15));
    default: return sampleFunctionBased();
  }
}

inline Rotation randomRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  return Rotation::bodyFixedXYZ(Vec3(angle(rng), angle(rng) / 2, angle(rng)));
}

inline Vec3 randomVec3(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  return Vec3(d(rng), d(rng), d(rng));
}

inline MassProperties randomMassProperties(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.2, 1.0);
  const double mass = 0.5 + 1.5 * unit(rng);
  // Principal moments from a random box keep the triangle inequality.
  const Inertia box = Inertia::solidBox(mass, Vec3(unit(rng), unit(rng), unit(rng)) * 0.3);
  return MassProperties(mass, randomVec3(rng, 0.3), box.reexpress(randomRotation(rng)));
}

/// Body i on `parent` with the given mobilizer, random frames and mass properties;
/// X_BM's offset is drawn only when M need not sit at the body origin.
inline BodySpec randomBody(std::mt19937& rng, int i, int parent, Mobilizer mobilizer,
                           bool MAtBodyOrigin) {
  BodySpec b;
  b.name = "body" + std::to_string(i);
  b.parent = parent;
  b.mobilizer = std::move(mobilizer);
  b.X_PF = Transform(randomRotation(rng), randomVec3(rng, 0.5));
  b.X_BM = MAtBodyOrigin ? Transform(randomRotation(rng), Vec3::Zero())
                         : Transform(randomRotation(rng), randomVec3(rng, 0.5));
  b.massProperties = randomMassProperties(rng);
  return b;
}

/// n bodies; body i gets kind (i + seed) mod kinds and a random earlier parent.
inline ModelSpec randomMixedTree(unsigned seed, int n) {
  std::mt19937 rng(seed);
  ModelSpec spec;
  spec.name = "random" + std::to_string(seed);
  for (int i = 1; i <= n; ++i) {
    const int parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    spec.bodies.push_back(randomBody(
        rng, i, parent, mobilizerOfKind(static_cast<int>((i + seed) % kNumMobilizerKinds)), false));
  }
  return spec;
}

/// The shape of most OpenSim models: a base welded to Ground through two Welds,
/// then n - 2 bodies of every kind whose frame M sits at the body origin (X_BM a
/// pure rotation, as OpenSim's CustomJoints and child offset frames give), each on
/// a random earlier body, the welded ones included.
inline ModelSpec weldedBaseTree(unsigned seed, int n) {
  std::mt19937 rng(seed);
  ModelSpec spec;
  spec.name = "weldedBase" + std::to_string(seed);
  for (int i = 1; i <= n; ++i) {
    const bool welded = i <= 2;
    const int parent = welded ? i - 1 : std::uniform_int_distribution<int>(1, i - 1)(rng);
    spec.bodies.push_back(randomBody(
        rng, i, parent,
        welded ? Mobilizer(WeldMobilizer{})
               : mobilizerOfKind(static_cast<int>((i + seed) % kNumMobilizerKinds)),
        true));
  }
  return spec;
}

/// Arm26's shape: a base welded to Ground through two Welds, Pins about their
/// body origins on Ground and on the welded bodies (bodies 3-5, frames F and M
/// turned at random), then n - 5 bodies of every kind, M at the body origin, on
/// a random earlier body.
inline ModelSpec pinsOnWeldedBase(unsigned seed, int n) {
  std::mt19937 rng(seed);
  ModelSpec spec;
  spec.name = "pinsOnWeldedBase" + std::to_string(seed);
  for (int i = 1; i <= n; ++i) {
    int parent = 0;
    Mobilizer mobilizer = PinMobilizer{};
    if (i <= 2) {
      parent = i - 1;
      mobilizer = WeldMobilizer{};
    } else if (i <= 5) {
      parent = i - 3;  // Ground, then the two welded bodies
    } else {
      parent = std::uniform_int_distribution<int>(1, i - 1)(rng);
      mobilizer = mobilizerOfKind(static_cast<int>((i + seed) % kNumMobilizerKinds));
    }
    spec.bodies.push_back(randomBody(rng, i, parent, std::move(mobilizer), true));
  }
  return spec;
}

}  // namespace sinew::testing
