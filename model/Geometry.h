#pragma once
// Display geometry, kept for the round trip (visual only; nothing is simulated).
//   SurfaceProperties   representation (3)
//   Appearance          visible (true), opacity (1), color (1 1 1),
//                       SurfaceProperties (InlineObject)
//   every Geometry      socket_frame, scale_factors (1 1 1), Appearance (InlineObject)
//   Mesh                mesh_file ("")
//   Brick               half_lengths (0.1 0.1 0.1)
//   Sphere              radius (1)
//   Cylinder            radius (0.5), half_height (0.5)
//   Ellipsoid           radii (0.5 0.5 0.5)
//   FrameGeometry       display_radius (0.004)
#include "model/Component.h"

namespace sinew::model {

class SurfaceProperties final : public ComponentBase<SurfaceProperties> {
 public:
  SurfaceProperties();
  const char* typeName() const override { return "SurfaceProperties"; }
  const char* category() const override { return "SurfaceProperties"; }
};

class Appearance final : public ComponentBase<Appearance> {
 public:
  Appearance();
  const char* typeName() const override { return "Appearance"; }
  const char* category() const override { return "Appearance"; }
  const Vec3& getColor() const { return getVec3(color_); }
  void setColor(const Vec3& rgb) { setVec3(color_, rgb); }
  double getOpacity() const { return getDouble(opacity_); }
  void setOpacity(double o) { setDouble(opacity_, o); }
  bool getVisible() const { return getBool(visible_); }
  void setVisible(bool v) { setBool(visible_, v); }
  void validate() const override;

 private:
  int visible_, opacity_, color_;
};

class Geometry : public Component {
 public:
  const char* category() const override { return "Geometry"; }
  const std::string& getFrame() const { return getString(frame_); }
  void setFrame(std::string path) { setString(frame_, std::move(path)); }
  const Vec3& getScaleFactors() const { return getVec3(scale_); }
  void setScaleFactors(const Vec3& s) { setVec3(scale_, s); }
  const Appearance& getAppearance() const;
  Appearance& updAppearance();
  void setColor(const Vec3& rgb) { updAppearance().setColor(rgb); }
  void validate() const override;

 protected:
  explicit Geometry(std::string name);
  int frame_, scale_, appearance_;
};

class Mesh final : public ComponentBase<Mesh, Geometry> {
 public:
  explicit Mesh(std::string meshFile = {});
  const char* typeName() const override { return "Mesh"; }
  const std::string& getMeshFile() const { return getString(file_); }
  void setMeshFile(std::string f) { setString(file_, std::move(f)); }

 private:
  int file_;
};

class Brick final : public ComponentBase<Brick, Geometry> {
 public:
  Brick();
  explicit Brick(const Vec3& halfLengths);
  const char* typeName() const override { return "Brick"; }
  void validate() const override;

 private:
  int halfLengths_;
};

class Sphere final : public ComponentBase<Sphere, Geometry> {
 public:
  explicit Sphere(double radius = 1.0);
  const char* typeName() const override { return "Sphere"; }
  void validate() const override;

 private:
  int radius_;
};

class Cylinder final : public ComponentBase<Cylinder, Geometry> {
 public:
  explicit Cylinder(double radius = 0.5, double halfHeight = 0.5);
  const char* typeName() const override { return "Cylinder"; }
  void validate() const override;

 private:
  int radius_, halfHeight_;
};

class Ellipsoid final : public ComponentBase<Ellipsoid, Geometry> {
 public:
  Ellipsoid();
  explicit Ellipsoid(const Vec3& radii);
  const char* typeName() const override { return "Ellipsoid"; }
  void validate() const override;

 private:
  int radii_;
};

class FrameGeometry final : public ComponentBase<FrameGeometry, Geometry> {
 public:
  FrameGeometry();
  const char* typeName() const override { return "FrameGeometry"; }

 private:
  int displayRadius_;
};

}  // namespace sinew::model
