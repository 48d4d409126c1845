#pragma once
// Frames: Ground, Body and PhysicalOffsetFrame (category "Frame"; Body's own
// category is "Body", Ground's "Ground", both also "Frame").
//   every Frame          FrameGeometry (InlineObject, optional), attached_geometry
//                        (ObjectList of Geometry)
//   Body                 mass (NaN: must be given), mass_center (0 0 0),
//                        inertia (Ixx Iyy Izz Ixy Ixz Iyz about the mass center, in
//                        body axes; off-diagonals are matrix entries; 0 x 6)
//   PhysicalOffsetFrame  socket_parent (path), translation (0 0 0, in the parent),
//                        orientation (0 0 0, body-fixed X-Y-Z radians)
// A Body's WrapObjectSet and a frame's <components> are not modelled yet: a
// reader keeps them in updExtraXml().
#include <memory>

#include "engine/spatial/Inertia.h"
#include "engine/spatial/Transform.h"
#include "model/Geometry.h"

namespace sinew::model {

class Frame : public Component {
 public:
  const char* category() const override { return "Frame"; }
  bool isA(std::string_view category) const override;
  /// Appends display geometry (a Mesh, Brick, ...); returns it.
  Geometry& attachGeometry(std::unique_ptr<Geometry> geometry);
  /// Shortcut for attachGeometry(Mesh(file)).
  Mesh& addMesh(std::string meshFile);
  int getNumAttachedGeometry() const;
  const Geometry& getAttachedGeometry(int i) const;

 protected:
  explicit Frame(std::string name);
  int frameGeometry_, attachedGeometry_;
};

class Ground final : public ComponentBase<Ground, Frame> {
 public:
  Ground();
  const char* typeName() const override { return "Ground"; }
  const char* category() const override { return "Ground"; }
};

class Body final : public ComponentBase<Body, Frame> {
 public:
  Body();
  Body(std::string name, double mass, const Vec3& massCenter, const Inertia& inertiaAboutMassCenter);
  const char* typeName() const override { return "Body"; }
  const char* category() const override { return "Body"; }

  double getMass() const { return getDouble(mass_); }
  void setMass(double m) { setDouble(mass_, m); }
  const Vec3& getMassCenter() const { return getVec3(massCenter_); }
  void setMassCenter(const Vec3& c) { setVec3(massCenter_, c); }
  /// Ixx Iyy Izz Ixy Ixz Iyz about the mass center.
  const Vec6& getInertiaVector() const { return getVec6(inertia_); }
  void setInertia(const Vec6& I) { setVec6(inertia_, I); }
  void setInertia(const Inertia& I);
  /// The engine's mass properties. Tolerated like OpenSim, each with a warning
  /// appended to `warnings`: a massless body with inertia gets zero inertia;
  /// an inertia violating the triangle inequality (or not positive
  /// semi-definite) is replaced by a sphere with moments |diagonal| / sqrt(3).
  MassProperties calcMassProperties(std::vector<std::string>& warnings) const;
  /// mass finite and >= 0, mass_center and inertia finite.
  void validate() const override;

 private:
  int mass_, massCenter_, inertia_;
};

class PhysicalOffsetFrame final : public ComponentBase<PhysicalOffsetFrame, Frame> {
 public:
  PhysicalOffsetFrame();
  /// `parentPath`: "/ground", "/bodyset/femur_r", ...
  PhysicalOffsetFrame(std::string name, std::string parentPath, const Vec3& translation,
                      const Vec3& orientation);
  const char* typeName() const override { return "PhysicalOffsetFrame"; }
  const std::string& getParentPath() const { return getString(parent_); }
  void setParentPath(std::string p) { setString(parent_, std::move(p)); }
  const Vec3& getTranslation() const { return getVec3(translation_); }
  void setTranslation(const Vec3& t) { setVec3(translation_, t); }
  const Vec3& getOrientation() const { return getVec3(orientation_); }
  void setOrientation(const Vec3& o) { setVec3(orientation_, o); }
  /// The offset X_PO: R = Rx(a) Ry(b) Rz(c), p = translation.
  Transform calcOffsetTransform() const;
  void validate() const override;

 private:
  int parent_, translation_, orientation_;
};

}  // namespace sinew::model
