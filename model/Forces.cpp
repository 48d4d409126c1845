#include "model/Forces.h"

#include <cmath>
#include <stdexcept>

#include "engine/forces/TwoPointLinearSpring.h"
#include "engine/math/GCVSpline.h"
#include "engine/math/PiecewiseLinearFunction.h"
#include "model/ForceElements.h"
#include "model/ForceRecords.h"
#include "model/Frames.h"
#include "model/Model.h"

namespace sinew::model {
namespace {

constexpr double kDegree = M_PI / 180.0;

/// A coordinate whose rate is its speed (so a mobility force does work tau u).
const CoordinateSlot& requireRateCoordinate(BuildContext& context, const Component& owner,
                                            const char* property, const std::string& name) {
  const CoordinateSlot& slot = context.findCoordinate(owner, property, name);
  if (!slot.qDotIsU)
    owner.failProperty(property, "the coordinate's speed is an angular velocity, not its rate "
                                 "(Ball, Free or Ellipsoid rotation); use a BushingForce instead");
  return slot;
}

void requireSocket(const Component& c, int property, const char* what = "no frame given") {
  if (c.getProperty(property).getString().empty()) c.failProperty(c.getProperty(property).getName(), what);
}

using records::appendVec3;
using records::appendXYZ;
using records::frameName;

}  // namespace

Force::Force(std::string name) : Component(std::move(name)) {
  appliesForce_ = addProperty(Property::makeBool("appliesForce", true, "Whether the force is applied"));
}

void Force::getRecordValues(const State&, std::vector<double>&) const {}

const Force::ElementBinding& Force::requireElements(const char* caller, const State& s, Stage stage) const {
  const ElementBinding& b = elements_.value;
  if (!b.build)
    throw std::logic_error(describe() + "::" + caller + ": not part of a built model; call Model::initSystem() first");
  try {  // names the force only on failure: the check runs at every recorded step
    b.build->requireCurrent(caller, s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(describe() + ": " + e.what());
  } catch (const std::logic_error& e) {
    throw std::logic_error(describe() + ": " + e.what());
  }
  b.build->system->realize(s, stage);
  return b;
}

const ForceElement& Force::requireElement(const char* caller, const State& s, int i) const {
  const ElementBinding& b = requireElements(caller, s);
  if (i < 0 || i >= static_cast<int>(b.elements.size()))
    throw std::logic_error(describe() + "::" + caller + ": no engine element " + std::to_string(i) +
                           " in this build (it has " + std::to_string(b.elements.size()) +
                           "; appliesForce is " + (getAppliesForce() ? "true" : "false") + ")");
  return *b.elements[size_t(i)];
}

// PointToPointSpring -------------------------------------------------------------------------------
PointToPointSpring::PointToPointSpring() : ComponentBase(std::string()) {
  body1_ = addProperty(Property::makeString("socket_body1", ""));
  body2_ = addProperty(Property::makeString("socket_body2", ""));
  point1_ = addProperty(Property::makeVec3("point1", Vec3::Zero(), "Point on body 1 (m)"));
  point2_ = addProperty(Property::makeVec3("point2", Vec3::Zero(), "Point on body 2 (m)"));
  stiffness_ = addProperty(Property::makeDouble("stiffness", 1.0, "N/m"));
  restLength_ = addProperty(Property::makeDouble("rest_length", 0.0, "m"));
}
PointToPointSpring::PointToPointSpring(std::string name, std::string body1, const Vec3& point1,
                                       std::string body2, const Vec3& point2, double stiffness,
                                       double restLength)
    : PointToPointSpring() {
  setName(std::move(name));
  setString(body1_, std::move(body1));
  setString(body2_, std::move(body2));
  setVec3(point1_, point1);
  setVec3(point2_, point2);
  setDouble(stiffness_, stiffness);
  setDouble(restLength_, restLength);
}
void PointToPointSpring::validate() const {
  requireSocket(*this, body1_);
  requireSocket(*this, body2_);
  requireFinite(point1_);
  requireFinite(point2_);
  requireNonNegative(stiffness_);
  requireNonNegative(restLength_);
}
void PointToPointSpring::addToSystem(BuildContext& context) const {
  const FrameOnBody b1 = context.resolveFrame(*this, "socket_body1");
  const FrameOnBody b2 = context.resolveFrame(*this, "socket_body2");
  context.recordElement(*this, context.system().addForce<TwoPointLinearSpring>(
                                   b1.body, Vec3(b1.X_BF * getVec3(point1_)), b2.body,
                                   Vec3(b2.X_BF * getVec3(point2_)), getDouble(stiffness_),
                                   getDouble(restLength_), getName()));
}
std::vector<std::string> PointToPointSpring::getRecordLabels() const {
  std::vector<std::string> labels;
  for (int body : {body1_, body2_}) {
    const std::string prefix = getName() + "." + frameName(getString(body)) + ".";
    appendXYZ(labels, prefix + "force.");
    appendXYZ(labels, prefix + "point.");
  }
  return labels;
}
void PointToPointSpring::getRecordValues(const State& s, std::vector<double>& values) const {
  const auto& spring = boundElement<TwoPointLinearSpring>("getRecordValues", s);
  const MultibodyTree& tree = requireElements("getRecordValues", s).build->system->getTree();
  const Vec3 p1_G = tree.findStationLocationInGround(s, spring.getBody1(), spring.getStation1());
  const Vec3 p2_G = tree.findStationLocationInGround(s, spring.getBody2(), spring.getStation2());
  const Vec3 d = p2_G - p1_G;
  const double length = d.norm();
  // The force on body 1 pulls it toward body 2 when stretched (TwoPointLinearSpring).
  Vec3 f1 = length > 0 ? Vec3(spring.getStiffness() * (length - spring.getRestLength()) * d / length)
                       : Vec3::Zero();
  Vec3 f2 = -f1;
  if (spring.getBody1() == spring.getBody2()) f1 = f2 = Vec3::Zero();  // the net on one body
  appendVec3(values, f1);
  appendVec3(values, p1_G);
  appendVec3(values, f2);
  appendVec3(values, p2_G);
}

// SpringGeneralizedForce ---------------------------------------------------------------------------
SpringGeneralizedForce::SpringGeneralizedForce(std::string coordinate) : ComponentBase(std::string()) {
  coordinate_ = addProperty(Property::makeString("coordinate", ""));
  stiffness_ = addProperty(Property::makeDouble("stiffness", 0.0));
  restLength_ = addProperty(Property::makeDouble("rest_length", 0.0));
  viscosity_ = addProperty(Property::makeDouble("viscosity", 0.0));
  if (!coordinate.empty()) setString(coordinate_, std::move(coordinate));
}
void SpringGeneralizedForce::validate() const {
  requireSocket(*this, coordinate_, "no coordinate given");
  requireFinite(stiffness_);
  requireFinite(restLength_);
  requireFinite(viscosity_);
}
void SpringGeneralizedForce::addToSystem(BuildContext& context) const {
  const CoordinateSlot& slot = requireRateCoordinate(context, *this, "coordinate", getString(coordinate_));
  context.recordElement(*this, context.system().addForce<GeneralizedSpringElement>(
                                   getName(), MobilitySlot{slot.body, slot.whichQ}, getDouble(stiffness_),
                                   getDouble(restLength_), getDouble(viscosity_)));
}
std::vector<std::string> SpringGeneralizedForce::getRecordLabels() const { return {getName() + "_Force"}; }
void SpringGeneralizedForce::getRecordValues(const State& s, std::vector<double>& values) const {
  const auto& e = boundElement<GeneralizedSpringElement>("getRecordValues", s);
  values.push_back(e.calcGeneralizedForce(requireElements("getRecordValues", s).build->system->getTree(), s));
}

// BushingForce --------------------------------------------------------------------------------------
BushingForce::BushingForce() : ComponentBase(std::string()) {
  frame1_ = addProperty(Property::makeString("socket_frame1", ""));
  frame2_ = addProperty(Property::makeString("socket_frame2", ""));
  frames_ = addProperty(Property::makeObjectList("frames", "Frame"));
  rotK_ = addProperty(Property::makeVec3("rotational_stiffness", Vec3::Zero(), "N m/rad"));
  transK_ = addProperty(Property::makeVec3("translational_stiffness", Vec3::Zero(), "N/m"));
  rotC_ = addProperty(Property::makeVec3("rotational_damping", Vec3::Zero(), "N m s/rad"));
  transC_ = addProperty(Property::makeVec3("translational_damping", Vec3::Zero(), "N s/m"));
}
BushingForce::BushingForce(std::string name, std::string frame1, std::string frame2, const Vec3& rotK,
                           const Vec3& transK, const Vec3& rotC, const Vec3& transC)
    : BushingForce() {
  setName(std::move(name));
  setString(frame1_, std::move(frame1));
  setString(frame2_, std::move(frame2));
  setVec3(rotK_, rotK);
  setVec3(transK_, transK);
  setVec3(rotC_, rotC);
  setVec3(transC_, transC);
}
void BushingForce::validate() const {
  requireSocket(*this, frame1_);
  requireSocket(*this, frame2_);
  for (int p : {rotK_, transK_, rotC_, transC_}) {
    requireFinite(p);
    if (getVec3(p).minCoeff() < 0) failProperty(getProperty(p).getName(), "must be >= 0");
  }
}
void BushingForce::addToSystem(BuildContext& context) const {
  const FrameOnBody f1 = context.resolveFrame(*this, "socket_frame1", &getProperty(frames_));
  const FrameOnBody f2 = context.resolveFrame(*this, "socket_frame2", &getProperty(frames_));
  context.recordElement(*this, context.system().addForce<BushingElement>(
      getName(), f1.body, f1.X_BF, f2.body, f2.X_BF,
      BushingElement::Parameters{getVec3(rotK_), getVec3(transK_), getVec3(rotC_), getVec3(transC_)}));
}
std::vector<std::string> BushingForce::getRecordLabels() const {
  std::vector<std::string> labels;
  for (int frame : {frame1_, frame2_}) {
    const std::string prefix = getName() + "." + frameName(getString(frame)) + ".";
    appendXYZ(labels, prefix + "force.");
    appendXYZ(labels, prefix + "torque.");
  }
  return labels;
}
void BushingForce::getRecordValues(const State& s, std::vector<double>& values) const {
  const auto& e = boundElement<BushingElement>("getRecordValues", s);
  SpatialVec F1, F2;
  e.calcBodyForces(requireElements("getRecordValues", s).build->system->getTree(), s, F1, F2);
  for (const SpatialVec* F : {&F1, &F2}) {
    appendVec3(values, F->tail<3>());
    appendVec3(values, F->head<3>());
  }
}

// CoordinateLimitForce --------------------------------------------------------------------------------
CoordinateLimitForce::CoordinateLimitForce() : ComponentBase(std::string()) {
  coordinate_ = addProperty(Property::makeString("coordinate", ""));
  upperK_ = addProperty(Property::makeDouble("upper_stiffness", 1.0, "N m/deg or N/m"));
  upper_ = addProperty(Property::makeDouble("upper_limit", 0.0, "deg or m"));
  lowerK_ = addProperty(Property::makeDouble("lower_stiffness", 1.0, "N m/deg or N/m"));
  lower_ = addProperty(Property::makeDouble("lower_limit", 0.0, "deg or m"));
  damping_ = addProperty(Property::makeDouble("damping", 0.001, "N m s/deg or N s/m"));
  transition_ = addProperty(Property::makeDouble("transition", 0.1, "deg or m"));
  dissipation_ = addProperty(Property::makeBool("compute_dissipation_energy", false));
}
CoordinateLimitForce::CoordinateLimitForce(std::string name, std::string coordinate, double upperLimit,
                                           double upperStiffness, double lowerLimit, double lowerStiffness,
                                           double damping, double transition)
    : CoordinateLimitForce() {
  setName(std::move(name));
  setString(coordinate_, std::move(coordinate));
  setDouble(upper_, upperLimit);
  setDouble(upperK_, upperStiffness);
  setDouble(lower_, lowerLimit);
  setDouble(lowerK_, lowerStiffness);
  setDouble(damping_, damping);
  setDouble(transition_, transition);
}
void CoordinateLimitForce::validate() const {
  requireSocket(*this, coordinate_, "no coordinate given");
  requireNonNegative(upperK_);
  requireNonNegative(lowerK_);
  requireNonNegative(damping_);
  requirePositive(transition_);
  requireFinite(upper_);
  requireFinite(lower_);
  if (getDouble(upper_) < getDouble(lower_)) failProperty("upper_limit", "must be >= lower_limit");
}
void CoordinateLimitForce::addToSystem(BuildContext& context) const {
  const CoordinateSlot& slot = requireRateCoordinate(context, *this, "coordinate", getString(coordinate_));
  if (getBool(dissipation_))
    context.warn(describe() + ": compute_dissipation_energy is not supported yet; no dissipated-energy state is added");
  const double w = slot.motionType == MotionType::Rotational ? kDegree : 1.0;
  const CoordinateLimitElement::Parameters p{w * getDouble(upper_),   getDouble(upperK_) / w,
                                             w * getDouble(lower_),   getDouble(lowerK_) / w,
                                             getDouble(damping_) / w, w * getDouble(transition_)};
  context.recordElement(*this, context.system().addForce<CoordinateLimitElement>(
                                   getName(), MobilitySlot{slot.body, slot.whichQ}, p));
}
std::vector<std::string> CoordinateLimitForce::getRecordLabels() const { return {getName(), "PotentialEnergy"}; }
void CoordinateLimitForce::getRecordValues(const State& s, std::vector<double>& values) const {
  const auto& e = boundElement<CoordinateLimitElement>("getRecordValues", s);
  const MultibodyTree& tree = requireElements("getRecordValues", s).build->system->getTree();
  values.push_back(e.calcGeneralizedForce(tree, s));
  values.push_back(e.calcPotentialEnergy(tree, s));
}

// PrescribedForce ---------------------------------------------------------------------------------------
namespace {

PrescribedForceElement::Triple makeTriple(const Component& owner, const Property& set) {
  PrescribedForceElement::Triple t;
  const int n = set.getListSize();
  if (n == 0) return t;
  if (n != 3)
    owner.failProperty(set.getName(), "expected 3 functions (x, y, z) or none; got " + std::to_string(n));
  for (int i = 0; i < 3; ++i) {
    t[i] = static_cast<const FunctionComponent&>(set.getListItem(i)).createSharedFunction();
    if (t[i]->argumentSize() != 1)
      owner.failProperty(set.getName(), "functions must take one argument (time)");
  }
  return t;
}

void setTriple(Property& set, std::unique_ptr<FunctionComponent> a, std::unique_ptr<FunctionComponent> b,
               std::unique_ptr<FunctionComponent> c) {
  set.clearList();
  set.appendToList(std::move(a));
  set.appendToList(std::move(b));
  set.appendToList(std::move(c));
}

}  // namespace

PrescribedForce::PrescribedForce() : ComponentBase(std::string()) {
  frame_ = addProperty(Property::makeString("socket_frame", ""));
  pointIsGlobal_ = addProperty(Property::makeBool("pointIsGlobal", false));
  forceIsGlobal_ = addProperty(Property::makeBool("forceIsGlobal", true));
  force_ = addProperty(Property::makeObjectList("forceFunctions", "Function", {}, "FunctionSet"));
  point_ = addProperty(Property::makeObjectList("pointFunctions", "Function", {}, "FunctionSet"));
  torque_ = addProperty(Property::makeObjectList("torqueFunctions", "Function", {}, "FunctionSet"));
}
PrescribedForce::PrescribedForce(std::string name, std::string framePath) : PrescribedForce() {
  setName(std::move(name));
  if (!framePath.empty()) setString(frame_, std::move(framePath));
}
void PrescribedForce::setForceFunctions(std::unique_ptr<FunctionComponent> x, std::unique_ptr<FunctionComponent> y,
                                        std::unique_ptr<FunctionComponent> z) {
  setTriple(updProperty(force_), std::move(x), std::move(y), std::move(z));
}
void PrescribedForce::setPointFunctions(std::unique_ptr<FunctionComponent> x, std::unique_ptr<FunctionComponent> y,
                                        std::unique_ptr<FunctionComponent> z) {
  setTriple(updProperty(point_), std::move(x), std::move(y), std::move(z));
}
void PrescribedForce::setTorqueFunctions(std::unique_ptr<FunctionComponent> x, std::unique_ptr<FunctionComponent> y,
                                         std::unique_ptr<FunctionComponent> z) {
  setTriple(updProperty(torque_), std::move(x), std::move(y), std::move(z));
}
void PrescribedForce::validate() const {
  requireSocket(*this, frame_);
  for (int p : {force_, point_, torque_}) makeTriple(*this, getProperty(p));
}
void PrescribedForce::addToSystem(BuildContext& context) const {
  const FrameOnBody frame = context.resolveFrame(*this, "socket_frame");
  const PrescribedForceElement::Placement global{kGround, Transform()};
  const PrescribedForceElement::Placement local{frame.body, frame.X_BF};
  context.recordElement(*this, context.system().addForce<PrescribedForceElement>(
      getName(), local, getBool(forceIsGlobal_) ? global : local,
      getBool(pointIsGlobal_) ? global : local, makeTriple(*this, getProperty(force_)),
      makeTriple(*this, getProperty(point_)), makeTriple(*this, getProperty(torque_))));
}
// OpenSim 4: the force and torque in ground, the point in the frame; point columns
// only with a force (OpenSim would label them without values).
std::vector<std::string> PrescribedForce::getRecordLabels() const {
  const bool force = getProperty(force_).getListSize() == 3, point = getProperty(point_).getListSize() == 3;
  const std::string prefix =
      (getBool(forceIsGlobal_) ? std::string("ground") : frameName(getString(frame_))) + "_" + getName() + "_";
  std::vector<std::string> labels;
  if (force) appendXYZ(labels, prefix, {"fx", "fy", "fz"});
  if (force && point) appendXYZ(labels, prefix, {"px", "py", "pz"});
  if (getProperty(torque_).getListSize() == 3) appendXYZ(labels, prefix, {"torque_x", "torque_y", "torque_z"});
  return labels;
}
void PrescribedForce::getRecordValues(const State& s, std::vector<double>& values) const {
  const auto& e = boundElement<PrescribedForceElement>("getRecordValues", s);
  const MultibodyTree& tree = requireElements("getRecordValues", s).build->system->getTree();
  if (e.hasForce()) appendVec3(values, e.calcForceInGround(tree, s));
  if (e.hasForce() && e.hasPoint()) appendVec3(values, e.calcPointInAppliedFrame(tree, s));
  if (e.hasTorque()) appendVec3(values, e.calcTorqueInGround(tree, s));
}

// ExternalForce -------------------------------------------------------------------------------------------
ExternalForce::ExternalForce() : ComponentBase(std::string()) {
  appliedTo_ = addProperty(Property::makeString("applied_to_body", ""));
  forceIn_ = addProperty(Property::makeString("force_expressed_in_body", "ground"));
  pointIn_ = addProperty(Property::makeString("point_expressed_in_body", "ground"));
  forceId_ = addProperty(Property::makeString("force_identifier", ""));
  pointId_ = addProperty(Property::makeString("point_identifier", ""));
  torqueId_ = addProperty(Property::makeString("torque_identifier", ""));
  dataSource_ = addProperty(Property::makeString("data_source_name", ""));
}
ExternalForce::ExternalForce(std::string name) : ExternalForce() { setName(std::move(name)); }

void ExternalForce::setData(DataTable table) {
  if (table.values.size() != table.times.size() * table.labels.size())
    fail("data has " + std::to_string(table.values.size()) + " values; expected " +
         std::to_string(table.times.size()) + " rows x " + std::to_string(table.labels.size()) + " columns");
  data_ = std::move(table);
}

void ExternalForce::validate() const {
  requireSocket(*this, appliedTo_, "no body given");
  if (getString(forceId_).empty() && getString(torqueId_).empty())
    failProperty("force_identifier", "give a force_identifier or a torque_identifier");
}

namespace {

/// The function of time through column `label` of the table (GCVSpline of
/// degree 5 as OpenSim, piecewise linear when there are too few rows).
std::shared_ptr<const sinew::Function> columnFunction(const ExternalForce& owner, const char* property,
                                                      const DataTable& data, const std::string& label) {
  int column = -1;
  for (size_t i = 0; i < data.labels.size(); ++i)
    if (data.labels[i] == label) column = static_cast<int>(i);
  if (column < 0)
    owner.failProperty(property, "the data has no column '" + label + "'");
  const size_t n = data.labels.size();
  std::vector<double> y(data.times.size());
  for (size_t r = 0; r < data.times.size(); ++r) y[r] = data.values[r * n + column];
  try {
    if (data.times.size() >= 6) return std::make_shared<sinew::GCVSpline>(3, data.times, y);
    return std::make_shared<sinew::PiecewiseLinearFunction>(data.times, y);
  } catch (const std::invalid_argument& e) {
    owner.fail(std::string("column '") + label + "': " + e.what());
  }
}

PrescribedForceElement::Triple columnTriple(const ExternalForce& owner, const char* property,
                                            const DataTable& data, const std::string& identifier) {
  PrescribedForceElement::Triple t;
  if (identifier.empty()) return t;
  const char* suffix[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) t[i] = columnFunction(owner, property, data, identifier + suffix[i]);
  return t;
}

}  // namespace

void ExternalForce::addToSystem(BuildContext& context) const {
  if (!hasData())
    failProperty("data_source_name", "no data loaded; read the file and call ExternalForce::setData()");
  const BodyIndex body = context.findBody(*this, "applied_to_body", getString(appliedTo_));
  const BodyIndex forceIn = context.findBody(*this, "force_expressed_in_body", getString(forceIn_));
  const BodyIndex pointIn = context.findBody(*this, "point_expressed_in_body", getString(pointIn_));
  context.recordElement(*this, context.system().addForce<PrescribedForceElement>(
      getName(), PrescribedForceElement::Placement{body, Transform()},
      PrescribedForceElement::Placement{forceIn, Transform()},
      PrescribedForceElement::Placement{pointIn, Transform()},
      columnTriple(*this, "force_identifier", data_, getString(forceId_)),
      columnTriple(*this, "point_identifier", data_, getString(pointId_)),
      columnTriple(*this, "torque_identifier", data_, getString(torqueId_))));
}
// OpenSim 4: the force and torque in ground, the point in the applied body.
std::vector<std::string> ExternalForce::getRecordLabels() const {
  const bool force = !getString(forceId_).empty();
  const std::string prefix = getString(appliedTo_) + "_" + getName() + "_";
  std::vector<std::string> labels;
  if (force) appendXYZ(labels, prefix, {"Fx", "Fy", "Fz"});
  if (force && !getString(pointId_).empty()) appendXYZ(labels, prefix, {"px", "py", "pz"});
  if (!getString(torqueId_).empty()) appendXYZ(labels, prefix, {"Tx", "Ty", "Tz"});
  return labels;
}
void ExternalForce::getRecordValues(const State& s, std::vector<double>& values) const {
  const auto& e = boundElement<PrescribedForceElement>("getRecordValues", s);
  const MultibodyTree& tree = requireElements("getRecordValues", s).build->system->getTree();
  if (e.hasForce()) appendVec3(values, e.calcForceInGround(tree, s));
  if (e.hasForce() && e.hasPoint()) appendVec3(values, e.calcPointInAppliedFrame(tree, s));
  if (e.hasTorque()) appendVec3(values, e.calcTorqueInGround(tree, s));
}

}  // namespace sinew::model
