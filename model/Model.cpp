#include "model/Model.h"

#include <utility>
#include <algorithm>
#include <set>
#include <stdexcept>

#include "engine/constraints/CoordinateClamp.h"
#include "engine/constraints/CoordinateLock.h"
#include "engine/constraints/PrescribedMotionConstraint.h"
#include "engine/forces/Gravity.h"
#include "model/ForceElements.h"
#include "model/analyses/Analysis.h"

namespace sinew::model {

void ModelBuild::requireCurrent(const char* caller, const State& s) const {
  if (stale)
    throw std::logic_error(std::string(caller) + ": model '" + modelName +
                           "' changed structurally after initSystem() (" + staleReason +
                           "); call initSystem() again and use the State it returns");
  system->requireOwnState(s, caller);
}

Model::Model() : ComponentBase(std::string()) {
  ground_ = addProperty(Property::makeObject("Ground", "Ground", false, "The model's ground frame",
                                             XmlForm::InlineObject));
  updProperty(ground_).setObject(std::make_unique<Ground>());
  updProperty(ground_).setIsSet(false);
  gravity_ = addProperty(Property::makeVec3("gravity", Vec3(0, -9.80665, 0), "In ground (m/s^2)"));
  credits_ = addProperty(Property::makeString("credits", ""));
  publications_ = addProperty(Property::makeString("publications", ""));
  lengthUnits_ = addProperty(Property::makeString("length_units", "meters"));
  forceUnits_ = addProperty(Property::makeString("force_units", "N"));
  assemblyAccuracy_ = addProperty(Property::makeDouble("assembly_accuracy", 1e-9));
  bodySet_ = addProperty(Property::makeObjectList("bodyset", "Body", {}, "BodySet"));
  jointSet_ = addProperty(Property::makeObjectList("jointset", "Joint", {}, "JointSet"));
  controllerSet_ = addProperty(Property::makeObjectList("controllerset", "Controller", {}, "ControllerSet"));
  constraintSet_ = addProperty(Property::makeObjectList("constraintset", "Constraint", {}, "ConstraintSet"));
  forceSet_ = addProperty(Property::makeObjectList("forceset", "Force", {}, "ForceSet"));
  markerSet_ = addProperty(Property::makeObjectList("markerset", "Marker", {}, "MarkerSet"));
  contactGeometrySet_ = addProperty(Property::makeObjectList(
      "contactgeometryset", "ContactGeometry", "Geometry used by contact forces", "ContactGeometrySet"));
  components_ = addProperty(Property::makeObjectList("components", "", "Components placed directly in the model"));
}

Model::Model(std::string name) : Model() { setName(std::move(name)); }
Model::Model(const Model&) = default;
Model& Model::operator=(const Model&) = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

const Ground& Model::getGround() const { return static_cast<const Ground&>(getProperty(ground_).getObject()); }
Ground& Model::updGround() { return static_cast<Ground&>(updProperty(ground_).updObject()); }

// Structure ---------------------------------------------------------------------------------------
void Model::markStructureChanged(const std::string& reason) {
  if (build_.value && !build_.value->stale) {
    build_.value->stale = true;
    build_.value->staleReason = reason;
  }
}

Body& Model::addBody(std::unique_ptr<Body> body) {
  if (!body) fail("addBody: null body");
  markStructureChanged("added body '" + body->getName() + "'");
  return static_cast<Body&>(updProperty(bodySet_).appendToList(std::move(body)));
}
Joint& Model::addJointImpl(std::unique_ptr<Joint> joint) {
  if (!joint) fail("addJoint: null joint");
  markStructureChanged("added joint '" + joint->getName() + "'");
  return static_cast<Joint&>(updProperty(jointSet_).appendToList(std::move(joint)));
}
Constraint& Model::addConstraintImpl(std::unique_ptr<Constraint> constraint) {
  if (!constraint) fail("addConstraint: null constraint");
  markStructureChanged("added constraint '" + constraint->getName() + "'");
  return static_cast<Constraint&>(updProperty(constraintSet_).appendToList(std::move(constraint)));
}
Force& Model::addForceImpl(std::unique_ptr<Force> force) {
  if (!force) fail("addForce: null force");
  markStructureChanged("added force '" + force->getName() + "'");
  return static_cast<Force&>(updProperty(forceSet_).appendToList(std::move(force)));
}
Controller& Model::addControllerImpl(std::unique_ptr<Controller> controller) {
  if (!controller) fail("addController: null controller");
  markStructureChanged("added controller '" + controller->getName() + "'");
  return static_cast<Controller&>(updProperty(controllerSet_).appendToList(std::move(controller)));
}
Analysis& Model::addAnalysisImpl(std::unique_ptr<Analysis> analysis) {
  return analyses_.add(std::move(analysis), *this);
}
Analysis& Model::updAnalysis(int i) {
  Analysis& a = analyses_.at(i);
  a.setModel(*this);
  return a;
}
Marker& Model::addMarker(std::unique_ptr<Marker> marker) {
  if (!marker) fail("addMarker: null marker");
  return static_cast<Marker&>(updProperty(markerSet_).appendToList(std::move(marker)));
}
ContactGeometry& Model::addContactGeometryImpl(std::unique_ptr<ContactGeometry> geometry) {
  if (!geometry) fail("addContactGeometry: null geometry");
  markStructureChanged("added contact geometry '" + geometry->getName() + "'");
  return static_cast<ContactGeometry&>(updProperty(contactGeometrySet_).appendToList(std::move(geometry)));
}
Component& Model::addComponent(std::unique_ptr<Component> component) {
  if (!component) fail("addComponent: null component");
  markStructureChanged("added component '" + component->getName() + "'");
  return updProperty(components_).appendToList(std::move(component));
}

namespace {

template <class T>
std::unique_ptr<T> removeNamed(Model& model, Property& set, std::string_view name) {
  for (int i = 0; i < set.getListSize(); ++i)
    if (set.getListItem(i).getName() == name)
      return std::unique_ptr<T>(static_cast<T*>(set.removeFromList(i).release()));
  model.fail("has no " + std::string(set.getCategory()) + " named '" + std::string(name) + "'");
}

}  // namespace

std::unique_ptr<Force> Model::removeForce(std::string_view name) {
  markStructureChanged("removed force '" + std::string(name) + "'");
  return removeNamed<Force>(*this, updProperty(forceSet_), name);
}
std::unique_ptr<Constraint> Model::removeConstraint(std::string_view name) {
  markStructureChanged("removed constraint '" + std::string(name) + "'");
  return removeNamed<Constraint>(*this, updProperty(constraintSet_), name);
}

// Access -----------------------------------------------------------------------------------------------
template <class T>
std::vector<const T*> Model::collect(int setProperty, std::string_view category) const {
  std::vector<const T*> items;
  const Property& set = getProperty(setProperty);
  for (int i = 0; i < set.getListSize(); ++i) items.push_back(static_cast<const T*>(&set.getListItem(i)));
  const Property& extra = getProperty(components_);
  for (int i = 0; i < extra.getListSize(); ++i)
    if (extra.getListItem(i).isA(category)) items.push_back(static_cast<const T*>(&extra.getListItem(i)));
  return items;
}

namespace {

template <class T>
const T& pick(const Model& model, const std::vector<const T*>& items, int i, const char* what) {
  if (i < 0 || i >= static_cast<int>(items.size()))
    model.fail(std::string(what) + " index " + std::to_string(i) + " out of range; the model has " +
               std::to_string(items.size()));
  return *items[i];
}

template <class T>
const T& pickNamed(const Model& model, const std::vector<const T*>& items, std::string_view name,
                   const char* what) {
  std::string known;
  for (const T* item : items) {
    if (item->getName() == name) return *item;
    known += (known.empty() ? "" : ", ") + item->getName();
  }
  model.fail("has no " + std::string(what) + " named '" + std::string(name) + "'; its " + what +
             "s: " + (known.empty() ? "none" : known));
}

/// A mobility moves only massless, inertia-free bodies when its body and every
/// body beyond it have neither: its acceleration would be 0/0. Returns the first
/// such body (tree order), or kGround when there is none.
BodyIndex findMobilityWithoutInertia(const MultibodyTree& tree) {
  std::vector<bool> hasInertia(static_cast<size_t>(tree.getNumBodies()), false);
  for (int b = tree.getNumBodies() - 1; b > 0; --b) {
    const sinew::Body& body = tree.getBody(BodyIndex(b));
    const bool own = body.massProperties.mass > 0 || body.massProperties.I_Bc_B.matrix().norm() > 0;
    hasInertia[size_t(b)] = hasInertia[size_t(b)] || own;
    if (hasInertia[size_t(b)]) hasInertia[size_t(int(body.parent))] = true;
  }
  for (int b = 1; b < tree.getNumBodies(); ++b)
    if (tree.getBody(BodyIndex(b)).nu > 0 && !hasInertia[size_t(b)]) return BodyIndex(b);
  return kGround;
}

}  // namespace

int Model::getNumBodies() const { return static_cast<int>(collect<Body>(bodySet_, "Body").size()); }
const Body& Model::getBody(int i) const { return pick(*this, collect<Body>(bodySet_, "Body"), i, "bodies"); }
Body& Model::updBody(int i) { return const_cast<Body&>(std::as_const(*this).getBody(i)); }
const Body& Model::getBody(std::string_view name) const {
  return pickNamed(*this, collect<Body>(bodySet_, "Body"), name, "bodies");
}
Body& Model::updBody(std::string_view name) { return const_cast<Body&>(std::as_const(*this).getBody(name)); }
int Model::getNumJoints() const { return static_cast<int>(collect<Joint>(jointSet_, "Joint").size()); }
const Joint& Model::getJoint(int i) const { return pick(*this, collect<Joint>(jointSet_, "Joint"), i, "joint"); }
Joint& Model::updJoint(int i) { return const_cast<Joint&>(std::as_const(*this).getJoint(i)); }
const Joint& Model::getJoint(std::string_view name) const {
  return pickNamed(*this, collect<Joint>(jointSet_, "Joint"), name, "joint");
}
Joint& Model::updJoint(std::string_view name) { return const_cast<Joint&>(std::as_const(*this).getJoint(name)); }
int Model::getNumConstraints() const {
  return static_cast<int>(collect<Constraint>(constraintSet_, "Constraint").size());
}
const Constraint& Model::getConstraint(int i) const {
  return pick(*this, collect<Constraint>(constraintSet_, "Constraint"), i, "constraint");
}
const Constraint& Model::getConstraint(std::string_view name) const {
  return pickNamed(*this, collect<Constraint>(constraintSet_, "Constraint"), name, "constraint");
}
int Model::getNumForces() const { return static_cast<int>(collect<Force>(forceSet_, "Force").size()); }
const Force& Model::getForce(int i) const { return pick(*this, collect<Force>(forceSet_, "Force"), i, "force"); }
Force& Model::updForce(int i) { return const_cast<Force&>(std::as_const(*this).getForce(i)); }
const Force& Model::getForce(std::string_view name) const {
  return pickNamed(*this, collect<Force>(forceSet_, "Force"), name, "force");
}
std::vector<const Actuator*> Model::getActuators() const {
  std::vector<const Actuator*> actuators;
  for (const Force* f : collect<Force>(forceSet_, "Force"))
    if (f->isA("Actuator")) actuators.push_back(static_cast<const Actuator*>(f));
  return actuators;
}
int Model::getNumMarkers() const { return static_cast<int>(collect<Marker>(markerSet_, "Marker").size()); }
const Marker& Model::getMarker(int i) const { return pick(*this, collect<Marker>(markerSet_, "Marker"), i, "marker"); }
const Marker& Model::getMarker(std::string_view name) const {
  return pickNamed(*this, collect<Marker>(markerSet_, "Marker"), name, "marker");
}
int Model::getNumContactGeometries() const {
  return static_cast<int>(collect<ContactGeometry>(contactGeometrySet_, "ContactGeometry").size());
}
const ContactGeometry& Model::getContactGeometry(int i) const {
  return pick(*this, collect<ContactGeometry>(contactGeometrySet_, "ContactGeometry"), i, "contact geometry");
}
const ContactGeometry& Model::getContactGeometry(std::string_view name) const {
  return pickNamed(*this, collect<ContactGeometry>(contactGeometrySet_, "ContactGeometry"), name,
                   "contact geometry");
}
ContactGeometry& Model::updContactGeometry(std::string_view name) {
  return const_cast<ContactGeometry&>(std::as_const(*this).getContactGeometry(name));
}
const ContactGeometry* Model::findContactGeometry(std::string_view name) const {
  for (const ContactGeometry* g : collect<ContactGeometry>(contactGeometrySet_, "ContactGeometry"))
    if (g->getName() == name) return g;
  return nullptr;
}
std::string Model::listContactGeometryNames() const {
  const auto all = collect<ContactGeometry>(contactGeometrySet_, "ContactGeometry");
  if (all.empty()) return " (it is empty)";
  std::string list = " (it has: ";
  for (size_t i = 0; i < all.size(); ++i) list += (i ? ", " : "") + all[i]->getName();
  return list + ")";
}
int Model::getNumControllers() const {
  return static_cast<int>(collect<Controller>(controllerSet_, "Controller").size());
}
const Controller& Model::getController(int i) const {
  return pick(*this, collect<Controller>(controllerSet_, "Controller"), i, "controller");
}
Controller& Model::updController(int i) { return const_cast<Controller&>(std::as_const(*this).getController(i)); }
const Controller& Model::getController(std::string_view name) const {
  return pickNamed(*this, collect<Controller>(controllerSet_, "Controller"), name, "controller");
}
Controller& Model::updController(std::string_view name) {
  return const_cast<Controller&>(std::as_const(*this).getController(name));
}

namespace {

std::vector<const Coordinate*> allCoordinates(const std::vector<const Joint*>& joints) {
  std::vector<const Coordinate*> coordinates;
  for (const Joint* j : joints)
    for (int i = 0; i < j->getNumCoordinates(); ++i) coordinates.push_back(&j->getCoordinate(i));
  return coordinates;
}

std::string lastSegment(std::string_view path) {
  const auto slash = path.find_last_of('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

}  // namespace

int Model::getNumCoordinates() const {
  return static_cast<int>(allCoordinates(collect<Joint>(jointSet_, "Joint")).size());
}
const Coordinate& Model::getCoordinate(int i) const {
  return pick(*this, allCoordinates(collect<Joint>(jointSet_, "Joint")), i, "coordinate");
}
Coordinate& Model::updCoordinate(int i) { return const_cast<Coordinate&>(std::as_const(*this).getCoordinate(i)); }
const Coordinate& Model::getCoordinate(std::string_view name) const {
  return pickNamed(*this, allCoordinates(collect<Joint>(jointSet_, "Joint")), lastSegment(name), "coordinate");
}
Coordinate& Model::updCoordinate(std::string_view name) {
  return const_cast<Coordinate&>(std::as_const(*this).getCoordinate(name));
}
const Joint& Model::getJointOfCoordinate(const Coordinate& c) const {
  for (const Joint* j : collect<Joint>(jointSet_, "Joint"))
    for (int i = 0; i < j->getNumCoordinates(); ++i)
      if (&j->getCoordinate(i) == &c) return *j;
  fail("coordinate '" + c.getName() + "' is not owned by a joint of this model");
}

// Validation ----------------------------------------------------------------------------------------------
void Model::validate() const {
  requireFinite(gravity_);
  requirePositive(assemblyAccuracy_);
  auto requireUnique = [&](const std::vector<const Component*>& items, const char* what) {
    std::set<std::string> names;
    for (const Component* c : items) {
      if (c->getName().empty()) continue;  // unnamed constraints and forces are common
      if (!names.insert(c->getName()).second)
        fail(std::string("two ") + what + " are named '" + c->getName() + "'; names must be unique");
    }
  };
  auto asComponents = [](const auto& items) {
    return std::vector<const Component*>(items.begin(), items.end());
  };
  auto bodies = asComponents(collect<Body>(bodySet_, "Body"));
  for (const Component* b : bodies)
    if (b->getName() == getGround().getName())
      fail("a body is named '" + b->getName() + "', the name of ground");
  for (const Component* b : bodies)
    if (b->getName().empty()) fail("a body has no name");
  requireUnique(bodies, "bodies");
  auto joints = asComponents(collect<Joint>(jointSet_, "Joint"));
  requireUnique(joints, "joints");
  requireUnique(asComponents(allCoordinates(collect<Joint>(jointSet_, "Joint"))), "coordinates");
  requireUnique(asComponents(collect<Force>(forceSet_, "Force")), "forces");
  requireUnique(asComponents(collect<Constraint>(constraintSet_, "Constraint")), "constraints");
  requireUnique(asComponents(collect<Controller>(controllerSet_, "Controller")), "controllers");
  requireUnique(asComponents(collect<ContactGeometry>(contactGeometrySet_, "ContactGeometry")),
                "contact geometries");
}

// Building ---------------------------------------------------------------------------------------------------
namespace {

struct PlacedJoint {
  const Joint* joint;
  BuildContext::FrameOnComponent parent, child;
};

/// Orders the joints base to tip (parent body placed before the child body),
/// with a clear error for every graph the tree cannot hold.
std::vector<PlacedJoint> orderJoints(const Model& model, const std::vector<PlacedJoint>& joints,
                                     const std::vector<const Body*>& bodies) {
  std::set<const Component*> placed{&model.getGround()};
  std::vector<PlacedJoint> order;
  std::vector<bool> used(joints.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t i = 0; i < joints.size(); ++i) {
      const PlacedJoint& j = joints[i];
      if (used[i] || !placed.count(j.parent.base) || placed.count(j.child.base)) continue;
      placed.insert(j.child.base);
      order.push_back(j);
      used[i] = progress = true;
    }
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    if (used[i]) continue;
    const PlacedJoint& j = joints[i];
    const Joint& joint = *j.joint;
    if (j.parent.base == j.child.base)
      joint.fail("connects " + j.child.base->describe() + " to itself");
    if (placed.count(j.child.base) && placed.count(j.parent.base)) {
      if (j.child.base == &model.getGround())
        joint.fail("its child frame is on ground: reversed joints (child toward ground) are not supported yet; "
                   "swap the parent and child frames");
      std::string other;
      for (const auto& p : order)
        if (p.child.base == j.child.base) other = p.joint->getName();
      joint.fail("its child " + j.child.base->describe() + " is already the child of joint '" + other +
                 "'; a closed loop needs a constraint (WeldConstraint, PointConstraint) instead of a second joint");
    }
    if (placed.count(j.child.base))
      joint.fail("its child " + j.child.base->describe() + " is on the ground side of the tree and its parent " +
                 j.parent.base->describe() + " is not: reversed joints are not supported yet; swap the parent and child frames");
    // Neither end reaches ground: follow parents to find a cycle.
    std::vector<std::string> chain{joint.getName()};
    const Component* body = j.parent.base;
    std::set<const Component*> seen{j.child.base};
    while (body && !seen.count(body)) {
      seen.insert(body);
      const PlacedJoint* in = nullptr;
      for (size_t k = 0; k < joints.size(); ++k)
        if (!used[k] && joints[k].child.base == body) in = &joints[k];
      if (!in) break;
      chain.push_back(in->joint->getName());
      body = in->parent.base;
    }
    if (body && seen.count(body)) {
      std::string text;
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) text += (text.empty() ? "" : " -> ") + *it;
      joint.fail("is part of a cycle in the joint graph (" + text + "); no joint of it leads to ground");
    }
    joint.fail("its parent " + j.parent.base->describe() + " has no path of joints to ground");
  }
  for (const Body* b : bodies)
    if (!placed.count(b))
      b->fail("has no joint connecting it to the model; add a joint (e.g. a FreeJoint to /ground)");
  return order;
}

bool qDotIsU(const Joint& joint, int i) {
  const std::string type = joint.typeName();
  if (type == "BallJoint" || type == "EllipsoidJoint") return false;
  if (type == "FreeJoint") return i >= 3;
  return true;
}

}  // namespace

State Model::initSystem() {
  std::vector<std::string> warnings;
  validateTree();
  auto system = std::make_shared<System>();
  BuildContext context(*this, *system, warnings);

  // The joint graph, then the tree, base to tip.
  const auto bodies = collect<Body>(bodySet_, "Body");
  std::vector<PlacedJoint> joints;
  for (const Joint* j : collect<Joint>(jointSet_, "Joint")) {
    const Property* frames = &j->getProperty("frames");
    joints.push_back({j, context.resolveFrameComponent(*j, "socket_parent_frame", j->getParentFramePath(), frames),
                      context.resolveFrameComponent(*j, "socket_child_frame", j->getChildFramePath(), frames)});
  }
  const auto order = orderJoints(*this, joints, bodies);
  context.bodies.emplace_back(&getGround(), kGround);
  for (const PlacedJoint& pj : order) {
    const Joint& joint = *pj.joint;
    BodyIndex parent = kGround;
    for (const auto& [component, index] : context.bodies)
      if (component == pj.parent.base) parent = index;
    const auto& body = static_cast<const Body&>(*pj.child.base);
    const Joint::PlacedMobilizer placed = joint.createPlacedMobilizer();
    const Mobilizer& mobilizer = placed.mobilizer;
    if (mobilizerNq(mobilizer) != joint.getNumCoordinates())
      joint.fail("its mobilizer has " + std::to_string(mobilizerNq(mobilizer)) + " coordinates; the joint lists " +
                 std::to_string(joint.getNumCoordinates()));
    const Transform R_FJ(placed.R_FJ, Vec3::Zero());
    BodyIndex index;
    try {
      index = system->updTree().addBody(body.getName(), parent, pj.parent.X_BF * R_FJ, mobilizer,
                                        pj.child.X_BF * R_FJ, body.calcMassProperties(warnings));
    } catch (const std::invalid_argument& e) {
      joint.fail(e.what());
    }
    context.bodies.emplace_back(&body, index);
    for (int i = 0; i < joint.getNumCoordinates(); ++i)
      context.coordinates.push_back({&joint.getCoordinate(i), index, i, joint.coordinateMotionType(i), qDotIsU(joint, i)});
  }

  system->addForce<Gravity>(getGravity());
  for (const Force* f : collect<Force>(forceSet_, "Force"))
    if (f->getAppliesForce()) f->addToSystem(context);
  for (const Controller* c : collect<Controller>(controllerSet_, "Controller"))  // after every actuator
    if (c->isEnabled()) c->addToSystem(context);
  std::set<std::string> engineNames;
  int unnamed = 0;
  for (const Constraint* c : collect<Constraint>(constraintSet_, "Constraint")) {
    std::string name = c->getName().empty() ? std::string(c->typeName()) + "_" + std::to_string(unnamed++) : c->getName();
    while (!engineNames.insert(name).second) name += "_";
    c->addToSystem(context, name);
  }

  // Per coordinate: lock, clamp and prescribed motion (each switchable per State).
  struct CoordinateEngine {
    const CoordinateLock* lock;
    const CoordinateClamp* clamp;
    const sinew::Constraint* prescribed;
  };
  std::vector<CoordinateEngine> engine;
  for (const CoordinateSlot& slot : context.coordinates) {
    const Coordinate& c = *slot.coordinate;
    double value = c.getDefaultValue();
    if (c.getDefaultClamped() && (value < c.getRangeMin() || value > c.getRangeMax())) {
      value = std::clamp(value, c.getRangeMin(), c.getRangeMax());
      warnings.push_back(c.describe() + ": default_value " + std::to_string(c.getDefaultValue()) +
                         " is outside its range of a clamped coordinate; using " + std::to_string(value));
    }
    CoordinateEngine e{};
    e.lock = &system->addConstraint<CoordinateLock>(c.getName() + "/lock", slot.body, slot.whichQ, value,
                                                     c.getDefaultLocked());
    e.clamp = &system->addConstraint<CoordinateClamp>(c.getName() + "/clamp", slot.body, slot.whichQ,
                                                       c.getRangeMin(), c.getRangeMax(), c.getDefaultClamped());
    if (c.hasPrescribedFunction()) {
      auto f = c.getPrescribedFunction().createSharedFunction();
      if (f->argumentSize() != 1) c.failProperty("prescribed_function", "must be a function of time (one argument)");
      auto& p = system->addConstraint<PrescribedMotionConstraint>(c.getName() + "/prescribed", f, slot.body, slot.whichQ);
      p.setEnabledByDefault(c.getDefaultIsPrescribed());
      e.prescribed = &p;
    }
    engine.push_back(e);
  }

  try {
    system->buildSystem();
  } catch (const std::invalid_argument& e) {
    fail(std::string("building the system: ") + e.what());
  }
  if (const BodyIndex b = findMobilityWithoutInertia(system->getTree()); b != kGround)
    fail("Body '" + system->getTree().getBody(b).name +
         "' and every body beyond it have zero mass and zero inertia, so its joint's "
         "coordinates have no inertia (their accelerations would be undefined); give one of "
         "those bodies a mass or an inertia, or weld it");

  // Bind the components to this build.
  if (build_.value) {
    build_.value->stale = true;
    build_.value->staleReason = "initSystem() was called again";
  }
  auto build = std::make_shared<ModelBuild>();
  build->system = system;
  build->modelName = getName();
  build->assemblyAccuracy = getDouble(assemblyAccuracy_);
  const MultibodyTree& tree = system->getTree();
  for (size_t i = 0; i < context.coordinates.size(); ++i) {
    const CoordinateSlot& slot = context.coordinates[i];
    const auto& b = tree.getBody(slot.body);
    slot.coordinate->bind({build, b.qStart + slot.whichQ, b.uStart + slot.whichQ, slot.motionType,
                           engine[i].lock, engine[i].clamp, engine[i].prescribed});
  }
  for (const auto& [actuator, element] : context.actuators)
    actuator->bind({build, element});
  for (const Force* f : collect<Force>(forceSet_, "Force")) {
    Force::ElementBinding elements{build, {}};
    for (const auto& [owner, element] : context.forceElements)
      if (owner == f) elements.elements.push_back(element);
    f->bindElements(std::move(elements));
  }
  bodyIndices_.clear();
  for (const Body* body : bodies)
    for (const auto& [component, index] : context.bodies)
      if (component == body) bodyIndices_.push_back(index);
  build_.value = build;
  for (const auto& bound : context.whenBuilt) bound(build);
  warnings_ = std::move(warnings);

  // The default State: coordinates at their defaults, then assembled.
  State s = system->makeState();
  for (size_t i = 0; i < context.coordinates.size(); ++i) {
    const Coordinate& c = *context.coordinates[i].coordinate;
    s.updQ()[c.getQIndex()] = engine[i].lock->getLockedValue(s);
    s.updU()[c.getUIndex()] = c.getDefaultSpeedValue();
  }
  bool enforced = false;
  for (int i = 0; i < system->getNumConstraints(); ++i) {
    const sinew::Constraint& c = system->getConstraint(i);
    enforced = enforced || (c.isEnabled(s) && c.getNumEquations() > 0);
  }
  if (enforced) assemble(s);
  system->realize(s, Stage::Velocity);
  return s;
}

bool Model::isSystemCurrent() const { return build_.value && !build_.value->stale; }

const System& Model::getSystem() const { return *getSystemPtr(); }

std::shared_ptr<const System> Model::getSystemPtr() const {
  if (!build_.value) fail("has no built system; call initSystem() first");
  if (build_.value->stale)
    fail("changed structurally after initSystem() (" + build_.value->staleReason + "); call initSystem() again");
  return build_.value->system;
}

BodyIndex Model::getBodyIndex(std::string_view name) const {
  getSystemPtr();
  if (name == getGround().getName()) return kGround;
  const auto bodies = collect<Body>(bodySet_, "Body");
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i]->getName() == name) return bodyIndices_.at(i);
  getBody(name);  // throws listing the names
  return kGround;
}

void Model::assemble(State& s) const {
  const System& system = getSystem();
  try {
    system.assemble(s, getDouble(assemblyAccuracy_));
  } catch (const std::runtime_error& e) {
    fail(std::string("cannot assemble the model: ") + e.what());
  }
}

}  // namespace sinew::model
