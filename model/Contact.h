#pragma once
// Contact geometry (category "ContactGeometry", in the model's ContactGeometrySet)
// and the two contact forces that use it (OpenSim 4's names and properties).
//   ContactGeometry   socket_frame, location (0 0 0), orientation (0 0 0, body-fixed
//                     X-Y-Z angles in rad), Appearance (optional, visual only):
//                     the geometry's frame G sits at X_FG in the socket frame F.
//   ContactHalfSpace  the region x > 0 of G (its surface is the plane x = 0).
//   ContactSphere     radius (> 0), centred on G's origin.
//   ContactMesh       filename (.obj, .stl or .vtp; closed and outward-oriented,
//                     contact/ContactTriangleMesh.h checks it): a relative name is
//                     looked up beside the model file it was read from (osim reader),
//                     then in the working directory. Or setMesh() from memory.
//   ElasticFoundationForce  contact_parameters (Set
//                     ElasticFoundationForce::ContactParametersSet of
//                     ElasticFoundationForce::ContactParameters), transition_velocity
//                     (0.01 m/s).
//   HuntCrossleyForce the same with HuntCrossleyForce::ContactParameters.
//   ContactParameters geometry (names in the ContactGeometrySet), stiffness,
//                     dissipation, static_friction, dynamic_friction,
//                     viscous_friction (0, each >= 0 and finite).
// The engine elements (contact/ElasticFoundationForce.h, contact/HuntCrossleyForce.h)
// give the formulas. A geometry may appear in one parameter set of a force only.
// ForceReporter columns (OpenSim 4's): per geometry listed, in order,
//   <force>.<frame>.force.X|Y|Z, <force>.<frame>.torque.X|Y|Z: the total spatial
//   force of this contact element on the geometry's body, about the body origin, in
//   ground (<frame> the socket frame's name).
// With ForceReporter's include_contact_points (a Sinew property, false by default so
// the files line up with OpenSim's), each contact force also reports, per geometry,
//   <force>.<frame>.point.X|Y|Z: its contact point in ground (the normal-force-weighted
//   mean of the points where its springs or point contacts act; NaN when none do).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "contact/ContactGeometry.h"
#include "model/Forces.h"

namespace sinew {
class ContactTriangleMesh;
}

namespace sinew::model {

class ContactGeometry : public Component {
 public:
  const char* category() const override { return "ContactGeometry"; }
  const std::string& getFramePath() const { return getString(frame_); }
  void setFramePath(std::string path) { setString(frame_, std::move(path)); }
  const Vec3& getLocation() const { return getVec3(location_); }
  void setLocation(const Vec3& p_FG) { setVec3(location_, p_FG); }
  const Vec3& getOrientation() const { return getVec3(orientation_); }
  void setOrientation(const Vec3& bodyFixedXYZ) { setVec3(orientation_, bodyFixedXYZ); }
  /// X_FG: the geometry's frame in its socket frame.
  Transform calcTransformInFrame() const;
  /// The last segment of the socket path: the name ForceReporter labels use.
  std::string getFrameName() const;
  void validate() const override;

  /// The engine geometry on its body (Model::initSystem(); throws naming this
  /// component for a frame that does not resolve or a mesh that cannot be read).
  using EngineShape = sinew::ContactShape;
  virtual EngineShape createEngineShape(const BuildContext& context) const = 0;

 protected:
  ContactGeometry(std::string name, std::string framePath, const Vec3& location, const Vec3& orientation);
  FrameOnBody resolveBody(const BuildContext& context) const;

 private:
  int frame_, location_, orientation_, appearance_;
};

class ContactHalfSpace final : public ComponentBase<ContactHalfSpace, ContactGeometry> {
 public:
  ContactHalfSpace();
  ContactHalfSpace(std::string name, std::string framePath, const Vec3& location = Vec3::Zero(),
                   const Vec3& orientation = Vec3::Zero());
  const char* typeName() const override { return "ContactHalfSpace"; }
  EngineShape createEngineShape(const BuildContext& context) const override;
};

class ContactSphere final : public ComponentBase<ContactSphere, ContactGeometry> {
 public:
  ContactSphere();
  ContactSphere(std::string name, std::string framePath, double radius,
                const Vec3& location = Vec3::Zero(), const Vec3& orientation = Vec3::Zero());
  const char* typeName() const override { return "ContactSphere"; }
  double getRadius() const { return getDouble(radius_); }
  void setRadius(double r) { setDouble(radius_, r); }
  void validate() const override;
  EngineShape createEngineShape(const BuildContext& context) const override;

 private:
  int radius_;
};

class ContactMesh final : public ComponentBase<ContactMesh, ContactGeometry> {
 public:
  ContactMesh();
  ContactMesh(std::string name, std::string framePath, std::string filename,
              const Vec3& location = Vec3::Zero(), const Vec3& orientation = Vec3::Zero());
  const char* typeName() const override { return "ContactMesh"; }
  const std::string& getFilename() const { return getString(filename_); }
  void setFilename(std::string f) { setString(filename_, std::move(f)); }
  /// Where a relative filename is looked up first (the osim reader sets the model
  /// file's folder); then the working directory.
  void setSearchDirectory(std::filesystem::path directory) { directory_ = std::move(directory); }
  /// The file the filename names now (beside the search directory when it is there).
  std::filesystem::path resolveFilename() const;
  /// Reads and checks the mesh now (initSystem() does it when needed); throws
  /// std::invalid_argument naming this component and the file.
  const std::shared_ptr<const ContactTriangleMesh>& loadMesh() const;
  /// Uses this mesh instead of the file (the filename is then only a label).
  void setMesh(std::shared_ptr<const ContactTriangleMesh> mesh);
  void validate() const override;
  EngineShape createEngineShape(const BuildContext& context) const override;

 private:
  /// setMesh() gave the mesh: it has no file.
  bool hasGivenMesh() const { return mesh_ && meshFile_.empty(); }
  int filename_;
  std::filesystem::path directory_;
  // The mesh read last and the file it came from, or the mesh given and no file
  // (immutable, shared by copies).
  mutable std::shared_ptr<const ContactTriangleMesh> mesh_;
  mutable std::filesystem::path meshFile_;
};

/// One group of geometries sharing a material (OpenSim's ContactParameters).
class ContactParameters : public Component {
 public:
  const char* category() const override { return "ContactParameters"; }
  const std::vector<std::string>& getGeometry() const { return getStringList(geometry_); }
  void setGeometry(std::vector<std::string> names) { setStringList(geometry_, std::move(names)); }
  void addGeometry(const std::string& name);
  ContactMaterial getMaterial() const;
  void setMaterial(const ContactMaterial& m);
  void validate() const override;

 protected:
  ContactParameters();

 private:
  int geometry_, stiffness_, dissipation_, staticFriction_, dynamicFriction_, viscousFriction_;
};

class ElasticFoundationContactParameters final
    : public ComponentBase<ElasticFoundationContactParameters, ContactParameters> {
 public:
  ElasticFoundationContactParameters() = default;
  ElasticFoundationContactParameters(std::vector<std::string> geometry, const ContactMaterial& m);
  const char* typeName() const override { return "ElasticFoundationForce::ContactParameters"; }
};

class HuntCrossleyContactParameters final
    : public ComponentBase<HuntCrossleyContactParameters, ContactParameters> {
 public:
  HuntCrossleyContactParameters() = default;
  HuntCrossleyContactParameters(std::vector<std::string> geometry, const ContactMaterial& m);
  const char* typeName() const override { return "HuntCrossleyForce::ContactParameters"; }
};

/// What the two contact forces share: parameter sets, the transition velocity,
/// geometry lookup and the reporting.
class ContactForce : public Force {
 public:
  double getTransitionVelocity() const { return getDouble(transitionVelocity_); }
  void setTransitionVelocity(double v) { setDouble(transitionVelocity_, v); }
  int getNumContactParameters() const { return getProperty(parameters_).getListSize(); }
  const ContactParameters& getContactParameters(int i) const;
  ContactParameters& updContactParameters(int i);
  /// Every geometry name of every parameter set, in order.
  std::vector<std::string> getGeometryNames() const;
  void validate() const override;

  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;
  /// ForceReporter's include_contact_points columns (see the top of this file).
  std::vector<std::string> getContactPointLabels() const;
  void getContactPointValues(const State& s, std::vector<double>& appendTo) const;

 protected:
  ContactForce(const char* parametersSetType);
  int addParameters(std::unique_ptr<ContactParameters> p);
  /// Each listed geometry with its material and its model component, resolved.
  struct ResolvedGeometry {
    const ContactGeometry* geometry;
    ContactGeometry::EngineShape shape;
    ContactMaterial material;
  };
  std::vector<ResolvedGeometry> resolveGeometries(const BuildContext& context) const;
  /// The reports of the bound element (Dynamics stage).
  virtual const std::vector<ContactPairReport>& reports(const State& s) const = 0;
  /// Kept at build time for the reporting: each listed geometry's frame name and body.
  void recordReportedBodies(const std::vector<ResolvedGeometry>& geometries) const;
  /// Adds the engine element (sinew::ElasticFoundationForce or HuntCrossleyForce)
  /// with every listed geometry; errors name this force.
  template <class Element>
  void addElement(BuildContext& context) const;

 private:
  struct ReportedBody {
    std::string frameName;
    BodyIndex body;
  };
  struct Reported {
    bool built = false;
    std::vector<ReportedBody> bodies;
  };
  const std::vector<ReportedBody>& reportedBodies(const char* caller) const;
  int parameters_, transitionVelocity_;
  mutable NotCopied<Reported> reported_;
};

class ElasticFoundationForce final : public ComponentBase<ElasticFoundationForce, ContactForce> {
 public:
  ElasticFoundationForce();
  explicit ElasticFoundationForce(std::string name);
  const char* typeName() const override { return "ElasticFoundationForce"; }
  /// Adds a parameter set: these geometries take this material (only meshes carry
  /// springs; half-spaces and spheres only need to be listed).
  void addContactParameters(std::vector<std::string> geometry, const ContactMaterial& m);
  void addToSystem(BuildContext& context) const override;

 private:
  const std::vector<ContactPairReport>& reports(const State& s) const override;
};

class HuntCrossleyForce final : public ComponentBase<HuntCrossleyForce, ContactForce> {
 public:
  HuntCrossleyForce();
  explicit HuntCrossleyForce(std::string name);
  const char* typeName() const override { return "HuntCrossleyForce"; }
  void addContactParameters(std::vector<std::string> geometry, const ContactMaterial& m);
  void addToSystem(BuildContext& context) const override;

 private:
  const std::vector<ContactPairReport>& reports(const State& s) const override;
};

}  // namespace sinew::model
