#include "muscle/PathPoint.h"

#include <sstream>
#include <stdexcept>

namespace sinew {

PathCoordinate PathCoordinate::of(const MultibodyTree& tree, BodyIndex b, int which) {
  const Body& body = tree.getBody(b);
  if (body.nq != body.nu || which < 0 || which >= body.nq) {
    std::ostringstream out;
    out << "PathCoordinate: body '" << body.name << "' has no scalar coordinate " << which
        << "; got nq = " << body.nq << ", nu = " << body.nu
        << ", expected an index below nq with nq = nu";
    throw std::invalid_argument(out.str());
  }
  return {b, which, body.qStart + which, body.uStart + which};
}

PathPoint::PathPoint(std::string name, Kind kind, BodyIndex body, const Vec3& p_BS)
    : name_(std::move(name)), kind_(kind), body_(body), p_BS_(p_BS) {}

PathPoint::PathPoint(const PathPoint& other)
    : name_(other.name_), kind_(other.kind_), body_(other.body_), p_BS_(other.p_BS_),
      rangeCoordinate_(other.rangeCoordinate_), rangeMin_(other.rangeMin_),
      rangeMax_(other.rangeMax_), functionCoordinates_(other.functionCoordinates_) {
  for (int k = 0; k < 3; ++k)
    if (other.functions_[k]) functions_[k] = other.functions_[k]->clone();
}

PathPoint& PathPoint::operator=(const PathPoint& other) {
  if (this != &other) *this = PathPoint(other);
  return *this;
}

PathPoint PathPoint::fixed(std::string name, BodyIndex body, const Vec3& p_BS) {
  return PathPoint(std::move(name), Kind::Fixed, body, p_BS);
}

PathPoint PathPoint::conditional(std::string name, BodyIndex body, const Vec3& p_BS,
                                 PathCoordinate coordinate, double rangeMin, double rangeMax) {
  if (!(rangeMin <= rangeMax)) {
    std::ostringstream out;
    out << "ConditionalPathPoint '" << name << "': range must satisfy min <= max; got "
        << rangeMin << " " << rangeMax;
    throw std::invalid_argument(out.str());
  }
  PathPoint point(std::move(name), Kind::Conditional, body, p_BS);
  point.rangeCoordinate_ = coordinate;
  point.rangeMin_ = rangeMin;
  point.rangeMax_ = rangeMax;
  return point;
}

PathPoint PathPoint::moving(std::string name, BodyIndex body, const Vec3& p_BS,
                            std::array<std::unique_ptr<Function>, 3> functions,
                            std::array<PathCoordinate, 3> coordinates) {
  for (int k = 0; k < 3; ++k) {
    if (functions[k] && functions[k]->argumentSize() != 1) {
      std::ostringstream out;
      out << "MovingPathPoint '" << name << "': location function " << "xyz"[k]
          << " must take one argument; got " << functions[k]->argumentSize();
      throw std::invalid_argument(out.str());
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (functions[k] && (coordinates[k].q < 0 || coordinates[k].u < 0)) {
      std::ostringstream out;
      out << "MovingPathPoint '" << name << "': location function " << "xyz"[k]
          << " has no coordinate; give one with PathCoordinate::of()";
      throw std::invalid_argument(out.str());
    }
  }
  PathPoint point(std::move(name), Kind::Moving, body, p_BS);
  point.functions_ = std::move(functions);
  point.functionCoordinates_ = coordinates;
  return point;
}

void PathPoint::requireWithin(const MultibodyTree& tree) const {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("path point '" + name_ + "': " + what +
                                " is not in the tree; build the path on the tree it moves with");
  };
  if (body_ < 0 || body_ >= tree.getNumBodies())
    fail("body " + std::to_string(int(body_)) + " of " + std::to_string(tree.getNumBodies()));
  const auto check = [&](const PathCoordinate& c) {
    if (c.body < 0 || c.body >= tree.getNumBodies() || c.which < 0 ||
        c.which >= tree.getBody(c.body).nq)
      fail("coordinate " + std::to_string(c.which) + " of body " + std::to_string(int(c.body)));
  };
  if (kind_ == Kind::Conditional) check(rangeCoordinate_);
  for (int k = 0; k < 3; ++k)
    if (functions_[k]) check(functionCoordinates_[k]);
}

void PathPoint::resolveCoordinates(const MultibodyTree& tree) {
  if (kind_ == Kind::Conditional) rangeCoordinate_.resolve(tree);
  for (int k = 0; k < 3; ++k)
    if (functions_[k]) functionCoordinates_[k].resolve(tree);
}

Vec3 PathPoint::calcMovingLocation(const State& s) const {
  Vec3 p = p_BS_;
  for (int k = 0; k < 3; ++k) {
    if (!functions_[k]) continue;
    const double x[1] = {s.getQ()[functionCoordinates_[k].q]};
    p[k] = functions_[k]->calcValue(x);
  }
  return p;
}

double PathPoint::componentSlope(int k, const State& s) const {
  if (!functions_[k]) return 0;
  const double x[1] = {s.getQ()[functionCoordinates_[k].q]};
  const int first[1] = {0};
  return functions_[k]->calcDerivative(first, x);
}

Vec3 PathPoint::calcVelocityInBody(const State& s) const {
  Vec3 v = Vec3::Zero();
  if (kind_ != Kind::Moving) return v;
  for (int k = 0; k < 3; ++k)
    if (functions_[k]) v[k] = componentSlope(k, s) * s.getQDot()[functionCoordinates_[k].q];
  return v;
}

void PathPoint::addInMovingPointForces(const State& s, const Vec3& f_B,
                                       Vector& mobilityForces) const {
  if (kind_ != Kind::Moving) return;
  for (int k = 0; k < 3; ++k)
    if (functions_[k]) mobilityForces[functionCoordinates_[k].u] += f_B[k] * componentSlope(k, s);
}

}  // namespace sinew
