#include "muscle/GeometryPath.h"

#include <sstream>
#include <stdexcept>

#include "engine/state/SizeCheck.h"

namespace sinew {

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
  ws.p_GS.assign(points_.size(), Vec3::Zero());
  ws.r_GS.assign(points_.size(), Vec3::Zero());
  ws.v_GS.assign(points_.size(), Vec3::Zero());
  ws.e_G.assign(points_.size(), Vec3::Zero());
  ws.segmentLength.assign(points_.size(), 0.0);
  ws.bodyForces_G.assign(numBodies, SpatialVec::Zero());
  ws.mobilityForces = Vector::Zero(nu);
  ws.generalizedForces = Vector::Zero(nu);
  return ws;
}

void GeometryPath::findActivePoints(const MultibodyTree& tree, const State& s,
                                    PathWorkspace& ws) const {
  requireSize("GeometryPath::findActivePoints", "workspace", ws.active.size(), points_.size(),
              "make the workspace with this path's makeWorkspace()");
  ws.numActive = 0;
  const std::vector<BodyPositionCache>& poses = tree.getCache(s).position;
  for (int i = 0; i < getNumPoints(); ++i) {
    const PathPoint& point = points_[i];
    if (!point.isActive(s)) continue;
    const Transform& X_GB = poses[point.getBody()].X_GB;
    ws.active[ws.numActive] = i;
    ws.r_GS[ws.numActive] = X_GB.rotate(point.calcLocationInBody(s));
    ws.p_GS[ws.numActive] = X_GB.p() + ws.r_GS[ws.numActive];
    ++ws.numActive;
  }
  for (int j = 1; j < ws.numActive; ++j) {
    const Vec3 d = ws.p_GS[j] - ws.p_GS[j - 1];
    const double length = d.norm();
    ws.segmentLength[j] = length;
    ws.e_G[j] = length > 0 ? Vec3(d / length) : Vec3::Zero();  // coincident: no direction
  }
}

void GeometryPath::requireTwoActive(const PathWorkspace& ws) const {
  if (ws.numActive >= 2) return;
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

double GeometryPath::calcLengthOfActive(const PathWorkspace& ws) const {
  requireTwoActive(ws);
  double length = 0;
  for (int j = 1; j < ws.numActive; ++j) length += ws.segmentLength[j];
  return length;
}

double GeometryPath::calcLengtheningSpeed(const MultibodyTree& tree, const State& s,
                                          PathWorkspace& ws) const {
  s.requireStage(Stage::Velocity, "GeometryPath::calcLengtheningSpeed");
  findActivePoints(tree, s, ws);
  return calcLengtheningSpeedOfActive(tree, s, ws);
}

double GeometryPath::calcLengtheningSpeedOfActive(const MultibodyTree& tree, const State& s,
                                                  PathWorkspace& ws) const {
  requireTwoActive(ws);
  // v_GS = station velocity + R_GB dp_BS/dt (the point moving in its body).
  const std::vector<BodyVelocityCache>& velocities = tree.getCache(s).velocity;
  for (int j = 0; j < ws.numActive; ++j) {
    const PathPoint& point = points_[ws.active[j]];
    const SpatialVec& V_GB = velocities[point.getBody()].V_GB;
    ws.v_GS[j] = V_GB.tail<3>() + V_GB.head<3>().cross(ws.r_GS[j]);
    if (point.getKind() == PathPoint::Kind::Moving)
      ws.v_GS[j] += tree.expressVectorInGround(s, point.getBody(), point.calcVelocityInBody(s));
  }
  double speed = 0;
  for (int j = 1; j < ws.numActive; ++j) speed += ws.e_G[j].dot(ws.v_GS[j] - ws.v_GS[j - 1]);
  return speed;
}

void GeometryPath::addInTension(const MultibodyTree& tree, const State& s, double tension,
                                PathWorkspace& ws, ForceAccumulator& forces) const {
  s.requireStage(Stage::Position, "GeometryPath::addInTension");
  findActivePoints(tree, s, ws);
  addInTensionOfActive(tree, s, tension, ws, forces);
}

void GeometryPath::addInTensionOfActive(const MultibodyTree& tree, const State& s,
                                        double tension, const PathWorkspace& ws,
                                        ForceAccumulator& forces) const {
  requireTwoActive(ws);
  for (int j = 1; j < ws.numActive; ++j) {
    if (ws.segmentLength[j] == 0) continue;  // coincident points: no direction, no force
    const Vec3 f_G = tension * ws.e_G[j];     // on the first end, toward the second
    const PathPoint& first = points_[ws.active[j - 1]];
    const PathPoint& second = points_[ws.active[j]];
    SpatialVec& F_first = forces.bodyForces_G[first.getBody()];
    SpatialVec& F_second = forces.bodyForces_G[second.getBody()];
    F_first.head<3>() += ws.r_GS[j - 1].cross(f_G);
    F_first.tail<3>() += f_G;
    F_second.head<3>() -= ws.r_GS[j].cross(f_G);
    F_second.tail<3>() -= f_G;
    if (first.getKind() == PathPoint::Kind::Moving)
      first.addInMovingPointForces(tree, s, f_G, forces.mobilityForces);
    if (second.getKind() == PathPoint::Kind::Moving)
      second.addInMovingPointForces(tree, s, -f_G, forces.mobilityForces);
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
