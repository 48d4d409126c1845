#include "model/ComponentRegistry.h"

#include <stdexcept>

#include "model/Model.h"
#include "model/analyses/Actuation.h"
#include "model/analyses/BodyKinematics.h"
#include "model/analyses/ForceReporter.h"
#include "model/analyses/Kinematics.h"
#include "model/analyses/MuscleAnalysis.h"
#include "model/analyses/PointKinematics.h"
#include "model/Muscles.h"

namespace sinew::model {

ComponentRegistry ComponentRegistry::standard() {
  ComponentRegistry r;
  // Model and frames
  r.add<Model>();
  r.add<Ground>();
  r.add<Body>();
  r.add<PhysicalOffsetFrame>();
  r.add<Marker>();
  // Joints
  r.add<WeldJoint>();
  r.add<PinJoint>();
  r.add<SliderJoint>();
  r.add<UniversalJoint>();
  r.add<PlanarJoint>();
  r.add<GimbalJoint>();
  r.add<BallJoint>();
  r.add<FreeJoint>();
  r.add<EllipsoidJoint>();
  r.add<CustomJoint>();
  r.add<SpatialTransform>();
  r.add<TransformAxis>();
  r.add<Coordinate>();
  // Constraints
  r.add<WeldConstraint>();
  r.add<PointConstraint>();
  r.add<PointOnLineConstraint>();
  r.add<ConstantDistanceConstraint>();
  r.add<CoordinateCouplerConstraint>();
  // Forces and actuators
  r.add<PointToPointSpring>();
  r.add<SpringGeneralizedForce>();
  r.add<BushingForce>();
  r.add<CoordinateLimitForce>();
  r.add<PrescribedForce>();
  r.add<ExternalForce>();
  r.add<ElasticFoundationForce>();
  r.add<ElasticFoundationContactParameters>();
  r.add<HuntCrossleyForce>();
  r.add<HuntCrossleyContactParameters>();
  r.add<ContactHalfSpace>();
  r.add<ContactSphere>();
  r.add<ContactMesh>();
  r.add<CoordinateActuator>();
  r.add<PointActuator>();
  r.add<TorqueActuator>();
  // Controllers and controls
  r.add<PrescribedController>();
  r.add<ControlSetController>();
  r.add<ControlSet>();
  r.add<ControlLinear>();
  r.add<ControlLinearNode>();
  // Muscles and their paths
  r.add<Thelen2003Muscle>();
  r.add<Thelen2003Muscle_Deprecated>();
  r.add<GeometryPath>();
  r.add<PathPoint>();
  r.add<ConditionalPathPoint>();
  r.add<MovingPathPoint>();
  r.add<PathWrap>();
  // Functions
  r.add<Constant>();
  r.add<LinearFunction>();
  r.add<PolynomialFunction>();
  r.add<PiecewiseLinearFunction>();
  r.add<PiecewiseConstantFunction>();
  r.add<SimmSpline>();
  r.add<NaturalCubicSpline>();
  r.add<GCVSpline>();
  r.add<StepFunction>();
  r.add<Sine>();
  r.add<MultiplierFunction>();
  // Analyses (setup files' AnalysisSet; never part of a model file)
  r.add<Kinematics>();
  r.add<BodyKinematics>();
  r.add<PointKinematics>();
  r.add<Actuation>();
  r.add<ForceReporter>();
  r.add<MuscleAnalysis>();
  // Display geometry
  r.add<Appearance>();
  r.add<SurfaceProperties>();
  r.add<Mesh>();
  r.add<Brick>();
  r.add<Sphere>();
  r.add<Cylinder>();
  r.add<Ellipsoid>();
  r.add<FrameGeometry>();
  return r;
}

void ComponentRegistry::add(const std::string& typeName, Factory factory) {
  if (!factory) throw std::invalid_argument("ComponentRegistry::add: null factory for '" + typeName + "'");
  if (contains(typeName))
    throw std::invalid_argument("ComponentRegistry::add: type '" + typeName + "' is already registered");
  const std::string made = factory()->typeName();
  if (made != typeName)
    throw std::invalid_argument("ComponentRegistry::add: the factory for '" + typeName +
                                "' makes a '" + made + "'");
  factories_.emplace(typeName, std::move(factory));
}

bool ComponentRegistry::contains(std::string_view typeName) const {
  return factories_.find(typeName) != factories_.end();
}

std::unique_ptr<Component> ComponentRegistry::tryCreate(std::string_view typeName) const {
  const auto it = factories_.find(typeName);
  return it == factories_.end() ? nullptr : it->second();
}

std::unique_ptr<Component> ComponentRegistry::create(std::string_view typeName) const {
  if (auto c = tryCreate(typeName)) return c;
  std::string known;
  for (const auto& [name, factory] : factories_) known += (known.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown component type '" + std::string(typeName) + "'; known types: " + known);
}

std::vector<std::string> ComponentRegistry::getTypeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

}  // namespace sinew::model
