#pragma once
// A point of a muscle path, fixed on one body. Three kinds (OpenSim's names):
//   fixed        location p_BS constant in the body;
//   conditional  p_BS constant, the point is active only while its coordinate
//                lies in [rangeMin, rangeMax] (ConditionalPathPoint);
//   moving       each component of p_BS is a function of a coordinate, or
//                constant where no function is given (MovingPathPoint).
#include <array>
#include <memory>
#include <string>

#include "engine/math/Function.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {

/// A scalar coordinate of the tree: its q slot and u slot, with qdot = u.
struct PathCoordinate {
  BodyIndex body;
  int which = -1;  ///< among the body's mobilizer's coordinates
  int q = -1;      ///< q and u slots: valid once the tree is finalized (see resolve)
  int u = -1;
  /// Coordinate `which` of body b's mobilizer; throws std::invalid_argument
  /// when it is out of range or the mobilizer's qdot is not u (quaternions).
  static PathCoordinate of(const MultibodyTree& tree, BodyIndex b, int which);
  /// Recomputes q and u from the finalized tree (a path made while the tree was
  /// being built, as Model::initSystem does, calls it when the System is built).
  void resolve(const MultibodyTree& tree) { *this = of(tree, body, which); }
};

class PathPoint {
 public:
  enum class Kind { Fixed, Conditional, Moving };

  static PathPoint fixed(std::string name, BodyIndex body, const Vec3& p_BS);
  /// Throws std::invalid_argument unless rangeMin <= rangeMax.
  static PathPoint conditional(std::string name, BodyIndex body, const Vec3& p_BS,
                               PathCoordinate coordinate, double rangeMin, double rangeMax);
  /// Component k of p_BS is functions[k](coordinates[k]) where functions[k] is
  /// given (a one-argument function), otherwise p_BS[k].
  static PathPoint moving(std::string name, BodyIndex body, const Vec3& p_BS,
                          std::array<std::unique_ptr<Function>, 3> functions,
                          std::array<PathCoordinate, 3> coordinates);

  PathPoint(const PathPoint& other);
  PathPoint& operator=(const PathPoint& other);
  PathPoint(PathPoint&&) noexcept = default;
  PathPoint& operator=(PathPoint&&) noexcept = default;

  const std::string& getName() const { return name_; }
  Kind getKind() const { return kind_; }
  BodyIndex getBody() const { return body_; }

  /// Throws std::invalid_argument naming the point unless its body and every
  /// coordinate it uses belong to the tree.
  void requireWithin(const MultibodyTree& tree) const;
  /// The q and u slots of its coordinates, from the finalized tree.
  void resolveCoordinates(const MultibodyTree& tree);

  /// Whether the point is part of the path at this q (Time stage or later).
  bool isActive(const State& s) const {
    if (kind_ != Kind::Conditional) return true;
    const double q = s.getQ()[rangeCoordinate_.q];
    return rangeMin_ <= q && q <= rangeMax_;
  }
  /// p_BS of a fixed or conditional point (of a moving one, the components
  /// that no function gives).
  const Vec3& getFixedLocationInBody() const { return p_BS_; }
  /// Location in the body frame (Time stage or later).
  Vec3 calcLocationInBody(const State& s) const {
    return kind_ == Kind::Moving ? calcMovingLocation(s) : p_BS_;
  }
  /// d p_BS / dt in the body frame (Velocity stage); zero unless moving.
  Vec3 calcVelocityInBody(const State& s) const;
  /// Adds to f the mobility forces of a force f_B (expressed in the body) applied
  /// at this point that come from the point moving in its body: f_u += f_B . dp_BS/dq.
  void addInMovingPointForces(const State& s, const Vec3& f_B, Vector& mobilityForces) const;

 private:
  PathPoint(std::string name, Kind kind, BodyIndex body, const Vec3& p_BS);
  double componentSlope(int k, const State& s) const;
  Vec3 calcMovingLocation(const State& s) const;

  std::string name_;
  Kind kind_;
  BodyIndex body_;
  Vec3 p_BS_;
  PathCoordinate rangeCoordinate_;
  double rangeMin_ = 0, rangeMax_ = 0;
  std::array<std::unique_ptr<Function>, 3> functions_;
  std::array<PathCoordinate, 3> functionCoordinates_;
};

}  // namespace sinew
