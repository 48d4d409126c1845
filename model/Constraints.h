#pragma once
// Constraints (category "Constraint"). Every one has isEnforced (true).
//   WeldConstraint               socket_frame1, socket_frame2, frames (ObjectList of
//                                PhysicalOffsetFrame)                  -> engine Weld
//   PointConstraint              socket_body_1, socket_body_2, location_body_1,
//                                location_body_2 (0 0 0)               -> engine Ball
//   PointOnLineConstraint        socket_line_body, socket_follower_body,
//                                line_direction_vec (0 0 0: must be given),
//                                point_on_line, point_on_follower     -> engine PointOnLine
//   ConstantDistanceConstraint   socket_body_1, socket_body_2, location_body_1,
//                                location_body_2, constant_distance (0: must be > 0)
//                                                                      -> engine Rod
//   CoordinateCouplerConstraint  coupled_coordinates_function (Object, Function),
//                                independent_coordinate_names, dependent_coordinate_name,
//                                scale_factor (1): q_dep = scale_factor f(q_indep)
//                                                                      -> engine CoordinateCoupler
// Locations are in the socket frame's axes (converted to the body's).
#include "model/BuildContext.h"
#include "model/Functions.h"

namespace sinew::model {

class Constraint : public Component {
 public:
  const char* category() const override { return "Constraint"; }
  bool getIsEnforced() const { return getBool(isEnforced_); }
  void setIsEnforced(bool e) { setBool(isEnforced_, e); }
  /// Adds the engine constraint (enabled by default when isEnforced).
  virtual void addToSystem(BuildContext& context, const std::string& engineName) const = 0;

 protected:
  explicit Constraint(std::string name);
  int isEnforced_;
};

class WeldConstraint final : public ComponentBase<WeldConstraint, Constraint> {
 public:
  WeldConstraint();
  WeldConstraint(std::string name, std::string frame1Path, std::string frame2Path);
  /// With offset frames "<name>_frame1/2" located in the two frames.
  WeldConstraint(std::string name, std::string frame1Path, const Transform& X_1F,
                 std::string frame2Path, const Transform& X_2M);
  const char* typeName() const override { return "WeldConstraint"; }
  void validate() const override;
  void addToSystem(BuildContext& context, const std::string& engineName) const override;

 private:
  int frame1_, frame2_, frames_;
};

/// PointConstraint and ConstantDistanceConstraint share these properties.
class TwoBodyPointsConstraint : public Constraint {
 public:
  const std::string& getBody1Path() const { return getString(body1_); }
  const std::string& getBody2Path() const { return getString(body2_); }
  const Vec3& getLocation1() const { return getVec3(location1_); }
  const Vec3& getLocation2() const { return getVec3(location2_); }

 protected:
  TwoBodyPointsConstraint(std::string name, std::string body1, const Vec3& p1, std::string body2,
                          const Vec3& p2);
  void validateSockets() const;
  int body1_, body2_, location1_, location2_;
};

class PointConstraint final : public ComponentBase<PointConstraint, TwoBodyPointsConstraint> {
 public:
  PointConstraint() : ComponentBase({}, {}, Vec3::Zero(), {}, Vec3::Zero()) {}
  PointConstraint(std::string name, std::string body1, const Vec3& p1, std::string body2, const Vec3& p2)
      : ComponentBase(std::move(name), std::move(body1), p1, std::move(body2), p2) {}
  const char* typeName() const override { return "PointConstraint"; }
  void validate() const override;
  void addToSystem(BuildContext& context, const std::string& engineName) const override;
};

class ConstantDistanceConstraint final
    : public ComponentBase<ConstantDistanceConstraint, TwoBodyPointsConstraint> {
 public:
  ConstantDistanceConstraint();
  ConstantDistanceConstraint(std::string name, std::string body1, const Vec3& p1,
                             std::string body2, const Vec3& p2, double distance);
  const char* typeName() const override { return "ConstantDistanceConstraint"; }
  double getConstantDistance() const { return getDouble(distance_); }
  void setConstantDistance(double d) { setDouble(distance_, d); }
  void validate() const override;
  void addToSystem(BuildContext& context, const std::string& engineName) const override;

 private:
  int distance_;
};

class PointOnLineConstraint final : public ComponentBase<PointOnLineConstraint, Constraint> {
 public:
  PointOnLineConstraint();
  /// OpenSim's argument order: line body, direction, point on line, follower, point.
  PointOnLineConstraint(std::string name, std::string lineBody, const Vec3& lineDirection,
                        const Vec3& pointOnLine, std::string followerBody,
                        const Vec3& pointOnFollower);
  const char* typeName() const override { return "PointOnLineConstraint"; }
  void validate() const override;
  void addToSystem(BuildContext& context, const std::string& engineName) const override;

 private:
  int lineBody_, followerBody_, direction_, pointOnLine_, pointOnFollower_;
};

class CoordinateCouplerConstraint final : public ComponentBase<CoordinateCouplerConstraint, Constraint> {
 public:
  CoordinateCouplerConstraint();
  CoordinateCouplerConstraint(std::string name, std::vector<std::string> independent,
                              std::string dependent, std::unique_ptr<FunctionComponent> f,
                              double scaleFactor = 1.0);
  const char* typeName() const override { return "CoordinateCouplerConstraint"; }
  void setFunction(std::unique_ptr<FunctionComponent> f);
  void validate() const override;
  void addToSystem(BuildContext& context, const std::string& engineName) const override;

 private:
  int function_, independent_, dependent_, scale_;
};

}  // namespace sinew::model
