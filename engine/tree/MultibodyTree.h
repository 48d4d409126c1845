#pragma once
// The multibody tree: bodies numbered so that parent(b) < b, body 0 being
// Ground, each joined to its parent by a mobilizer between frame F (fixed on
// the parent) and frame M (fixed on the body). Topology is built once, then
// frozen by finalize(); every algorithm takes the tree by const reference and
// keeps its per-evaluation data in the State's TreeCache.
#include <string>
#include <type_traits>
#include <vector>

#include "engine/spatial/Inertia.h"
#include "engine/state/State.h"
#include "engine/tree/KernelSet.h"
#include "engine/tree/Mobilizer.h"
#include "engine/tree/TreeCache.h"

namespace sinew {

/// Typed body index: Ground is kGround; parent(b) < b.
struct BodyIndex {
  int value = -1;
  constexpr BodyIndex() = default;
  constexpr explicit BodyIndex(int v) : value(v) {}
  constexpr operator int() const { return value; }
};
inline constexpr BodyIndex kGround{0};

struct Body {
  std::string name;
  BodyIndex parent;
  Mobilizer mobilizer;
  Transform X_PF;            ///< inboard frame F on the parent
  Transform X_BM;            ///< outboard frame M on this body
  Transform X_MB;            ///< X_BM inverse, kept for the passes
  bool X_PFIsIdentity = false;  ///< lets the position pass skip a composition
  bool X_BMIsIdentity = false;
  bool MoIsBo = false;       ///< X_BM is a pure rotation: M's origin is Bo (common in OpenSim joints)
  MassProperties massProperties;
  Inertia I_Bo_B;            ///< rotational inertia about Bo, in B
  bool I_Bo_BIsDiagonal = false;  ///< lets the position pass rotate 3 moments, not 6 entries
  int qStart = 0, nq = 0, uStart = 0, nu = 0;
  std::vector<BodyIndex> children;
  /// Set by finalize(): Ground, or welded to Ground through bodies without
  /// mobilities; such a body never moves, so the inward passes skip it.
  bool fixedToGround = false;
  bool parentFixedToGround = false;  ///< its parent never moves: it forms no P+ or z+
};

class MultibodyTree {
 public:
  MultibodyTree();

  /// Adds a body and its inboard mobilizer; returns its index. Throws
  /// std::invalid_argument for an unknown parent, a duplicate name, or when
  /// the tree is already finalized.
  BodyIndex addBody(const std::string& name, BodyIndex parent, const Transform& X_PF,
                    const Mobilizer& mobilizer, const Transform& X_BM,
                    const MassProperties& massProperties);
  /// Freezes the topology, assigns q and u slots and allocates the cache.
  void finalize(StateLayout& layout);
  bool isFinalized() const { return finalized_; }
  /// The instruction set the passes run in: by default the widest this
  /// processor has (KernelSet.h). Throws std::invalid_argument for a set it
  /// cannot run, std::logic_error once the tree is finalized.
  void setKernelSet(KernelSet set);
  KernelSet getKernelSet() const { return kernelSet_; }

  int getNumBodies() const { return static_cast<int>(bodies_.size()); }
  int nq() const { return nq_; }
  int nu() const { return nu_; }
  const Body& getBody(BodyIndex b) const { return bodies_.at(b); }
  /// Throws std::invalid_argument listing the known names when absent.
  BodyIndex findBody(const std::string& name) const;
  CacheIndex<TreeCache> cacheIndex() const { return cacheIndex_; }

  /// Default q (identity quaternions, zeros elsewhere).
  void setDefaultQ(Vector& q) const;
  /// Normalizes quaternions in q; returns true if any changed.
  bool normalizeQ(Vector& q) const;

  // Realization (called by the System) -------------------------------------
  void realizePosition(const State& s) const;
  void realizeVelocity(const State& s) const;
  /// Forward dynamics (ABA) with the given applied forces; writes udot and
  /// body accelerations into the cache.
  void realizeAcceleration(const State& s, const Vector& mobilityForces,
                           const std::vector<SpatialVec>& bodyForces_G, Vector& udot) const;

  // Results by stage (each checks the stage) ----------------------------------
  const Transform& getBodyTransform(const State& s, BodyIndex b) const;
  const SpatialVec& getBodyVelocity(const State& s, BodyIndex b) const;
  const SpatialVec& getBodyAcceleration(const State& s, BodyIndex b) const;

  Vec3 findStationLocationInGround(const State& s, BodyIndex b, const Vec3& p_BS) const;
  Vec3 findStationVelocityInGround(const State& s, BodyIndex b, const Vec3& p_BS) const;
  Vec3 findStationAccelerationInGround(const State& s, BodyIndex b, const Vec3& p_BS) const;
  Vec3 expressVectorInGround(const State& s, BodyIndex b, const Vec3& v_B) const;
  Vec3 expressGroundVectorInBody(const State& s, BodyIndex b, const Vec3& v_G) const;
  /// Vector expressed in body A re-expressed in body B.
  Vec3 expressVectorInAnotherBody(const State& s, BodyIndex a, const Vec3& v_A, BodyIndex b) const;
  /// Point S fixed on body A, measured from B's origin and expressed in B.
  Vec3 findStationLocationInAnotherBody(const State& s, BodyIndex a, const Vec3& p_AS,
                                        BodyIndex b) const;

  double calcSystemMass() const;
  Vec3 calcSystemMassCenterLocationInGround(const State& s) const;
  Vec3 calcSystemMassCenterVelocityInGround(const State& s) const;
  /// Spatial momentum [angular about Go; linear], in G (Velocity stage).
  SpatialVec calcSystemMomentumAboutGroundOrigin(const State& s) const;
  double calcKineticEnergy(const State& s) const;

  // Operators (Position stage unless noted) ------------------------------------
  /// M*v in O(n), without forming M.
  void calcMV(const State& s, const Vector& v, Vector& Mv) const;
  /// M^-1*v in O(n) with the articulated-body inertias (lazily cached).
  void calcMInvV(const State& s, const Vector& v, Vector& MInvV) const;
  /// The mass matrix by the composite-rigid-body method (lazily cached).
  const Matrix& getMassMatrix(const State& s) const;
  void calcM(const State& s, Matrix& M) const;
  /// Inverse dynamics (RNEA, Velocity stage): f = M udot + c(q,u) - applied,
  /// the residual that vanishes when udot is the forward-dynamics result.
  void calcResidualForce(const State& s, const Vector& udot, const Vector& mobilityForces,
                         const std::vector<SpatialVec>& bodyForces_G, Vector& residual) const;
  /// Generalized forces J^T F equivalent to body spatial forces (about Bo, in G).
  void multiplyBySystemJacobianTranspose(const State& s, const std::vector<SpatialVec>& F_G,
                                         Vector& f) const;
  /// Adds force f_G at station p_BS of body b to the body-force array.
  void addInStationForce(const State& s, BodyIndex b, const Vec3& p_BS, const Vec3& f_G,
                         std::vector<SpatialVec>& bodyForces_G) const;
  void addInBodyTorque(const State& s, BodyIndex b, const Vec3& torque_G,
                       std::vector<SpatialVec>& bodyForces_G) const;

  /// Velocity-stage: qdot = N(q) u.
  void calcQDot(const State& s, const Vector& u, Vector& qdot) const;
  void calcUFromQDot(const State& s, const Vector& qdot, Vector& u) const;

  const TreeCache& getCache(const State& s) const { return s.getCacheEntry(cacheIndex_); }
  TreeCache& updCache(const State& s) const { return s.updCacheEntry(cacheIndex_); }

  /// The lazily computed articulated-body inertias (Position stage).
  const ArticulatedInertiaCache& getArticulatedInertias(const State& s) const;
  long getMassMatrixEvaluationCount(const State& s) const {
    return s.getCacheEntry(massMatrixIndex_).evaluations;
  }

 private:
  void requireFinalized(const char* caller) const;
  /// Calls f(kind, first, end) once per run [first, end) of consecutive moving
  /// bodies of one mobilizer kind, kind being std::type_identity<that kind>: a
  /// pass whose loop over a run is one function (no call per body). In base-to-tip
  /// order of the runs (or the reverse); the pass orders the bodies within a run.
  template <class F>
  void forEachMovingRunBaseToTip(F&& f) const { forEachRun(movingKindRuns_, false, f); }
  template <class F>
  void forEachMovingRunTipToBase(F&& f) const { forEachRun(movingKindRuns_, true, f); }

  /// Set by finalize(): bodies [first, end) share one mobilizer kind.
  struct KindRun {
    int first = 0, end = 0;
  };
  std::vector<KindRun> movingKindRuns_;  ///< the runs of bodies not welded to Ground
  template <class F>
  void forEachRun(const std::vector<KindRun>& runs, bool reversed, F& f) const;

  std::vector<Body> bodies_;
  /// Per body, set by finalize(): X_PF is a pure translation, so R_GF = R_GP.
  std::vector<char> X_PFIsTranslation_;
  /// A Pin turning about Bo (MoIsBo) on a parent welded to Ground: its origin
  /// and axis never move, and R_GB(q) = R_GF R(Z, q) R_MB in linear form.
  struct PinOnFixedParent {
    RotationAboutZTerms R_GB;
    Vec3 p_GB = Vec3::Zero(), h_G = Vec3::Zero();
  };
  /// Set by finalize(): per body, its index in pinsOnFixedParent_, or -1.
  std::vector<int> pinOnFixedParentOf_;
  std::vector<PinOnFixedParent> pinsOnFixedParent_;
  /// Set by finalize(): the q index of every Pin that moves, whose sin and cos
  /// the position pass forms before its loop (four at a time in the AVX2 set).
  /// Padded to a multiple of four by repeating the last (the AVX2 set reads fours).
  std::vector<int> pinAngles_;
  int numPinAngles_ = 0;
  /// For finalize(): the poses of the bodies welded to Ground, by the position
  /// pass's own kernels, into the cache every State starts from (the passes then
  /// visit only the moving bodies); then the Pins on such bodies.
  void placeFixedBodies(std::vector<BodyPositionCache>& position) const;
  void findPinsOnFixedParents(const std::vector<BodyPositionCache>& position);
  /// Set by finalize(): every mobilizer has qdot = u, so calcQDot is a copy.
  bool qDotIsU_ = false;
  int nq_ = 0, nu_ = 0;
  bool finalized_ = false;
  KernelSet kernelSet_ = bestKernelSet();
  CacheIndex<TreeCache> cacheIndex_;
  CacheIndex<ArticulatedInertiaCache> articulatedIndex_;
  CacheIndex<MassMatrixCache> massMatrixIndex_;
};

template <class F>
void MultibodyTree::forEachRun(const std::vector<KindRun>& runs, bool reversed, F& f) const {
  const int n = static_cast<int>(runs.size());
  for (int k = 0; k < n; ++k) {
    const KindRun& run = runs[reversed ? n - 1 - k : k];
    std::visit([&](const auto& firstOfRun) {
      f(std::type_identity<std::decay_t<decltype(firstOfRun)>>{}, run.first, run.end);
    }, bodies_[run.first].mobilizer);
  }
}

}  // namespace sinew
