#pragma once
// A muscle path: an ordered list of points on bodies, of which those active at
// the State form a polyline. Length L is the sum of the segment lengths; a
// tension T pulls each segment's two ends together. The generalized force of
// the tension is f = -T dL/dq, so the moment arms are r = -dL/dq = the
// generalized forces of unit tension (qdot = u on the path's coordinates).
//
// A segment whose two ends are on one body and neither moves in it is rigid:
// its length is constant, and the equal and opposite pulls at its ends, along
// the line joining them, have no net force or moment on that body, nor power.
// So only the other segments (those that cross between bodies, or end on a
// moving point) are located in G; each evaluation reduces them, at Position,
// to the spatial force a unit tension applies to each body the path touches
// (ground excepted: it neither moves nor takes forces, so its entries would
// only add zeros).
// The lengthening speed is minus the power of those forces, and a tension T
// applies T times them: nothing is recomputed per stage.
//
// The path is immutable; per-evaluation data lives in a PathWorkspace made
// once by makeWorkspace(), so no evaluation allocates.
#include <utility>
#include <vector>

#include "engine/system/ForceElement.h"
#include "muscle/PathPoint.h"

namespace sinew {

/// The spatial force a unit tension applies to one body (not ground) through the
/// ends of the path's non-rigid segments on it: sum of [r_GS x f_GS; f_GS], about Bo, in G.
struct PathBodyForce {
  BodyIndex body;
  SpatialVec F_G = SpatialVec::Zero();
};

/// A unit tension's pull on a moving point, expressed in its body (f_B . dp_BS/dq
/// is the pull's share of the point's own coordinates' mobility forces).
struct PathMovingPointForce {
  int point = -1;  ///< index into the path's points
  Vec3 f_B = Vec3::Zero();
};

struct PathWorkspace {
  std::vector<int> active;  ///< indices of the active points, in order (first numActive)
  int numActive = 0;
  double length = 0;        ///< of the active polyline
  /// What a unit tension applies (Position stage); consecutive entries on one
  /// body are merged, ground has none.
  std::vector<PathBodyForce> unitBodyForces;
  int numUnitBodyForces = 0;
  std::vector<PathMovingPointForce> unitMovingPointForces;
  int numUnitMovingPointForces = 0;
  std::vector<SpatialVec> bodyForces_G;
  Vector mobilityForces;
  Vector generalizedForces;
};

class GeometryPath {
 public:
  /// Throws std::invalid_argument if a point names a body outside the tree.
  GeometryPath(const MultibodyTree& tree, std::vector<PathPoint> points,
               std::string name = "path");

  const std::string& getName() const { return name_; }
  int getNumPoints() const { return static_cast<int>(points_.size()); }
  const PathPoint& getPoint(int i) const { return points_.at(i); }
  PathWorkspace makeWorkspace(const MultibodyTree& tree) const;
  /// The q and u slots of the points' coordinates from the finalized tree (for a
  /// path made while the tree was still being built).
  void resolveCoordinates(const MultibodyTree& tree);
  /// The same for a tree of numBodies bodies (ground included) and nu mobilities.
  PathWorkspace makeWorkspace(int numBodies, int nu) const;

  /// Fills ws: the active points, the length and the unit tension's forces.
  /// Needs the tree's positions (a force element calls it while the System
  /// realizes Position; the *OfActive functions below likewise do not check the
  /// stage).
  void findActivePoints(const MultibodyTree& tree, const State& s, PathWorkspace& ws) const;
  /// Whether locateFixed() applies: every point fixed, at least two of them.
  bool hasFixedRoute() const { return allFixed_ && getNumPoints() >= 2; }
  /// findActivePoints for such a path, from the tree's body poses, returning the
  /// length: only the segment arithmetic, nothing checked per call. ws must be
  /// this path's own (from its makeWorkspace(), which lays out what the route
  /// does not rewrite; findActivePoints keeps that layout), e.g. a force
  /// element's cache entry.
  double locateFixed(const std::vector<BodyPositionCache>& poses, PathWorkspace& ws) const;
  /// Sum of the segment lengths (Position stage). Throws std::runtime_error
  /// when fewer than two points are active.
  double calcLength(const MultibodyTree& tree, const State& s, PathWorkspace& ws) const;
  /// dL/dt (Velocity stage).
  double calcLengtheningSpeed(const MultibodyTree& tree, const State& s,
                              PathWorkspace& ws) const;
  /// Adds tension T along every segment: equal and opposite forces at each
  /// segment's ends pulling them together (Position stage).
  void addInTension(const MultibodyTree& tree, const State& s, double tension,
                    PathWorkspace& ws, ForceAccumulator& forces) const;
  /// The same three from what findActivePoints left in ws at this State's q, so
  /// one evaluation finds the geometry once: dL/dt = -(sum F_G . V_GB + sum
  /// f_B . dp_BS/dt), minus the power of the unit tension's forces.
  double calcLengthOfActive(const PathWorkspace& ws) const {
    requireTwoActive(ws);
    return ws.length;
  }
  double calcLengtheningSpeedOfActive(const MultibodyTree& tree, const State& s,
                                      const PathWorkspace& ws) const;
  /// (Inline: a muscle calls it at every evaluation.)
  void addInTensionOfActive(const MultibodyTree&, const State& s, double tension,
                            const PathWorkspace& ws, ForceAccumulator& forces) const {
    requireTwoActive(ws);
    for (int k = 0; k < ws.numUnitBodyForces; ++k) {
      const PathBodyForce& unit = ws.unitBodyForces[k];
      forces.bodyForces_G[unit.body] += tension * unit.F_G;
    }
    if (ws.numUnitMovingPointForces > 0) addInMovingPointTension(s, tension, ws, forces);
  }
  /// Generalized forces of unit tension, r = -dL/du, one per mobility, in
  /// ws.generalizedForces (Position stage).
  const Vector& calcMomentArms(const MultibodyTree& tree, const State& s,
                               PathWorkspace& ws) const;

 private:
  void requireTwoActive(const PathWorkspace& ws) const {
    if (ws.numActive < 2) throwTooFewActive(ws);
  }
  [[noreturn]] void throwTooFewActive(const PathWorkspace& ws) const;
  /// The length of the segment from point a to point b (a < b) if it is rigid, else -1.
  double rigidSegmentLength(int a, int b) const;
  void addNonRigidSegment(const MultibodyTree& tree, const State& s,
                          const std::vector<BodyPositionCache>& poses, int a, int b,
                          PathWorkspace& ws) const;
  void addUnitPull(const MultibodyTree& tree, const State& s, int i, const Vec3& r_GS,
                   const Vec3& f_G, PathWorkspace& ws) const;
  /// addInTensionOfActive's share through the moving points' own coordinates.
  void addInMovingPointTension(const State& s, double tension, const PathWorkspace& ws,
                               ForceAccumulator& forces) const;
  /// A non-rigid segment of a path of fixed points only, resolved once: its ends'
  /// bodies and locations in them, and the unit body forces their pulls join
  /// (indices into PathWorkspace::unitBodyForces, merged as addUnitPull merges
  /// them; -1 on ground).
  struct FixedSegment {
    BodyIndex bodyA, bodyB;
    Vec3 p_AS, p_BS;
    int forceA = -1, forceB = -1;
  };
  void resolveFixedSegments();
  /// What locateFixed() relies on ws to hold: every point active, the unit body
  /// forces' bodies, no moving-point forces.
  void layOutFixedWorkspace(PathWorkspace& ws) const;
  template <bool kMovesA, bool kMovesB>
  static double addFixedSegment(const FixedSegment& segment,
                                const std::vector<BodyPositionCache>& poses, PathWorkspace& ws);

  std::string name_;
  std::vector<PathPoint> points_;
  std::vector<double> rigidLengthFromPrevious_;  ///< of segment i-1 to i, or -1
  // Without conditional points every point is always active, so the segments
  // are known once: their rigid ones' total length and the others' ends.
  bool hasConditionalPoints_ = false;
  double rigidLength_ = 0;
  std::vector<std::pair<int, int>> nonRigidSegments_;
  // When every point is fixed, the same segments resolved (the common case).
  bool allFixed_ = false;
  std::vector<FixedSegment> fixedSegments_;
  std::vector<BodyIndex> fixedUnitForceBodies_;  ///< of the unit body forces, in order
};

}  // namespace sinew
