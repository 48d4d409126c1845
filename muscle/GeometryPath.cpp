#include "muscle/GeometryPath.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "engine/state/SizeCheck.h"

namespace sinew {
namespace {

/// |p_BS(b) - p_BS(a)| when both points are on one body and neither moves; else -1.
double rigidLength(const PathPoint& a, const PathPoint& b) {
  const bool rigid = a.getBody() == b.getBody() && a.getKind() != PathPoint::Kind::Moving &&
                     b.getKind() != PathPoint::Kind::Moving;
  return rigid ? (b.getFixedLocationInBody() - a.getFixedLocationInBody()).norm() : -1.0;
}

/// Point S of body B located in G: returns p_GS and sets r_GS, from B's origin.
inline Vec3 locatePoint(const Transform& X_GB, const Vec3& p_BS, Vec3& r_GS) {
  r_GS = X_GB.rotate(p_BS);
  return X_GB.p() + r_GS;
}

/// A segment from S on body A to S' on body B, located in G: its ends from their
/// bodies' origins, and the vector d from its start to its end and d's length.
struct SegmentInG {
  Vec3 r_GA, r_GB, d;
  double length;
};
inline SegmentInG locateSegment(const Transform& X_GA, const Vec3& p_AS, const Transform& X_GB,
                                const Vec3& p_BS) {
  SegmentInG g;
  const Vec3 p_GA = locatePoint(X_GA, p_AS, g.r_GA);
  g.d = locatePoint(X_GB, p_BS, g.r_GB) - p_GA;
  g.length = g.d.norm();
  return g;
}

}  // namespace

GeometryPath::GeometryPath(const MultibodyTree& tree, std::vector<PathPoint> points,
                           std::string name)
    : name_(std::move(name)), points_(std::move(points)) {
  for (const PathPoint& point : points_) {
    try {
      point.requireWithin(tree);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("GeometryPath '" + name_ + "': " + e.what());
    }
  }
  rigidLengthFromPrevious_.assign(points_.size(), -1.0);
  for (int i = 1; i < getNumPoints(); ++i) {
    const double length = rigidLength(points_[i - 1], points_[i]);
    rigidLengthFromPrevious_[i] = length;
    if (length >= 0)
      rigidLength_ += length;
    else
      nonRigidSegments_.emplace_back(i - 1, i);
  }
  for (const PathPoint& point : points_)
    hasConditionalPoints_ |= point.getKind() == PathPoint::Kind::Conditional;
  allFixed_ = std::all_of(points_.begin(), points_.end(), [](const PathPoint& point) {
    return point.getKind() == PathPoint::Kind::Fixed;
  });
  if (allFixed_) resolveFixedSegments();
}

void GeometryPath::resolveFixedSegments() {
  const auto unitForceOf = [&](BodyIndex body) {
    if (body == kGround) return -1;
    if (fixedUnitForceBodies_.empty() || fixedUnitForceBodies_.back() != body)
      fixedUnitForceBodies_.push_back(body);
    return static_cast<int>(fixedUnitForceBodies_.size()) - 1;
  };
  for (const auto& [a, b] : nonRigidSegments_) {
    FixedSegment segment{points_[a].getBody(), points_[b].getBody(),
                         points_[a].getFixedLocationInBody(), points_[b].getFixedLocationInBody()};
    segment.forceA = unitForceOf(segment.bodyA);
    segment.forceB = unitForceOf(segment.bodyB);
    fixedSegments_.push_back(segment);
  }
}

void GeometryPath::resolveCoordinates(const MultibodyTree& tree) {
  for (PathPoint& point : points_) point.resolveCoordinates(tree);
}

PathWorkspace GeometryPath::makeWorkspace(const MultibodyTree& tree) const {
  return makeWorkspace(tree.getNumBodies(), tree.nu());
}

PathWorkspace GeometryPath::makeWorkspace(int numBodies, int nu) const {
  PathWorkspace ws;
  ws.active.assign(points_.size(), -1);
  // Without conditional points every point is active at every State.
  if (!hasConditionalPoints_) {
    for (int i = 0; i < getNumPoints(); ++i) ws.active[i] = i;
    ws.numActive = getNumPoints();
  }
  // Each segment pulls at both ends: at most two entries per point.
  ws.unitBodyForces.assign(2 * points_.size(), PathBodyForce{});
  ws.unitMovingPointForces.assign(2 * points_.size(), PathMovingPointForce{});
  ws.bodyForces_G.assign(numBodies, SpatialVec::Zero());
  ws.mobilityForces = Vector::Zero(nu);
  ws.generalizedForces = Vector::Zero(nu);
  if (allFixed_) layOutFixedWorkspace(ws);
  return ws;
}

void GeometryPath::layOutFixedWorkspace(PathWorkspace& ws) const {
  ws.numActive = getNumPoints();
  ws.numUnitBodyForces = static_cast<int>(fixedUnitForceBodies_.size());
  for (int k = 0; k < ws.numUnitBodyForces; ++k)
    ws.unitBodyForces[k].body = fixedUnitForceBodies_[k];
  ws.numUnitMovingPointForces = 0;
}

void GeometryPath::findActivePoints(const MultibodyTree& tree, const State& s,
                                    PathWorkspace& ws) const {
  requireSize("GeometryPath::findActivePoints", "workspace", ws.active.size(), points_.size(),
              "make the workspace with this path's makeWorkspace()");
  const std::vector<BodyPositionCache>& poses = tree.getCache(s).position;
  if (allFixed_) {
    layOutFixedWorkspace(ws);
    locateFixed(poses, ws);
    return;
  }
  ws.numUnitBodyForces = 0;
  ws.numUnitMovingPointForces = 0;
  if (!hasConditionalPoints_) {
    ws.numActive = getNumPoints();  // ws.active lists them all since makeWorkspace()
    ws.length = rigidLength_;
    for (const auto& [a, b] : nonRigidSegments_) addNonRigidSegment(tree, s, poses, a, b, ws);
    return;
  }
  ws.numActive = 0;
  for (int i = 0; i < getNumPoints(); ++i)
    if (points_[i].isActive(s)) ws.active[ws.numActive++] = i;
  ws.length = 0;
  for (int j = 1; j < ws.numActive; ++j) {
    const int a = ws.active[j - 1], b = ws.active[j];
    const double rigid = rigidSegmentLength(a, b);
    if (rigid >= 0)
      ws.length += rigid;
    else
      addNonRigidSegment(tree, s, poses, a, b, ws);
  }
}

double GeometryPath::rigidSegmentLength(int a, int b) const {
  return b == a + 1 ? rigidLengthFromPrevious_[b] : rigidLength(points_[a], points_[b]);
}

// The pull f_G at point i (r_GS from its body's origin, in G) joins its body's
// spatial force (unless the body is ground), and a moving point's own entry.
inline void GeometryPath::addUnitPull(const MultibodyTree& tree, const State& s, int i,
                                      const Vec3& r_GS, const Vec3& f_G,
                                      PathWorkspace& ws) const {
  const PathPoint& point = points_[i];
  const BodyIndex body = point.getBody();
  if (body != kGround) {
    if (ws.numUnitBodyForces == 0 || ws.unitBodyForces[ws.numUnitBodyForces - 1].body != body) {
      PathBodyForce& added = ws.unitBodyForces[ws.numUnitBodyForces++];
      added.body = body;
      added.F_G.setZero();
    }
    SpatialVec& F_G = ws.unitBodyForces[ws.numUnitBodyForces - 1].F_G;
    F_G.head<3>() += r_GS.cross(f_G);
    F_G.tail<3>() += f_G;
  }
  if (point.getKind() == PathPoint::Kind::Moving)
    ws.unitMovingPointForces[ws.numUnitMovingPointForces++] =
        PathMovingPointForce{i, tree.expressGroundVectorInBody(s, body, f_G)};
}

// A rigid segment only adds its length (see the header). Any other is located
// in G and pulls its ends toward each other along its unit direction e.
void GeometryPath::addNonRigidSegment(const MultibodyTree& tree, const State& s,
                                      const std::vector<BodyPositionCache>& poses, int a, int b,
                                      PathWorkspace& ws) const {
  const SegmentInG g =
      locateSegment(poses[points_[a].getBody()].X_GB, points_[a].calcLocationInBody(s),
                    poses[points_[b].getBody()].X_GB, points_[b].calcLocationInBody(s));
  ws.length += g.length;
  if (g.length == 0) return;  // coincident points: no direction, no force
  const Vec3 e = g.d * (1 / g.length);  // one division, not three
  addUnitPull(tree, s, a, g.r_GA, e, ws);
  addUnitPull(tree, s, b, g.r_GB, -e, ws);
}

// One segment of an all-fixed path: adds its pulls to ws and returns its length.
// An end on ground (kMovesA or kMovesB false) has p_BS = p_GS, as ground's pose is
// the identity, and takes no pull: nothing is rotated there.
template <bool kMovesA, bool kMovesB>
inline double GeometryPath::addFixedSegment(const FixedSegment& segment,
                                            const std::vector<BodyPositionCache>& poses,
                                            PathWorkspace& ws) {
  const auto pull = [&](int k, const Vec3& r_GS, const Vec3& f_G) {
    SpatialVec& F_G = ws.unitBodyForces[k].F_G;
    F_G.head<3>() += r_GS.cross(f_G);
    F_G.tail<3>() += f_G;
  };
  Vec3 r_GA, r_GB;
  const Vec3 p_GA =
      kMovesA ? locatePoint(poses[segment.bodyA].X_GB, segment.p_AS, r_GA) : segment.p_AS;
  const Vec3 p_GB =
      kMovesB ? locatePoint(poses[segment.bodyB].X_GB, segment.p_BS, r_GB) : segment.p_BS;
  const Vec3 d = p_GB - p_GA;
  const double length = d.norm();
  if (length == 0) return 0;  // coincident points: no direction, no force
  const Vec3 e = d * (1 / length);  // one division, not three
  if constexpr (kMovesA) pull(segment.forceA, r_GA, e);
  if constexpr (kMovesB) pull(segment.forceB, r_GB, -e);
  return length;
}

// addNonRigidSegment for every segment of an all-fixed path, from its resolved
// table rather than its points.
double GeometryPath::locateFixed(const std::vector<BodyPositionCache>& poses,
                                 PathWorkspace& ws) const {
  const int numForces = static_cast<int>(fixedUnitForceBodies_.size());
  for (int k = 0; k < numForces; ++k) ws.unitBodyForces[k].F_G.setZero();
  double length = rigidLength_;
  for (const FixedSegment& segment : fixedSegments_) {
    if (segment.bodyA == kGround)
      length += addFixedSegment<false, true>(segment, poses, ws);
    else if (segment.bodyB == kGround)
      length += addFixedSegment<true, false>(segment, poses, ws);
    else
      length += addFixedSegment<true, true>(segment, poses, ws);
  }
  ws.length = length;
  return length;
}

void GeometryPath::throwTooFewActive(const PathWorkspace& ws) const {
  std::ostringstream out;
  out << "GeometryPath '" << name_ << "': a path needs at least two active points; got "
      << ws.numActive << " of " << getNumPoints() << "; check the ConditionalPathPoint ranges";
  throw std::runtime_error(out.str());
}

double GeometryPath::calcLength(const MultibodyTree& tree, const State& s,
                                PathWorkspace& ws) const {
  s.requireStage(Stage::Position, "GeometryPath::calcLength");
  findActivePoints(tree, s, ws);
  return calcLengthOfActive(ws);
}

double GeometryPath::calcLengtheningSpeed(const MultibodyTree& tree, const State& s,
                                          PathWorkspace& ws) const {
  s.requireStage(Stage::Velocity, "GeometryPath::calcLengtheningSpeed");
  findActivePoints(tree, s, ws);
  return calcLengtheningSpeedOfActive(tree, s, ws);
}

double GeometryPath::calcLengtheningSpeedOfActive(const MultibodyTree& tree, const State& s,
                                                  const PathWorkspace& ws) const {
  requireTwoActive(ws);
  const std::vector<BodyVelocityCache>& velocities = tree.getCache(s).velocity;
  double power = 0;  // of the unit tension's forces
  for (int k = 0; k < ws.numUnitBodyForces; ++k) {
    const PathBodyForce& unit = ws.unitBodyForces[k];
    power += unit.F_G.dot(velocities[unit.body].V_GB);
  }
  for (int k = 0; k < ws.numUnitMovingPointForces; ++k) {
    const PathMovingPointForce& unit = ws.unitMovingPointForces[k];
    power += unit.f_B.dot(points_[unit.point].calcVelocityInBody(s));
  }
  return -power;
}

void GeometryPath::addInTension(const MultibodyTree& tree, const State& s, double tension,
                                PathWorkspace& ws, ForceAccumulator& forces) const {
  s.requireStage(Stage::Position, "GeometryPath::addInTension");
  findActivePoints(tree, s, ws);
  addInTensionOfActive(tree, s, tension, ws, forces);
}

void GeometryPath::addInMovingPointTension(const State& s, double tension,
                                           const PathWorkspace& ws,
                                           ForceAccumulator& forces) const {
  for (int k = 0; k < ws.numUnitMovingPointForces; ++k) {
    const PathMovingPointForce& unit = ws.unitMovingPointForces[k];
    points_[unit.point].addInMovingPointForces(s, tension * unit.f_B, forces.mobilityForces);
  }
}

const Vector& GeometryPath::calcMomentArms(const MultibodyTree& tree, const State& s,
                                           PathWorkspace& ws) const {
  requireSize("GeometryPath::calcMomentArms", "workspace body forces", ws.bodyForces_G.size(),
              tree.getNumBodies(), "make the workspace with this path's makeWorkspace()");
  for (SpatialVec& F : ws.bodyForces_G) F.setZero();
  ws.mobilityForces.setZero();
  ForceAccumulator unitForces{ws.bodyForces_G, ws.mobilityForces};
  addInTension(tree, s, 1.0, ws, unitForces);
  tree.multiplyBySystemJacobianTranspose(s, ws.bodyForces_G, ws.generalizedForces);
  ws.generalizedForces += ws.mobilityForces;
  return ws.generalizedForces;
}

}  // namespace sinew
