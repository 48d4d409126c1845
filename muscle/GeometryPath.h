#pragma once
// A muscle path: an ordered list of points on bodies, of which those active at
// the State form a polyline. Length L is the sum of the segment lengths; a
// tension T pulls each segment's two ends together. The generalized force of
// the tension is f = -T dL/dq, so the moment arms are r = -dL/dq = the
// generalized forces of unit tension (qdot = u on the path's coordinates).
//
// The path is immutable; per-evaluation data lives in a PathWorkspace made
// once by makeWorkspace(), so no evaluation allocates.
#include <vector>

#include "engine/system/ForceElement.h"
#include "muscle/PathPoint.h"

namespace sinew {

struct PathWorkspace {
  std::vector<int> active;           ///< indices of the active points, in order
  int numActive = 0;
  std::vector<Vec3> p_GS;            ///< active point locations, in G
  std::vector<Vec3> r_GS;            ///< each from its body's origin: R_GB p_BS
  std::vector<Vec3> v_GS;            ///< active point velocities, in G
  std::vector<Vec3> e_G;             ///< unit direction of segment j (points j-1 to j); 0 if degenerate
  std::vector<double> segmentLength; ///< |p_GS[j] - p_GS[j-1]|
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

  /// Fills ws.active, ws.numActive, ws.p_GS, ws.r_GS and the segments' lengths and
  /// unit directions. Needs the tree's positions (a
  /// force element calls it while the System realizes Position; the *OfActive
  /// functions below likewise do not check the stage).
  void findActivePoints(const MultibodyTree& tree, const State& s, PathWorkspace& ws) const;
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
  /// The same three on the active points ws already holds (findActivePoints at
  /// this State's q), so one evaluation finds them once.
  double calcLengthOfActive(const PathWorkspace& ws) const;
  double calcLengtheningSpeedOfActive(const MultibodyTree& tree, const State& s,
                                      PathWorkspace& ws) const;
  void addInTensionOfActive(const MultibodyTree& tree, const State& s, double tension,
                            const PathWorkspace& ws, ForceAccumulator& forces) const;
  /// Generalized forces of unit tension, r = -dL/du, one per mobility, in
  /// ws.generalizedForces (Position stage).
  const Vector& calcMomentArms(const MultibodyTree& tree, const State& s,
                               PathWorkspace& ws) const;

 private:
  void requireTwoActive(const PathWorkspace& ws) const;

  std::string name_;
  std::vector<PathPoint> points_;
};

}  // namespace sinew
