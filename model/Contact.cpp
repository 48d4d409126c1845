#include "model/Contact.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "contact/ContactTriangleMesh.h"
#include "contact/ElasticFoundationForce.h"
#include "contact/HuntCrossleyForce.h"
#include "model/ForceRecords.h"
#include "model/Model.h"

namespace sinew::model {

using records::appendVec3;
using records::appendXYZ;

// ContactGeometry ------------------------------------------------------------------------------
ContactGeometry::ContactGeometry(std::string name, std::string framePath, const Vec3& location,
                                 const Vec3& orientation)
    : Component(std::move(name)) {
  frame_ = addProperty(Property::makeString("socket_frame", std::move(framePath),
                                            "The frame to which this geometry is attached"));
  location_ = addProperty(Property::makeVec3("location", location,
                                             "Location of the geometry's centre in the frame (m)"));
  orientation_ = addProperty(Property::makeVec3(
      "orientation", orientation, "Orientation in the frame (body-fixed X-Y-Z angles, rad)"));
  appearance_ = addProperty(
      Property::makeObject("Appearance", "Appearance", true, {}, XmlForm::InlineObject));
  if (!getFramePath().empty()) updProperty(frame_).setIsSet(true);
}

Transform ContactGeometry::calcTransformInFrame() const {
  return Transform(Rotation::bodyFixedXYZ(getOrientation()), getLocation());
}

std::string ContactGeometry::getFrameName() const { return records::frameName(getFramePath()); }

void ContactGeometry::validate() const {
  if (getFramePath().empty()) failProperty("socket_frame", "no frame given");
  requireFinite(location_);
  requireFinite(orientation_);
}

FrameOnBody ContactGeometry::resolveBody(const BuildContext& context) const {
  const FrameOnBody frame = context.resolveFrame(*this, "socket_frame", getFramePath());
  return {frame.body, frame.X_BF * calcTransformInFrame()};
}

ContactHalfSpace::ContactHalfSpace() : ComponentBase(std::string(), std::string(), Vec3::Zero(), Vec3::Zero()) {}
ContactHalfSpace::ContactHalfSpace(std::string name, std::string framePath, const Vec3& location,
                                   const Vec3& orientation)
    : ComponentBase(std::move(name), std::move(framePath), location, orientation) {}
ContactGeometry::EngineShape ContactHalfSpace::createEngineShape(const BuildContext& context) const {
  const FrameOnBody placed = resolveBody(context);
  return sinew::ContactHalfSpace(placed.body, placed.X_BF, getName());
}

ContactSphere::ContactSphere() : ComponentBase(std::string(), std::string(), Vec3::Zero(), Vec3::Zero()) {
  radius_ = addProperty(Property::makeDouble("radius", 0.0, "m"));
}
ContactSphere::ContactSphere(std::string name, std::string framePath, double radius,
                             const Vec3& location, const Vec3& orientation)
    : ContactSphere() {
  setName(std::move(name));
  setFramePath(std::move(framePath));
  setLocation(location);
  setOrientation(orientation);
  setRadius(radius);
}
void ContactSphere::validate() const {
  ContactGeometry::validate();
  requireFinite(radius_);
  requirePositive(radius_);
}
ContactGeometry::EngineShape ContactSphere::createEngineShape(const BuildContext& context) const {
  const FrameOnBody placed = resolveBody(context);
  return sinew::ContactSphere(placed.body, placed.X_BF, getRadius(), getName());
}

ContactMesh::ContactMesh() : ComponentBase(std::string(), std::string(), Vec3::Zero(), Vec3::Zero()) {
  filename_ = addProperty(Property::makeString(
      "filename", "", "Path to the mesh file (.obj, .stl, .vtp); closed and water-tight"));
}
ContactMesh::ContactMesh(std::string name, std::string framePath, std::string filename,
                         const Vec3& location, const Vec3& orientation)
    : ContactMesh() {
  setName(std::move(name));
  setFramePath(std::move(framePath));
  setLocation(location);
  setOrientation(orientation);
  setFilename(std::move(filename));
}

std::filesystem::path ContactMesh::resolveFilename() const {
  const std::filesystem::path given(getFilename());
  if (given.is_absolute() || directory_.empty()) return given;
  const std::filesystem::path beside = directory_ / given;
  return std::filesystem::exists(beside) ? beside : given;
}

const std::shared_ptr<const ContactTriangleMesh>& ContactMesh::loadMesh() const {
  if (hasGivenMesh()) return mesh_;
  if (getFilename().empty()) failProperty("filename", "no mesh file given");
  const std::filesystem::path file = resolveFilename();
  if (mesh_ && file == meshFile_) return mesh_;
  if (!std::filesystem::exists(file)) {
    const bool searched = !directory_.empty() && !std::filesystem::path(getFilename()).is_absolute();
    failProperty("filename", searched ? "the file is found neither in '" + directory_.string() +
                                            "' (the model file's folder) nor in the working directory"
                                      : std::string("the file does not exist"));
  }
  try {
    mesh_ = ContactTriangleMesh::fromFile(file);
  } catch (const std::exception& e) {
    fail(std::string("cannot use mesh file '") + file.string() + "': " + e.what());
  }
  meshFile_ = file;
  return mesh_;
}

void ContactMesh::setMesh(std::shared_ptr<const ContactTriangleMesh> mesh) {
  if (!mesh) fail("setMesh: null mesh");
  mesh_ = std::move(mesh);
  meshFile_.clear();
}

void ContactMesh::validate() const {
  ContactGeometry::validate();
  if (!hasGivenMesh() && getFilename().empty()) failProperty("filename", "no mesh file given");
}

ContactGeometry::EngineShape ContactMesh::createEngineShape(const BuildContext& context) const {
  const FrameOnBody placed = resolveBody(context);
  return sinew::ContactMesh(placed.body, placed.X_BF, loadMesh(), getName());
}

// ContactParameters -----------------------------------------------------------------------------
ContactParameters::ContactParameters() : Component(std::string()) {
  geometry_ = addProperty(Property::makeStringList(
      "geometry", {}, "Names of geometry objects affected by these parameters"));
  stiffness_ = addProperty(Property::makeDouble("stiffness", 0.0));
  dissipation_ = addProperty(Property::makeDouble("dissipation", 0.0));
  staticFriction_ = addProperty(Property::makeDouble("static_friction", 0.0));
  dynamicFriction_ = addProperty(Property::makeDouble("dynamic_friction", 0.0));
  viscousFriction_ = addProperty(Property::makeDouble("viscous_friction", 0.0));
}

void ContactParameters::addGeometry(const std::string& name) {
  std::vector<std::string> names = getGeometry();
  names.push_back(name);
  setGeometry(std::move(names));
}

ContactMaterial ContactParameters::getMaterial() const {
  return {getDouble(stiffness_), getDouble(dissipation_), getDouble(staticFriction_),
          getDouble(dynamicFriction_), getDouble(viscousFriction_)};
}

void ContactParameters::setMaterial(const ContactMaterial& m) {
  setDouble(stiffness_, m.stiffness);
  setDouble(dissipation_, m.dissipation);
  setDouble(staticFriction_, m.staticFriction);
  setDouble(dynamicFriction_, m.dynamicFriction);
  setDouble(viscousFriction_, m.viscousFriction);
}

void ContactParameters::validate() const {
  for (int p : {stiffness_, dissipation_, staticFriction_, dynamicFriction_, viscousFriction_}) {
    requireFinite(p);
    requireNonNegative(p);
  }
}

ElasticFoundationContactParameters::ElasticFoundationContactParameters(std::vector<std::string> geometry,
                                                                       const ContactMaterial& m) {
  setGeometry(std::move(geometry));
  setMaterial(m);
}
HuntCrossleyContactParameters::HuntCrossleyContactParameters(std::vector<std::string> geometry,
                                                             const ContactMaterial& m) {
  setGeometry(std::move(geometry));
  setMaterial(m);
}

// ContactForce -----------------------------------------------------------------------------------
ContactForce::ContactForce(const char* parametersSetType) : Force(std::string()) {
  parameters_ = addProperty(Property::makeObjectList("contact_parameters", "ContactParameters",
                                                     "Material properties", parametersSetType));
  transitionVelocity_ = addProperty(Property::makeDouble(
      "transition_velocity", 0.01, "Slip speed at which static friction peaks (m/s)"));
}

const ContactParameters& ContactForce::getContactParameters(int i) const {
  return static_cast<const ContactParameters&>(getProperty(parameters_).getListItem(i));
}
ContactParameters& ContactForce::updContactParameters(int i) {
  return static_cast<ContactParameters&>(updProperty(parameters_).updListItem(i));
}

int ContactForce::addParameters(std::unique_ptr<ContactParameters> p) {
  updProperty(parameters_).appendToList(std::move(p));
  return getNumContactParameters() - 1;
}

std::vector<std::string> ContactForce::getGeometryNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < getNumContactParameters(); ++i)
    for (const std::string& g : getContactParameters(i).getGeometry()) names.push_back(g);
  return names;
}

void ContactForce::validate() const {
  requireFinite(transitionVelocity_);
  requirePositive(transitionVelocity_);
  std::set<std::string> seen;
  for (const std::string& g : getGeometryNames())
    if (!seen.insert(g).second)
      failProperty("contact_parameters", "geometry '" + g + "' is listed twice; a geometry "
                                         "takes one set of contact parameters");
}

std::vector<ContactForce::ResolvedGeometry> ContactForce::resolveGeometries(
    const BuildContext& context) const {
  std::vector<ResolvedGeometry> resolved;
  for (int i = 0; i < getNumContactParameters(); ++i) {
    const ContactParameters& p = getContactParameters(i);
    for (const std::string& name : p.getGeometry()) {
      const ContactGeometry* g = context.model().findContactGeometry(name);
      if (!g)
        failProperty("contact_parameters",
                     "geometry '" + name + "' is not in the model's ContactGeometrySet" +
                         context.model().listContactGeometryNames());
      resolved.push_back({g, g->createEngineShape(context), p.getMaterial()});
    }
  }
  return resolved;
}

const std::vector<ContactForce::ReportedBody>& ContactForce::reportedBodies(const char* caller) const {
  if (!reported_.value.built)
    throw std::logic_error(describe() + "::" + caller +
                           ": its geometries are known once the model is built; call "
                           "Model::initSystem() first");
  return reported_.value.bodies;
}

void ContactForce::recordReportedBodies(const std::vector<ResolvedGeometry>& geometries) const {
  Reported r;
  r.built = true;
  for (const ResolvedGeometry& g : geometries)
    r.bodies.push_back({g.geometry->getFrameName(), sinew::bodyOf(g.shape)});
  reported_.value = std::move(r);
}

std::vector<std::string> ContactForce::getRecordLabels() const {
  std::vector<std::string> labels;
  for (const ReportedBody& b : reportedBodies("getRecordLabels"))
    for (const char* quantity : {".force.", ".torque."})
      appendXYZ(labels, getName() + "." + b.frameName + quantity);
  return labels;
}

void ContactForce::getRecordValues(const State& s, std::vector<double>& values) const {
  const std::vector<ContactPairReport>& pairs = reports(s);
  for (const ReportedBody& b : reportedBodies("getRecordValues")) {
    SpatialVec F_G = SpatialVec::Zero();
    for (const ContactPairReport& r : pairs) {
      if (r.body1 == b.body) F_G += r.F_G1;
      if (r.body2 == b.body) F_G += r.F_G2;
    }
    appendVec3(values, F_G.tail<3>());
    appendVec3(values, F_G.head<3>());
  }
}

std::vector<std::string> ContactForce::getContactPointLabels() const {
  std::vector<std::string> labels;
  for (const ReportedBody& b : reportedBodies("getContactPointLabels"))
    appendXYZ(labels, getName() + "." + b.frameName + ".point.");
  return labels;
}

void ContactForce::getContactPointValues(const State& s, std::vector<double>& values) const {
  const std::vector<ContactPairReport>& pairs = reports(s);
  for (const ReportedBody& b : reportedBodies("getContactPointValues")) {
    double normalForce = 0;
    Vec3 weighted = Vec3::Zero();
    for (const ContactPairReport& r : pairs) {
      if ((r.body1 == b.body || r.body2 == b.body) && r.normalForce > 0) {
        normalForce += r.normalForce;
        weighted += r.normalForce * r.p_GP;
      }
    }
    appendVec3(values, normalForce > 0 ? Vec3(weighted / normalForce)
                                       : Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  }
}

namespace {

// Only meshes carry elastic-foundation springs: the others take no material.
void addShape(sinew::ElasticFoundationForce& element, ContactGeometry::EngineShape& shape,
              const ContactMaterial& material) {
  if (auto* mesh = std::get_if<sinew::ContactMesh>(&shape)) element.addMesh(std::move(*mesh), material);
  else if (auto* half = std::get_if<sinew::ContactHalfSpace>(&shape)) element.addHalfSpace(std::move(*half));
  else element.addSphere(std::get<sinew::ContactSphere>(std::move(shape)));
}

void addShape(sinew::HuntCrossleyForce& element, ContactGeometry::EngineShape& shape,
              const ContactMaterial& material) {
  if (auto* mesh = std::get_if<sinew::ContactMesh>(&shape)) element.addMesh(std::move(*mesh), material);
  else if (auto* half = std::get_if<sinew::ContactHalfSpace>(&shape)) element.addHalfSpace(std::move(*half), material);
  else element.addSphere(std::get<sinew::ContactSphere>(std::move(shape)), material);
}

}  // namespace

template <class Element>
void ContactForce::addElement(BuildContext& context) const {
  auto& element = context.system().addForce<Element>(getName(), getTransitionVelocity());
  try {
    std::vector<ResolvedGeometry> geometries = resolveGeometries(context);
    recordReportedBodies(geometries);
    for (ResolvedGeometry& g : geometries) addShape(element, g.shape, g.material);
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).starts_with(describe())) throw;  // already names this force
    fail(e.what());
  }
  context.recordElement(*this, element);
}

// ElasticFoundationForce ----------------------------------------------------------------------
ElasticFoundationForce::ElasticFoundationForce()
    : ComponentBase("ElasticFoundationForce::ContactParametersSet") {}
ElasticFoundationForce::ElasticFoundationForce(std::string name) : ElasticFoundationForce() {
  setName(std::move(name));
}
void ElasticFoundationForce::addContactParameters(std::vector<std::string> geometry,
                                                  const ContactMaterial& m) {
  addParameters(std::make_unique<ElasticFoundationContactParameters>(std::move(geometry), m));
}

void ElasticFoundationForce::addToSystem(BuildContext& context) const {
  addElement<sinew::ElasticFoundationForce>(context);
}

const std::vector<ContactPairReport>& ElasticFoundationForce::reports(const State& s) const {
  return boundElement<sinew::ElasticFoundationForce>("getRecordValues", s).getPairReports(s);
}

// HuntCrossleyForce ---------------------------------------------------------------------------
HuntCrossleyForce::HuntCrossleyForce() : ComponentBase("HuntCrossleyForce::ContactParametersSet") {}
HuntCrossleyForce::HuntCrossleyForce(std::string name) : HuntCrossleyForce() { setName(std::move(name)); }
void HuntCrossleyForce::addContactParameters(std::vector<std::string> geometry, const ContactMaterial& m) {
  addParameters(std::make_unique<HuntCrossleyContactParameters>(std::move(geometry), m));
}

void HuntCrossleyForce::addToSystem(BuildContext& context) const {
  addElement<sinew::HuntCrossleyForce>(context);
}

const std::vector<ContactPairReport>& HuntCrossleyForce::reports(const State& s) const {
  return boundElement<sinew::HuntCrossleyForce>("getRecordValues", s).getPairReports(s);
}

}  // namespace sinew::model
