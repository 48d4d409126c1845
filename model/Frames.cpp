#include "model/Frames.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace sinew::model {

// Frame ---------------------------------------------------------------------------------
Frame::Frame(std::string name) : Component(std::move(name)) {
  frameGeometry_ = addProperty(Property::makeObject("FrameGeometry", "Geometry", true,
                                                    "Visual of the frame's axes",
                                                    XmlForm::InlineObject));
  attachedGeometry_ = addProperty(Property::makeObjectList("attached_geometry", "Geometry",
                                                           "Display geometry attached to the frame"));
}

bool Frame::isA(std::string_view c) const { return c == "Frame" || c == category(); }

Geometry& Frame::attachGeometry(std::unique_ptr<Geometry> geometry) {
  return static_cast<Geometry&>(updProperty(attachedGeometry_).appendToList(std::move(geometry)));
}
Mesh& Frame::addMesh(std::string meshFile) {
  auto mesh = std::make_unique<Mesh>(std::move(meshFile));
  mesh->setName(getName() + "_geom_" + std::to_string(getNumAttachedGeometry() + 1));
  return static_cast<Mesh&>(attachGeometry(std::move(mesh)));
}
int Frame::getNumAttachedGeometry() const { return getProperty(attachedGeometry_).getListSize(); }
const Geometry& Frame::getAttachedGeometry(int i) const {
  return static_cast<const Geometry&>(getProperty(attachedGeometry_).getListItem(i));
}

Ground::Ground() : ComponentBase(std::string("ground")) {}

// Body -----------------------------------------------------------------------------------
Body::Body() : ComponentBase(std::string()) {
  mass_ = addProperty(Property::makeDouble("mass", std::numeric_limits<double>::quiet_NaN(),
                                           "The mass of the body (kg)"));
  massCenter_ = addProperty(Property::makeVec3("mass_center", Vec3::Zero(),
                                               "The location of the mass center in the body frame"));
  inertia_ = addProperty(Property::makeVec6("inertia", Vec6::Zero(),
                                            "Ixx Iyy Izz Ixy Ixz Iyz about the mass center"));
}

Body::Body(std::string name, double mass, const Vec3& massCenter, const Inertia& I) : Body() {
  setName(std::move(name));
  setMass(mass);
  setMassCenter(massCenter);
  setInertia(I);
}

void Body::setInertia(const Inertia& I) {
  Vec6 v;
  v << I.moments(), I.products();
  setInertia(v);
}

void Body::validate() const {
  if (std::isnan(getMass())) failProperty("mass", "mass must be given");
  requireFinite(mass_);
  if (getMass() < 0) failProperty("mass", "mass must be >= 0");
  requireFinite(massCenter_);
  requireFinite(inertia_);
}

MassProperties Body::calcMassProperties(std::vector<std::string>& warnings) const {
  validate();
  const Vec6& v = getInertiaVector();
  Mat33 I;
  I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  if (getMass() == 0 && I.cwiseAbs().maxCoeff() > 0) {
    warnings.push_back(describe() + ": massless body with nonzero inertia; using zero inertia");
    return MassProperties(0.0, getMassCenter(), Inertia());
  }
  try {
    return MassProperties(getMass(), getMassCenter(), Inertia::fromMatrix(I, "property 'inertia'"));
  } catch (const std::invalid_argument& e) {
    const double moment = I.diagonal().norm() / std::sqrt(3.0);
    std::ostringstream out;
    out << describe() << ": " << e.what() << "; using a sphere of moment " << moment;
    warnings.push_back(out.str());
    return MassProperties(getMass(), getMassCenter(), Inertia(moment, moment, moment));
  }
}

// PhysicalOffsetFrame ---------------------------------------------------------------------
PhysicalOffsetFrame::PhysicalOffsetFrame() : ComponentBase(std::string()) {
  parent_ = addProperty(Property::makeString("socket_parent", "", "Path to the parent frame"));
  translation_ = addProperty(Property::makeVec3("translation", Vec3::Zero(),
                                                "Offset of the origin in the parent (m)"));
  orientation_ = addProperty(Property::makeVec3("orientation", Vec3::Zero(),
                                                "Body-fixed X-Y-Z rotation from the parent (rad)"));
}

PhysicalOffsetFrame::PhysicalOffsetFrame(std::string name, std::string parentPath,
                                         const Vec3& translation, const Vec3& orientation)
    : PhysicalOffsetFrame() {
  setName(std::move(name));
  setParentPath(std::move(parentPath));
  setTranslation(translation);
  setOrientation(orientation);
}

Transform PhysicalOffsetFrame::calcOffsetTransform() const {
  return Transform(Rotation::bodyFixedXYZ(getOrientation()), getTranslation());
}

void PhysicalOffsetFrame::validate() const {
  if (getParentPath().empty()) failProperty("socket_parent", "no parent frame given");
  requireFinite(translation_);
  requireFinite(orientation_);
}

}  // namespace sinew::model
