#pragma once
// Muscle paths (category "PathPoint" and "GeometryPath"), as OpenSim 4 writes them:
//   PathPoint             socket_parent_frame, location (0 0 0, in that frame)
//   ConditionalPathPoint  socket_parent_frame, location, socket_coordinate, range
//                         (-0.1 0.1: active while the coordinate lies in it; rad or m)
//   MovingPathPoint       socket_parent_frame, socket_x_coordinate, socket_y_coordinate,
//                         socket_z_coordinate, x_location, y_location, z_location
//                         (Functions of their coordinates; an absent one is 0)
//   PathWrap              wrap_object, method ("hybrid"), range (-1 -1)
//   GeometryPath          PathPointSet (Set), PathWrapSet (Set; wrapping is not
//                         simulated yet: a path that has wraps warns once and runs
//                         as the straight path through its points), Appearance,
//                         default_color (visual only)
// Building makes an engine path (muscle/GeometryPath.h).
#include "muscle/GeometryPath.h"
#include "model/BuildContext.h"
#include "model/Functions.h"

namespace sinew::model {

class AbstractPathPoint : public Component {
 public:
  const char* category() const override { return "PathPoint"; }
  const std::string& getParentFrame() const { return getString(parentFrame_); }
  void setParentFrame(std::string path) { setString(parentFrame_, std::move(path)); }
  void validate() const override;
  /// The engine point on the socket frame's body.
  virtual sinew::PathPoint createPoint(BuildContext& context) const = 0;

 protected:
  explicit AbstractPathPoint(std::string name);
  int parentFrame_;
};

class PathPoint final : public ComponentBase<PathPoint, AbstractPathPoint> {
 public:
  PathPoint();
  PathPoint(std::string name, std::string parentFrame, const Vec3& location);
  const char* typeName() const override { return "PathPoint"; }
  const Vec3& getLocation() const { return getVec3(location_); }
  void setLocation(const Vec3& p) { setVec3(location_, p); }
  void validate() const override;
  sinew::PathPoint createPoint(BuildContext& context) const override;

 private:
  int location_;
};

class ConditionalPathPoint final : public ComponentBase<ConditionalPathPoint, AbstractPathPoint> {
 public:
  ConditionalPathPoint();
  ConditionalPathPoint(std::string name, std::string parentFrame, const Vec3& location,
                       std::string coordinate, double rangeMin, double rangeMax);
  const char* typeName() const override { return "ConditionalPathPoint"; }
  void validate() const override;
  sinew::PathPoint createPoint(BuildContext& context) const override;

 private:
  int location_, coordinate_, range_;
};

class MovingPathPoint final : public ComponentBase<MovingPathPoint, AbstractPathPoint> {
 public:
  MovingPathPoint();
  MovingPathPoint(std::string name, std::string parentFrame);
  const char* typeName() const override { return "MovingPathPoint"; }
  /// Component `axis` (0, 1, 2) of the location as `function` of `coordinate`.
  void setLocationFunction(int axis, std::string coordinate,
                           std::unique_ptr<FunctionComponent> function);
  void validate() const override;
  sinew::PathPoint createPoint(BuildContext& context) const override;

 private:
  int coordinates_[3], functions_[3];
};

/// A wrap of the path over a wrap object (kept and written back; not simulated yet).
class PathWrap final : public ComponentBase<PathWrap> {
 public:
  PathWrap();
  const char* typeName() const override { return "PathWrap"; }
  const char* category() const override { return "PathWrap"; }

 private:
  int wrapObject_, method_, range_;
};

class GeometryPath final : public ComponentBase<GeometryPath> {
 public:
  GeometryPath();
  const char* typeName() const override { return "GeometryPath"; }
  const char* category() const override { return "GeometryPath"; }
  int getNumPathPoints() const { return getProperty(points_).getListSize(); }
  const AbstractPathPoint& getPathPoint(int i) const;
  /// Appends a point (OpenSim's appendNewPathPoint takes a name, a frame and a location).
  AbstractPathPoint& appendPathPoint(std::unique_ptr<AbstractPathPoint> point);
  PathPoint& appendNewPathPoint(std::string name, std::string parentFrame, const Vec3& location);
  int getNumPathWraps() const { return getProperty(wraps_).getListSize(); }
  void validate() const override;
  /// The engine path; warns once through `context` when the path has wraps.
  sinew::GeometryPath createPath(BuildContext& context, const Component& owner) const;

 private:
  int points_, wraps_, appearance_, defaultColor_;
};

}  // namespace sinew::model
