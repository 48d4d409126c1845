// Articulated-body forward dynamics in O(n) (Featherstone 2008, Table 7.1, in
// the ground-frame form of Jain 2011, Algorithm 7.1) and M^-1 v with the same
// articulated inertias. The inward passes pull from the children (each body
// adds its children's phi P+ phi^T and phi z+), so every body is finished in
// one visit.
//
// The bias force is split so that it needs only P+, which is cached with G
// and D^-1 while q stays: with w = b - F + sum phi z+ (all of z but P a),
//   eps' = tau - H^T w,  nu' = D^-1 eps',  z+ = P+ a + w + G eps',
// and the outward step folds in the rest of Table 7.1's nu (-G^T a):
//   udot = nu' - G^T (A+ + a),  A = A+ + a + H udot.
// P itself lives only while its body's inertia step runs.
#include <cmath>

#include "engine/algorithms/KernelDispatch.h"
#include "engine/spatial/Lanes.h"
#include "engine/spatial/SmallKernels.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {
namespace {

// What the per-body steps of forward dynamics read and write.
struct ForwardDynamicsPass {
  const Body* bodies;
  const BodyPositionCache* position;
  const BodyVelocityCache* velocity;
  BodyArticulatedCache* articulated;
  BodyAccelerationCache* acceleration;
  const double* tau;  ///< applied mobility forces
  const SpatialVec* bodyForces_G;
  double* udot;
  bool computeInertias;
};

namespace baseline {
struct Isa {};
using L = Triple;
#include "engine/algorithms/ArticulatedBodyKernels.inc"
}  // namespace baseline

#if SINEW_HAVE_AVX2_KERNELS
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace avx2 {
struct Isa {};
using L = Lanes4;
#include "engine/algorithms/ArticulatedBodyKernels.inc"
}  // namespace avx2
#pragma GCC pop_options
#else
namespace avx2 = baseline;  // setKernelSet never lets a tree ask for AVX2 here
#endif

using Kernels = KernelDispatch<baseline::Isa, avx2::Isa>;

}  // namespace

const ArticulatedInertiaCache& MultibodyTree::getArticulatedInertias(const State& s) const {
  s.requireStage(Stage::Position, "MultibodyTree::getArticulatedInertias");
  ArticulatedInertiaCache& cache = s.updCacheEntry(articulatedIndex_);
  if (s.isCacheEntryValid(articulatedIndex_)) return cache;
  const TreeCache& c = getCache(s);
  Kernels::run(kernelSet_, [&](auto isa) {
    forEachMovingRunTipToBase([&](auto kind, int first, int end) {
      inertiaRun(isa, kind, bodies_.data(), first, end, c.position.data(), cache.bodies.data());
    });
  });
  ++cache.evaluations;  // Ground's entry is not used and is not computed.
  s.markCacheEntryValid(articulatedIndex_);
  return cache;
}

// Forward dynamics. When the articulated inertias are not yet valid for this q,
// they are computed in the bias-force loop (and the lazy entry marked valid).
// Bodies welded to Ground are skipped, and their children (Ground's included)
// form no P+ or z+, since nobody reads them; Ground's and the welded bodies'
// A_GB keep the zero the cache was made with.
void MultibodyTree::realizeAcceleration(const State& s, const Vector& mobilityForces,
                                        const std::vector<SpatialVec>& bodyForces_G,
                                        Vector& udot) const {
  s.requireStage(Stage::Position, "MultibodyTree::realizeAcceleration");
  ArticulatedInertiaCache& cache = s.updCacheEntry(articulatedIndex_);
  const bool computeInertias = !s.isCacheEntryValid(articulatedIndex_);
  auto& ac = cache.bodies;
  TreeCache& c = updCache(s);
  const ForwardDynamicsPass pass{bodies_.data(),      c.position.data(),
                                 c.velocity.data(),   ac.data(),
                                 c.acceleration.data(), mobilityForces.data(),
                                 bodyForces_G.data(), udot.data(),
                                 computeInertias};
  Kernels::run(kernelSet_, [&](auto isa) {
    forEachMovingRunTipToBase([&](auto kind, int first, int end) {
      inwardRun(isa, kind, first, end, pass);
    });
    forEachMovingRunBaseToTip([&](auto kind, int first, int end) {
      outwardRun(isa, kind, first, end, pass);
    });
  });
  if (computeInertias) {
    ++cache.evaluations;
    s.markCacheEntryValid(articulatedIndex_);
  }
}

void MultibodyTree::calcMInvV(const State& s, const Vector& v, Vector& MInvV) const {
  const auto& ac = getArticulatedInertias(s).bodies;
  TreeCache& c = updCache(s);
  MInvV.resize(nu_);
  auto& z = c.scratchPaddedForces;
  auto& A = c.scratchPaddedMotions;
  for (auto& zb : z) zb = SpatialLanes{};
  using L = baseline::L;
  const SpatialOf<L> none = fromStorage<L>(SpatialLanes{});  // M^-1 v: no Coriolis terms
  SpatialLanes zPlus;  // at the parent's origin
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    if (body.fixedToGround) continue;
    const bool parentMoves = !body.parentFixedToGround;
    visitNu(body.mobilizer, [&](auto n) {
      baseline::biasForceKernel<decltype(n)::value>(body.nu, c.position[b], ac[b],
                                                    v.data() + body.uStart, none,
                                                    fromStorage<L>(z[b]), false,
                                                    parentMoves, zPlus,
                                                    MInvV.data() + body.uStart);
    });
    if (!parentMoves) continue;
    toStorage(fromStorage<L>(z[body.parent]) + fromStorage<L>(zPlus), z[body.parent]);
  }
  A[0] = SpatialLanes{};
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    SpatialOf<L> Ab;
    visitNu(body.mobilizer, [&](auto n) {
      baseline::accelerationKernel<decltype(n)::value>(body.nu, c.position[b], ac[b],
                                                       fromStorage<L>(A[body.parent]), none,
                                                       false, MInvV.data() + body.uStart, Ab);
    });
    toStorage(Ab, A[b]);
  }
}

}  // namespace sinew
