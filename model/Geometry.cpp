#include "model/Geometry.h"

namespace sinew::model {

SurfaceProperties::SurfaceProperties() {
  addProperty(Property::makeInt("representation", 3, "1 points, 2 wire frame, 3 shaded"));
}

Appearance::Appearance() {
  visible_ = addProperty(Property::makeBool("visible", true));
  opacity_ = addProperty(Property::makeDouble("opacity", 1.0));
  color_ = addProperty(Property::makeVec3("color", Vec3(1, 1, 1)));
  const int surface = addProperty(Property::makeObject("SurfaceProperties", "SurfaceProperties",
                                                       false, {}, XmlForm::InlineObject));
  updProperty(surface).setObject(std::make_unique<SurfaceProperties>());
  updProperty(surface).setIsSet(false);
}

void Appearance::validate() const {
  requireFinite(opacity_);
  if (getOpacity() < 0 || getOpacity() > 1) failProperty("opacity", "must be within [0, 1]");
  requireFinite(color_);
}

Geometry::Geometry(std::string name) : Component(std::move(name)) {
  frame_ = addProperty(Property::makeString("socket_frame", ""));
  scale_ = addProperty(Property::makeVec3("scale_factors", Vec3(1, 1, 1)));
  appearance_ = addProperty(
      Property::makeObject("Appearance", "Appearance", false, {}, XmlForm::InlineObject));
  updProperty(appearance_).setObject(std::make_unique<Appearance>());
  updProperty(appearance_).setIsSet(false);
}

const Appearance& Geometry::getAppearance() const {
  return static_cast<const Appearance&>(getProperty(appearance_).getObject());
}
Appearance& Geometry::updAppearance() {
  updProperty(appearance_).setIsSet(true);
  return static_cast<Appearance&>(updProperty(appearance_).updObject());
}
void Geometry::validate() const { requireFinite(scale_); }

Mesh::Mesh(std::string meshFile) : ComponentBase(std::string()) {
  file_ = addProperty(Property::makeString("mesh_file", ""));
  if (!meshFile.empty()) setMeshFile(std::move(meshFile));
}

Brick::Brick() : ComponentBase(std::string()) {
  halfLengths_ = addProperty(Property::makeVec3("half_lengths", Vec3(0.1, 0.1, 0.1)));
}
Brick::Brick(const Vec3& h) : Brick() { setVec3(halfLengths_, h); }
void Brick::validate() const {
  Geometry::validate();
  requireFinite(halfLengths_);
  if (getVec3(halfLengths_).minCoeff() < 0) failProperty("half_lengths", "must be >= 0");
}

Sphere::Sphere(double radius) : ComponentBase(std::string()) {
  radius_ = addProperty(Property::makeDouble("radius", 1.0));
  if (radius != 1.0) setDouble(radius_, radius);
}
void Sphere::validate() const {
  Geometry::validate();
  requireNonNegative(radius_);
}

Cylinder::Cylinder(double radius, double halfHeight) : ComponentBase(std::string()) {
  radius_ = addProperty(Property::makeDouble("radius", 0.5));
  halfHeight_ = addProperty(Property::makeDouble("half_height", 0.5));
  if (radius != 0.5) setDouble(radius_, radius);
  if (halfHeight != 0.5) setDouble(halfHeight_, halfHeight);
}
void Cylinder::validate() const {
  Geometry::validate();
  requireNonNegative(radius_);
  requireNonNegative(halfHeight_);
}

Ellipsoid::Ellipsoid() : ComponentBase(std::string()) {
  radii_ = addProperty(Property::makeVec3("radii", Vec3(0.5, 0.5, 0.5)));
}
Ellipsoid::Ellipsoid(const Vec3& r) : Ellipsoid() { setVec3(radii_, r); }
void Ellipsoid::validate() const {
  Geometry::validate();
  requireFinite(radii_);
  if (getVec3(radii_).minCoeff() < 0) failProperty("radii", "must be >= 0");
}

FrameGeometry::FrameGeometry() : ComponentBase(std::string()) {
  displayRadius_ = addProperty(Property::makeDouble("display_radius", 0.004));
}

}  // namespace sinew::model
