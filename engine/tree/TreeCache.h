#pragma once
// Per-State storage for the tree's passes: flat arrays indexed by body, sized
// once when the State is made. Vectors are expressed in G; spatial quantities
// of body B are taken about B's origin Bo (see engine/spatial/Spatial.h).
#include <vector>

#include "engine/spatial/Inertia.h"
#include "engine/spatial/Lanes.h"
#include "engine/spatial/SinCos.h"
#include "engine/tree/JointMatrix.h"

namespace sinew {

struct BodyPositionCache {
  Transform X_GB;
  Mat33 R_GF = Mat33::Identity();    ///< orientation of F (only kinds whose H_FM varies)
  Vec3 p_PoBo_G = Vec3::Zero();      ///< parent origin to body origin
  Vec3 p_PoMo_G = Vec3::Zero();      ///< parent origin to M's origin
  Vec3 p_MoBo_G = Vec3::Zero();      ///< M's origin to body origin
  Matrix6x6 H_GB = Matrix6x6::Zero();  ///< first nu columns: mobility velocities at Bo in G
  SpatialInertia M_Bo_G;             ///< body spatial inertia about Bo, in G
};

struct BodyVelocityCache {
  SpatialVec V_GB = SpatialVec::Zero();
  SpatialVec coriolis_G = SpatialVec::Zero();   ///< a_B: acceleration remainder at udot = 0
  SpatialVec gyroscopic_G = SpatialVec::Zero(); ///< b_B: velocity-dependent inertial force
};

/// Articulated-body inertias: functions of q only, so cached lazily at Position.
/// P itself (the subtree's articulated inertia at Bo) is not kept: the passes
/// need only what it gives the parent and the mobilities.
/// Padded (engine/spatial/Lanes.h), the layout the forward-dynamics kernels compute in.
struct BodyArticulatedCache {
  /// phi P+ phi^T: P as seen through the mobilizer (tau-bar P), at the parent's origin
  PaddedArticulatedInertia PplusAtParent{};
  SpatialLanes G[kMaxMobilities]{};    ///< columns of P H D^-1 (first nu)
  Matrix6x6 DInv = Matrix6x6::Zero();  ///< (H^T P H)^-1 (leading nu x nu)
};

struct BodyAccelerationCache {
  SpatialVec A_GB = SpatialVec::Zero();
  SpatialLanes A_GB_padded{};  ///< the same, as the children's outward steps read it
  SpatialLanes zPlusAtParent{};  ///< bias force z seen through the mobilizer, at the parent's origin
};

struct TreeCache {
  std::vector<BodyPositionCache> position;
  std::vector<BodyVelocityCache> velocity;
  std::vector<BodyArticulatedCache> articulated;
  std::vector<BodyAccelerationCache> acceleration;
  std::vector<SpatialVec> scratchForces;   ///< per-body workspace for the operators
  std::vector<SpatialVec> scratchMotions;
  std::vector<SpatialLanes> scratchPaddedForces;  ///< the same, padded, for M^-1 v
  std::vector<SpatialLanes> scratchPaddedMotions;
  std::vector<ArticulatedInertia> scratchInertias;  ///< composite inertias for calcM
  Vector epsilon;                          ///< per-mobility workspace (size nu)
  /// sin and cos of the Pins' q (indexed by q), formed before the position pass's loop
  std::vector<SinCos> qSinCos;
};

/// Lazily evaluated, position-dependent entries (valid until q changes).
struct ArticulatedInertiaCache {
  std::vector<BodyArticulatedCache> bodies;
  long evaluations = 0;  ///< how often they were computed (for cache-hit tests)
};
struct MassMatrixCache {
  Matrix M;
  long evaluations = 0;
};

}  // namespace sinew
