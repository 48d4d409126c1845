// Position and velocity kinematics of the tree (base-to-tip passes), and the
// kinematic queries that read them.
#include <algorithm>
#include <stdexcept>

#include "engine/algorithms/KernelDispatch.h"
#include "engine/spatial/Lanes.h"
#include "engine/spatial/SmallKernels.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {
namespace {

namespace baseline {
struct Isa {};
using L = Triple;
#include "engine/algorithms/KinematicsKernels.inc"
}  // namespace baseline

#if SINEW_HAVE_AVX2_KERNELS
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace avx2 {
struct Isa {};
using L = Lanes4;
#include "engine/algorithms/KinematicsKernels.inc"
}  // namespace avx2
#pragma GCC pop_options
#else
namespace avx2 = baseline;  // setKernelSet never lets a tree ask for AVX2 here
#endif

using Kernels = KernelDispatch<baseline::Isa, avx2::Isa>;

}  // namespace

void MultibodyTree::realizePosition(const State& s) const {
  requireFinalized("MultibodyTree::realizePosition");
  TreeCache& c = updCache(s);
  const double* q = s.getQ().data();
  // Ground's entries (body 0) keep the values the cache was made with (identity
  // pose, no velocity) and no pass writes them; nor those of the bodies welded
  // to Ground, which finalize() placed (placeFixedBodies).
  SinCos* qSinCos = c.qSinCos.data();
  Kernels::run(kernelSet_, [&](auto isa) {
    sinCosOfPins(isa, q, pinAngles_.data(), numPinAngles_, qSinCos);
    forEachMovingRunBaseToTip([&](auto kind, int first, int end) {
      positionRun(isa, kind, bodies_.data(), first, end, X_PFIsTranslation_.data(),
                  pinOnFixedParentOf_.data(), pinsOnFixedParent_.data(), q, qSinCos,
                  c.position.data());
    });
  });
}

void MultibodyTree::placeFixedBodies(std::vector<BodyPositionCache>& position) const {
  const Vector q = Vector::Zero(nq_);  // bodies welded to Ground read none of it
  const std::vector<SinCos> qSinCos(nq_);  // of q = 0
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    if (!body.fixedToGround) continue;
    std::visit([&](const auto& mob) {
      positionKernel(baseline::Isa{}, mob, body, X_PFIsTranslation_[b], q.data(),
                     qSinCos.data(), position[body.parent], position[b]);
    }, body.mobilizer);
  }
}

void MultibodyTree::realizeVelocity(const State& s) const {
  TreeCache& c = updCache(s);
  const double* q = s.getQ().data();
  const double* u = s.getU().data();
  Kernels::run(kernelSet_, [&](auto isa) {
    forEachMovingRunBaseToTip([&](auto kind, int first, int end) {  // welded bodies stay at rest
      velocityRun(isa, kind, bodies_.data(), first, end, q, u, c.position.data(),
                  c.velocity.data());
    });
  });
}

void MultibodyTree::calcQDot(const State& s, const Vector& u, Vector& qdot) const {
  if (qDotIsU_) {
    if (qdot.data() != u.data()) std::copy(u.data(), u.data() + nu_, qdot.data());
    return;
  }
  const double* q = s.getQ().data();
  for (const Body& b : bodies_)
    std::visit([&](const auto& m) {
      m.calcQDot(q + b.qStart, u.data() + b.uStart, qdot.data() + b.qStart);
    }, b.mobilizer);
}

void MultibodyTree::calcUFromQDot(const State& s, const Vector& qdot, Vector& u) const {
  const double* q = s.getQ().data();
  for (const Body& b : bodies_)
    std::visit([&](const auto& m) {
      m.calcUFromQDot(q + b.qStart, qdot.data() + b.qStart, u.data() + b.uStart);
    }, b.mobilizer);
}

Vec3 MultibodyTree::findStationLocationInGround(const State& s, BodyIndex b,
                                                const Vec3& p_BS) const {
  return getBodyTransform(s, b) * p_BS;
}

Vec3 MultibodyTree::findStationVelocityInGround(const State& s, BodyIndex b,
                                                const Vec3& p_BS) const {
  const SpatialVec& V = getBodyVelocity(s, b);
  const Vec3 r = getBodyTransform(s, b).rotate(p_BS);
  return linear(V) + angular(V).cross(r);
}

Vec3 MultibodyTree::findStationAccelerationInGround(const State& s, BodyIndex b,
                                                    const Vec3& p_BS) const {
  const SpatialVec& A = getBodyAcceleration(s, b);
  const SpatialVec& V = getBodyVelocity(s, b);
  const Vec3 r = getBodyTransform(s, b).rotate(p_BS);
  const Vec3 w = angular(V);
  return linear(A) + angular(A).cross(r) + w.cross(w.cross(r));
}

Vec3 MultibodyTree::expressVectorInGround(const State& s, BodyIndex b, const Vec3& v_B) const {
  return getBodyTransform(s, b).rotate(v_B);
}

Vec3 MultibodyTree::expressGroundVectorInBody(const State& s, BodyIndex b,
                                              const Vec3& v_G) const {
  return getBodyTransform(s, b).R().matrix().transpose() * v_G;
}

Vec3 MultibodyTree::expressVectorInAnotherBody(const State& s, BodyIndex a, const Vec3& v_A,
                                               BodyIndex b) const {
  return expressGroundVectorInBody(s, b, expressVectorInGround(s, a, v_A));
}

Vec3 MultibodyTree::findStationLocationInAnotherBody(const State& s, BodyIndex a,
                                                     const Vec3& p_AS, BodyIndex b) const {
  return getBodyTransform(s, b).inverse() * findStationLocationInGround(s, a, p_AS);
}

double MultibodyTree::calcSystemMass() const {
  double total = 0;
  for (const Body& b : bodies_) total += b.massProperties.mass;
  return total;
}

Vec3 MultibodyTree::calcSystemMassCenterLocationInGround(const State& s) const {
  s.requireStage(Stage::Position, "MultibodyTree::calcSystemMassCenterLocationInGround");
  const TreeCache& c = getCache(s);
  Vec3 sum = Vec3::Zero();
  double mass = 0;
  for (int b = 1; b < getNumBodies(); ++b) {
    const SpatialInertia& M = c.position[b].M_Bo_G;
    sum += M.mass * (c.position[b].X_GB.p() + M.c);
    mass += M.mass;
  }
  if (mass <= 0)
    throw std::logic_error(
        "MultibodyTree::calcSystemMassCenterLocationInGround: the system has no mass");
  return sum / mass;
}

Vec3 MultibodyTree::calcSystemMassCenterVelocityInGround(const State& s) const {
  s.requireStage(Stage::Velocity, "MultibodyTree::calcSystemMassCenterVelocityInGround");
  const double mass = calcSystemMass();
  if (mass <= 0)
    throw std::logic_error(
        "MultibodyTree::calcSystemMassCenterVelocityInGround: the system has no mass");
  return linear(calcSystemMomentumAboutGroundOrigin(s)) / mass;
}

SpatialVec MultibodyTree::calcSystemMomentumAboutGroundOrigin(const State& s) const {
  s.requireStage(Stage::Velocity, "MultibodyTree::calcSystemMomentumAboutGroundOrigin");
  const TreeCache& c = getCache(s);
  SpatialVec h = SpatialVec::Zero();
  for (int b = 1; b < getNumBodies(); ++b) {
    const SpatialVec h_Bo = c.position[b].M_Bo_G * c.velocity[b].V_GB;
    h += shiftForce(h_Bo, c.position[b].X_GB.p());
  }
  return h;
}

double MultibodyTree::calcKineticEnergy(const State& s) const {
  s.requireStage(Stage::Velocity, "MultibodyTree::calcKineticEnergy");
  const TreeCache& c = getCache(s);
  double ke = 0;
  for (int b = 1; b < getNumBodies(); ++b) {
    const SpatialVec& V = c.velocity[b].V_GB;
    ke += 0.5 * V.dot(c.position[b].M_Bo_G * V);
  }
  return ke;
}

}  // namespace sinew
