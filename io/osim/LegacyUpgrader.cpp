#include "io/osim/LegacyUpgrader.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "io/osim/XmlValues.h"

namespace sinew::io {
namespace {

// --- Small tree helpers --------------------------------------------------------

// Calls f(element) for `e` and then for each descendant, pre-order. f may edit
// the children of the element it is given; the walk then visits the new ones.
template <class F>
void forEachElement(XmlElement& e, F&& f) {
  f(e);
  for (XmlElement& c : e.children) forEachElement(c, f);
}

// The objects of a set element (<BodySet><objects>...), empty if none.
std::vector<XmlElement>* objectsOf(XmlElement* set) {
  if (!set) return nullptr;
  XmlElement* objects = set->child("objects");
  return objects ? &objects->children : nullptr;
}

XmlElement& setObjects(XmlElement& model, std::string_view setTag, std::string_view setName) {
  XmlElement* set = model.child(setTag);
  if (!set) {
    set = &model.addChild(std::string(setTag), model.line);
    set->setAttribute("name", std::string(setName));
  }
  return set->childOrAdd("objects");
}

bool isZeroVector(std::string_view text) {
  std::vector<double> v;
  if (!tryParseDoubleList(text, v)) return false;
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
}

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string withoutSpaces(std::string_view s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out += c;
  return out;
}

std::string describe(const XmlElement& e) {
  const std::string_view n = e.name();
  return n.empty() ? e.tag : e.tag + " '" + std::string(n) + "'";
}

// --- The upgrade of one model ----------------------------------------------------

class ModelUpgrade {
 public:
  ModelUpgrade(XmlDocument& doc, XmlElement& model, OsimWarnings& warnings)
      : doc_(doc), model_(model), warnings_(warnings), version_(doc.version) {}

  void run();

 private:
  void warn(const XmlElement& e, std::string message) {
    warnings_.push_back({doc_.source, e.line, describe(e), std::move(message)});
  }

  void applyDefaults();
  void renameTypes();
  void normalizeNames();
  void convertConnectors();
  void convertGroundBody();
  void extractNestedJoints();
  void addJointOffsetFrames();
  void applyJointReverse();
  void moveJointCoordinates();
  void unwrapTransformAxisFunctions();
  void combineInertia();
  void convertVisibleObjects();
  void convertMusclePaths();
  void convertBodyReferences();
  void convertTwoFrameLinker(XmlElement& e);
  void convertDisabledFlags(XmlElement& e, std::string_view flag);
  void moveFrameSet();
  void removeDefaultMuscleControls();
  void renameForcePaths();
  void convertActuatorLists();
  void removeObsoleteElements();

  void collectNames();
  std::string framePath(std::string_view name) const;
  std::string coordinatePath(std::string_view name) const;
  XmlElement makeOffsetFrame(std::string name, std::string parentPath, std::string translation,
                             std::string orientation, int line) const;

  XmlDocument& doc_;
  XmlElement& model_;
  OsimWarnings& warnings_;
  int version_;
  std::string groundName_ = "ground";
  std::unordered_set<std::string> bodies_;
  std::unordered_map<std::string, std::string> coordinateJoint_;  // coordinate -> joint
};

void ModelUpgrade::run() {
  applyDefaults();
  renameTypes();
  if (version_ < 30500) normalizeNames();
  convertConnectors();
  if (version_ < 30503) convertGroundBody();
  collectNames();
  extractNestedJoints();
  if (version_ < 30500) normalizeNames();  // again, for the joints just moved into a set
  if (version_ < 30505) addJointOffsetFrames();
  if (version_ < 30514) applyJointReverse();
  moveJointCoordinates();
  collectNames();
  unwrapTransformAxisFunctions();
  if (version_ < 30500) combineInertia();
  if (version_ < 30502) convertVisibleObjects();
  convertMusclePaths();
  if (version_ < 30505) convertBodyReferences();
  if (version_ < 30509) convertDisabledFlags(model_, "");
  moveFrameSet();
  if (version_ < 30513) removeDefaultMuscleControls();
  if (version_ < 40500) renameForcePaths();
  if (version_ < 40600) convertActuatorLists();
  removeObsoleteElements();
}

// <defaults><Type name="default">props</Type></defaults>: document-scoped prototypes.
void ModelUpgrade::applyDefaults() {
  std::optional<XmlElement> defaults = model_.takeChild("defaults");
  if (!defaults || defaults->children.empty()) return;
  std::map<std::string, const XmlElement*, std::less<>> prototypes;
  for (const XmlElement& p : defaults->children) prototypes[p.tag] = &p;
  for (XmlElement& set : model_.children)
    forEachElement(set, [&](XmlElement& e) {
      const auto it = prototypes.find(e.tag);
      if (it == prototypes.end()) return;
      for (const XmlElement& property : it->second->children)
        if (!e.child(property.tag)) e.children.push_back(property);
    });
}

void ModelUpgrade::renameTypes() {
  static constexpr std::pair<std::string_view, std::string_view> kAlways[] = {
      {"Schutte1993Muscle", "Schutte1993Muscle_Deprecated"},
      {"Delp1990Muscle", "Delp1990Muscle_Deprecated"},
  };
  static constexpr std::pair<std::string_view, std::string_view> kBefore20000[] = {
      {"ActuatorSet", "ForceSet"},
      {"GeneralizedForce", "CoordinateActuator"},
      {"Force", "PointActuator"},
      {"Torque", "TorqueActuator"},
  };
  const bool old = version_ < 20000;
  forEachElement(model_, [&](XmlElement& e) {
    for (auto [from, to] : kAlways)
      if (e.tag == from) e.tag = to;
    if (old)
      for (auto [from, to] : kBefore20000)
        if (e.tag == from) e.tag = to;
  });
}

// Below 30500: names lose whitespace; unnamed set members are named after their
// type; duplicates within one set get a suffix.
void ModelUpgrade::normalizeNames() {
  forEachElement(model_, [&](XmlElement& e) {
    if (e.hasAttribute("name")) {
      std::string stripped = withoutSpaces(e.name());
      if (stripped.size() != e.name().size()) e.setAttribute("name", std::move(stripped));
    }
    if (e.tag != "objects") return;
    std::unordered_set<std::string> used;
    for (XmlElement& member : e.children)
      if (!member.name().empty()) used.insert(std::string(member.name()));
    for (XmlElement& member : e.children) {
      if (!member.name().empty()) continue;
      const std::string base = lowerCase(member.tag);
      std::string name = base;
      for (int i = 1; used.count(name); ++i) name = base + "_" + std::to_string(i);
      used.insert(name);
      member.setAttribute("name", name);
    }
  });
}

// 305xx: <connectors><Connector_X_ name="n"><connectee_name>v</...> and
// <connector_n_connectee_name>/<socket_n_connectee_name> become <socket_n>v</...>.
void ModelUpgrade::convertConnectors() {
  constexpr std::string_view kSuffix = "_connectee_name";
  forEachElement(model_, [&](XmlElement& e) {
    if (std::optional<XmlElement> connectors = e.takeChild("connectors"))
      for (XmlElement& c : connectors->children)
        if (auto target = c.childText("connectee_name"))
          e.addChild("socket_" + std::string(c.name()), c.line, std::string(*target));
    for (XmlElement& c : e.children) {
      std::string_view tag = c.tag;
      if (tag.size() <= kSuffix.size() || !tag.ends_with(kSuffix)) continue;
      tag.remove_suffix(kSuffix.size());
      if (tag.starts_with("connector_")) tag.remove_prefix(10);
      else if (tag.starts_with("socket_")) tag.remove_prefix(7);
      else continue;
      c.tag = "socket_" + std::string(tag);
    }
  });
}

// Below 30503 the ground is <Body name="ground"> in the BodySet.
void ModelUpgrade::convertGroundBody() {
  std::vector<XmlElement>* bodies = objectsOf(model_.child("BodySet"));
  if (!bodies || model_.child("Ground")) return;
  const auto it = std::find_if(bodies->begin(), bodies->end(), [](const XmlElement& b) {
    return b.tag == "Body" && b.name() == "ground";
  });
  if (it == bodies->end()) return;
  XmlElement ground("Ground", it->line);
  ground.setAttribute("name", "ground");
  for (XmlElement& c : it->children)
    if (c.tag == "VisibleObject" || c.tag == "attached_geometry" || c.tag == "WrapObjectSet" ||
        c.tag == "FrameGeometry")
      ground.children.push_back(std::move(c));
  bodies->erase(it);
  model_.children.insert(model_.children.begin(), std::move(ground));
}

void ModelUpgrade::collectNames() {
  bodies_.clear();
  if (std::vector<XmlElement>* bodies = objectsOf(model_.child("BodySet")))
    for (const XmlElement& b : *bodies) bodies_.insert(std::string(b.name()));
  coordinateJoint_.clear();
  if (std::vector<XmlElement>* joints = objectsOf(model_.child("JointSet")))
    for (const XmlElement& j : *joints)
      if (const XmlElement* coordinates = j.child("coordinates"))
        for (const XmlElement& c : coordinates->children)
          coordinateJoint_[std::string(c.name())] = std::string(j.name());
}

// A frame named in an old file: "ground", a body, "../rod1", or a path already.
std::string ModelUpgrade::framePath(std::string_view name) const {
  while (name.starts_with("../")) name.remove_prefix(3);
  if (name.starts_with("/")) return std::string(name);
  if (name == groundName_) return "/ground";
  if (bodies_.count(std::string(name))) return "/bodyset/" + std::string(name);
  return "/" + std::string(name);  // a frame among the model's components
}

std::string ModelUpgrade::coordinatePath(std::string_view name) const {
  const auto it = coordinateJoint_.find(std::string(name));
  if (it == coordinateJoint_.end()) return std::string(name);  // reported when the model is built
  return "/jointset/" + it->second + "/" + std::string(name);
}

// Bodies held their joint: <Body name="b"><Joint><PinJoint>..</PinJoint></Joint>.
void ModelUpgrade::extractNestedJoints() {
  std::vector<XmlElement>* bodies = objectsOf(model_.child("BodySet"));
  if (!bodies) return;
  std::vector<XmlElement> joints;
  for (XmlElement& body : *bodies) {
    std::optional<XmlElement> holder = body.takeChild("Joint");
    if (!holder || holder->children.empty()) continue;
    XmlElement joint = std::move(holder->children.front());
    joint.addChild("child_body", joint.line, std::string(body.name()));
    joint.renameChild("location", "location_in_child");
    joint.renameChild("orientation", "orientation_in_child");
    joints.push_back(std::move(joint));
  }
  if (joints.empty()) return;
  XmlElement& objects = setObjects(model_, "JointSet", "jointset");
  for (XmlElement& j : joints) objects.children.push_back(std::move(j));
}

XmlElement ModelUpgrade::makeOffsetFrame(std::string name, std::string parentPath,
                                         std::string translation, std::string orientation,
                                         int line) const {
  XmlElement frame("PhysicalOffsetFrame", line);
  frame.setAttribute("name", std::move(name));
  frame.addChild("socket_parent", line, std::move(parentPath));
  frame.addChild("translation", line, translation.empty() ? "0 0 0" : std::move(translation));
  frame.addChild("orientation", line, orientation.empty() ? "0 0 0" : std::move(orientation));
  return frame;
}

// Below 30505: parent_body/child_body (or socket_parent_body...) with
// location/orientation_in_parent/child -> <frames> with two offset frames.
void ModelUpgrade::addJointOffsetFrames() {
  std::vector<XmlElement>* joints = objectsOf(model_.child("JointSet"));
  if (!joints) return;
  auto take = [](XmlElement& j, std::initializer_list<std::string_view> tags) {
    for (std::string_view t : tags)
      if (std::optional<XmlElement> e = j.takeChild(t)) return std::move(e->text);
    return std::string();
  };
  for (XmlElement& j : *joints) {
    const std::string parent = take(j, {"parent_body", "socket_parent_body", "socket_parent_frame"});
    const std::string child = take(j, {"child_body", "socket_child_body", "socket_child_frame"});
    std::string pt = take(j, {"location_in_parent"}), po = take(j, {"orientation_in_parent"});
    std::string ct = take(j, {"location_in_child"}), co = take(j, {"orientation_in_child"});
    if (parent.empty() || child.empty()) continue;  // reported when the model is built
    auto frameName = [](std::string_view n) {
      while (n.starts_with("../")) n.remove_prefix(3);
      if (const std::size_t slash = n.rfind('/'); slash != std::string_view::npos)
        n.remove_prefix(slash + 1);
      return std::string(n) + "_offset";
    };
    std::string parentFrame = frameName(parent), childFrame = frameName(child);
    if (childFrame == parentFrame) childFrame += "_child";
    XmlElement& frames = j.childOrAdd("frames");
    frames.children.push_back(
        makeOffsetFrame(parentFrame, framePath(parent), std::move(pt), std::move(po), j.line));
    frames.children.push_back(
        makeOffsetFrame(childFrame, framePath(child), std::move(ct), std::move(co), j.line));
    j.addChild("socket_parent_frame", j.line, parentFrame);
    j.addChild("socket_child_frame", j.line, childFrame);
  }
}

// Below 30514: reverse=true meant the tree runs from the declared child to the
// declared parent; 4.x says so by swapping the two frames.
void ModelUpgrade::applyJointReverse() {
  std::vector<XmlElement>* joints = objectsOf(model_.child("JointSet"));
  if (!joints) return;
  for (XmlElement& j : *joints) {
    std::optional<XmlElement> reverse = j.takeChild("reverse");
    if (!reverse || tryParseBool(reverse->text) != true) continue;
    XmlElement* parent = j.child("socket_parent_frame");
    XmlElement* child = j.child("socket_child_frame");
    if (parent && child) std::swap(parent->text, child->text);
  }
}

// Below 30507: <CoordinateSet><objects><Coordinate> -> <coordinates><Coordinate>.
void ModelUpgrade::moveJointCoordinates() {
  std::vector<XmlElement>* joints = objectsOf(model_.child("JointSet"));
  if (!joints) return;
  for (XmlElement& j : *joints) {
    std::optional<XmlElement> set = j.takeChild("CoordinateSet");
    XmlElement* objects = set ? set->child("objects") : nullptr;
    if (!objects || objects->children.empty()) continue;
    XmlElement& coordinates = j.childOrAdd("coordinates");
    for (XmlElement& c : objects->children) coordinates.children.push_back(std::move(c));
  }
}

// Pre-4.0 TransformAxis: <function><LinearFunction>..</LinearFunction></function>.
void ModelUpgrade::unwrapTransformAxisFunctions() {
  forEachElement(model_, [](XmlElement& e) {
    if (e.tag != "TransformAxis") return;
    for (XmlElement& c : e.children) {
      if (c.tag != "function" || c.children.size() != 1) continue;
      XmlElement function = std::move(c.children.front());
      function.setAttribute("name", "function");
      c = std::move(function);
    }
  });
}

// Below 30500: six inertia_xx..inertia_yz elements -> <inertia>xx yy zz xy xz yz.
void ModelUpgrade::combineInertia() {
  static constexpr std::string_view kTags[6] = {"inertia_xx", "inertia_yy", "inertia_zz",
                                                "inertia_xy", "inertia_xz", "inertia_yz"};
  std::vector<XmlElement>* bodies = objectsOf(model_.child("BodySet"));
  if (!bodies) return;
  for (XmlElement& body : *bodies) {
    if (body.child("inertia")) continue;
    int line = 0;
    std::string value;
    for (int i = 0; i < 6; ++i) {
      std::optional<XmlElement> e = body.takeChild(kTags[i]);
      if (e && line == 0) line = e->line;
      if (i) value += ' ';
      value += e ? e->text : (i < 3 ? "1" : "0");
    }
    if (line) body.addChild("inertia", line, std::move(value));
  }
}

// Below 30502: VisibleObject (2.x/3.x GeometrySet of DisplayGeometry, 1.x
// geometry_files) -> attached_geometry Mesh on bodies and ground.
void ModelUpgrade::convertVisibleObjects() {
  auto convert = [&](XmlElement& frame) {
    std::optional<XmlElement> visible = frame.takeChild("VisibleObject");
    if (!visible) return;
    const std::string outerScale(visible->childText("scale_factors").value_or("1 1 1"));
    struct Item {
      std::string file, scale, color, opacity, transform;
      int line;
    };
    std::vector<Item> items;
    if (std::vector<XmlElement>* geometry = objectsOf(visible->child("GeometrySet")))
      for (const XmlElement& g : *geometry)
        items.push_back({std::string(g.childText("geometry_file").value_or("")),
                         std::string(g.childText("scale_factors").value_or("1 1 1")),
                         std::string(g.childText("color").value_or("1 1 1")),
                         std::string(g.childText("opacity").value_or("1")),
                         std::string(g.childText("transform").value_or("")), g.line});
    for (std::string& file : splitTokens(visible->childText("geometry_files").value_or("")))
      items.push_back({std::move(file), outerScale, "1 1 1", "1", "", visible->line});
    if (!isZeroVector(visible->childText("transform").value_or("0")))
      warn(*visible, "the VisibleObject transform is not carried over (visual only)");
    if (items.empty()) return;
    XmlElement attached("attached_geometry", visible->line);  // appended last: see below
    int index = 0;
    for (Item& item : items) {
      if (item.file.empty()) continue;
      if (!item.transform.empty() && !isZeroVector(item.transform))
        warn(*visible, "the transform of display geometry '" + item.file +
                           "' is not carried over (visual only)");
      XmlElement& mesh = attached.addChild("Mesh", item.line);
      mesh.setAttribute("name", std::string(frame.name()) + "_geom_" + std::to_string(++index));
      mesh.addChild("socket_frame", item.line, "..");
      mesh.addChild("scale_factors", item.line, std::move(item.scale));
      XmlElement& appearance = mesh.addChild("Appearance", item.line);
      appearance.addChild("opacity", item.line, std::move(item.opacity));
      appearance.addChild("color", item.line, std::move(item.color));
      mesh.addChild("mesh_file", item.line, std::move(item.file));
    }
    // Adding to frame.children may move its elements, so nothing above holds one.
    if (XmlElement* existing = frame.child("attached_geometry"))
      for (XmlElement& m : attached.children) existing->children.push_back(std::move(m));
    else
      frame.children.push_back(std::move(attached));
  };
  if (XmlElement* ground = model_.child("Ground")) convert(*ground);
  if (std::vector<XmlElement>* bodies = objectsOf(model_.child("BodySet")))
    for (XmlElement& body : *bodies) convert(body);
  forEachElement(model_, [](XmlElement& e) { e.removeChildren("VisibleObject"); });
}

// 1.x muscles: MusclePointSet/MuscleWrapSet in the muscle -> GeometryPath.
void ModelUpgrade::convertMusclePaths() {
  static constexpr std::pair<std::string_view, std::string_view> kPointTypes[] = {
      {"MusclePoint", "PathPoint"},
      {"MuscleViaPoint", "ConditionalPathPoint"},
      {"MovingMusclePoint", "MovingPathPoint"},
      {"MuscleWrap", "PathWrap"},
  };
  forEachElement(model_, [&](XmlElement& e) {
    if (e.child("pennation_angle") && !e.child("pennation_angle_at_optimal") &&
        version_ < 20302)
      e.renameChild("pennation_angle", "pennation_angle_at_optimal");
    if (!e.child("MusclePointSet") && !e.child("MuscleWrapSet")) return;
    XmlElement path("GeometryPath", e.line);
    path.setAttribute("name", "geometrypath");
    for (auto [from, to] : {std::pair<std::string_view, std::string_view>{"MusclePointSet",
                                                                          "PathPointSet"},
                            {"MuscleWrapSet", "PathWrapSet"}}) {
      std::optional<XmlElement> set = e.takeChild(from);
      if (!set) continue;
      set->tag = std::string(to);
      forEachElement(*set, [](XmlElement& p) {
        for (auto [oldType, newType] : kPointTypes)
          if (p.tag == oldType) p.tag = std::string(newType);
      });
      path.children.push_back(std::move(*set));
    }
    e.children.push_back(std::move(path));
  });
}

// Below 30505: references by body or coordinate name -> socket paths.
void ModelUpgrade::convertBodyReferences() {
  auto toSocket = [&](XmlElement& e, std::string_view from, std::string_view to, bool coordinate) {
    XmlElement* c = e.child(from);
    if (!c || e.child(to)) return;
    c->tag = std::string(to);
    c->text = coordinate ? coordinatePath(c->text) : framePath(c->text);
  };
  static constexpr std::string_view kContactGeometry[] = {"ContactSphere", "ContactHalfSpace",
                                                          "ContactMesh", "ContactEllipsoid",
                                                          "ContactCylinder", "ContactBrick"};
  forEachElement(model_, [&](XmlElement& e) {
    const std::string_view tag = e.tag;
    if (tag == "PathPoint" || tag == "ConditionalPathPoint" || tag == "MovingPathPoint" ||
        tag == "Marker") {
      toSocket(e, "body", "socket_parent_frame", false);
    }
    if (tag == "ConditionalPathPoint") toSocket(e, "coordinate", "socket_coordinate", true);
    if (tag == "MovingPathPoint") {
      for (char axis : {'x', 'y', 'z'}) {
        const std::string a(1, axis);
        toSocket(e, a + "_coordinate", "socket_" + a + "_coordinate", true);
        e.renameChild(std::string(1, static_cast<char>(std::toupper(axis))) + "Attachment",
                      a + "_location");
      }
      e.removeChildren("location");
    }
    if (std::find(std::begin(kContactGeometry), std::end(kContactGeometry), tag) !=
        std::end(kContactGeometry)) {
      toSocket(e, "body_name", "socket_frame", false);
      e.removeChildren("display_preference");  // visual only; 4.x has Appearance
    }
    if (tag == "PrescribedForce") toSocket(e, "body", "socket_frame", false);
    if (tag == "PointToPointSpring") {
      toSocket(e, "body1", "socket_body1", false);
      toSocket(e, "body2", "socket_body2", false);
    }
    if (tag == "ConstantDistanceConstraint" || tag == "PointConstraint") {
      toSocket(e, "body_1", "socket_body_1", false);
      toSocket(e, "body_2", "socket_body_2", false);
    }
    if (tag == "PointOnLineConstraint") {
      toSocket(e, "line_body", "socket_line_body", false);
      toSocket(e, "follower_body", "socket_follower_body", false);
    }
    if (tag == "WeldConstraint" || tag == "BushingForce") convertTwoFrameLinker(e);
  });
}

// 3.x WeldConstraint / BushingForce: body_1, location_body_1, orientation_body_1
// (and _2) -> <frames> with two offset frames and socket_frame1/socket_frame2.
void ModelUpgrade::convertTwoFrameLinker(XmlElement& e) {
  if (!e.child("body_1") || !e.child("body_2")) return;
  XmlElement frames("frames", e.line);  // appended last: taking children moves the others
  std::string first;
  for (const char* i : {"1", "2"}) {
    std::optional<XmlElement> body = e.takeChild(std::string("body_") + i);
    std::optional<XmlElement> location = e.takeChild(std::string("location_body_") + i);
    std::optional<XmlElement> orientation = e.takeChild(std::string("orientation_body_") + i);
    std::string name = body->text + "_offset";
    if (name == first) name += "_2";
    first = name;
    frames.children.push_back(makeOffsetFrame(name, framePath(body->text),
                                              location ? location->text : "",
                                              orientation ? orientation->text : "", body->line));
    e.addChild(std::string("socket_frame") + i, body->line, name);
  }
  e.children.push_back(std::move(frames));
}

// Below 30509: isDisabled, inverted, named after the set the component is in.
void ModelUpgrade::convertDisabledFlags(XmlElement& e, std::string_view flag) {
  if (e.tag == "ForceSet") flag = "appliesForce";
  else if (e.tag == "ConstraintSet") flag = "isEnforced";
  else if (e.tag == "ControllerSet" || e.tag == "ProbeSet") flag = "enabled";
  if (!flag.empty())
    if (XmlElement* disabled = e.child("isDisabled")) {
      const std::optional<bool> value = tryParseBool(disabled->text);
      disabled->tag = std::string(flag);
      if (value) disabled->text = *value ? "false" : "true";
    }
  for (XmlElement& c : e.children) convertDisabledFlags(c, flag);
}

// Below 30512: Model::FrameSet -> the model's <components>.
void ModelUpgrade::moveFrameSet() {
  for (std::string_view tag : {"FrameSet", "ComponentSet"}) {
    if (tag == "FrameSet" && version_ >= 30512) continue;
    std::optional<XmlElement> set = model_.takeChild(tag);
    std::vector<XmlElement>* members = set ? objectsOf(&*set) : nullptr;
    if (!members || members->empty()) continue;
    XmlElement& components = model_.childOrAdd("components");
    for (XmlElement& m : *members) components.children.push_back(std::move(m));
  }
}

// Below 30513 muscles wrote min_control 0 and max_control 1; the class defaults apply.
void ModelUpgrade::removeDefaultMuscleControls() {
  std::vector<XmlElement>* forces = objectsOf(model_.child("ForceSet"));
  if (!forces) return;
  for (XmlElement& f : *forces) {
    if (f.tag.find("Muscle") == std::string::npos) continue;
    std::erase_if(f.children, [](const XmlElement& c) {
      return (c.tag == "min_control" && tryParseDouble(c.text) == 0.0) ||
             (c.tag == "max_control" && tryParseDouble(c.text) == 1.0);
    });
  }
}

// 40500: the GeometryPath of a force (muscle, PathActuator, PathSpring, Ligament) is "path".
void ModelUpgrade::renameForcePaths() {
  std::vector<XmlElement>* forces = objectsOf(model_.child("ForceSet"));
  if (!forces) return;
  for (XmlElement& f : *forces)
    if (XmlElement* path = f.child("GeometryPath")) path->setAttribute("name", "path");
}

// 40600: Controller actuator_list (names) -> socket_actuators (paths).
void ModelUpgrade::convertActuatorLists() {
  std::vector<XmlElement>* controllers = objectsOf(model_.child("ControllerSet"));
  if (!controllers) return;
  for (XmlElement& c : *controllers) {
    XmlElement* list = c.child("actuator_list");
    if (!list || c.child("socket_actuators")) continue;
    const std::vector<std::string> names = splitTokens(list->text);
    if (std::find(names.begin(), names.end(), "ALL") != names.end()) continue;
    std::string paths;
    for (const std::string& n : names) paths += (paths.empty() ? "" : " ") + ("/forceset/" + n);
    list->tag = "socket_actuators";
    list->text = std::move(paths);
  }
}

// Elements that 4.x no longer has and that carry nothing a model needs.
void ModelUpgrade::removeObsoleteElements() {
  forEachElement(model_, [](XmlElement& e) { e.removeChildren("input_transform"); });  // 305xx geometry
  if (XmlElement* forceSet = model_.child("ForceSet")) forceSet->removeChildren("datafile");
  if (std::vector<XmlElement>* bodies = objectsOf(model_.child("BodySet")))
    for (XmlElement& b : *bodies) b.removeChildren("Joint");
  if (std::vector<XmlElement>* joints = objectsOf(model_.child("JointSet")))
    for (XmlElement& j : *joints) {
      j.removeChildren("reverse");
      j.removeChildren("use_euler_angles");
      if (XmlElement* coordinates = j.child("coordinates"))
        for (XmlElement& c : coordinates->children) {
          if (version_ < 30514) c.removeChildren("motion_type");
          c.removeChildren("initial_value");
        }
    }
}

}  // namespace

XmlElement* findModelElement(XmlDocument& doc) {
  if (doc.root.tag == "Model") return &doc.root;
  return doc.hasOpenSimDocumentRoot ? doc.root.child("Model") : nullptr;
}

const XmlElement* findModelElement(const XmlDocument& doc) {
  if (doc.root.tag == "Model") return &doc.root;
  return doc.hasOpenSimDocumentRoot ? doc.root.child("Model") : nullptr;
}

void upgradeOsimDocument(XmlDocument& doc, OsimWarnings& warnings) {
  XmlElement* model = findModelElement(doc);
  if (!model) return;
  ModelUpgrade(doc, *model, warnings).run();
  doc.version = kLatestOsimVersion;
  if (doc.hasOpenSimDocumentRoot) doc.root.setAttribute("Version", std::to_string(doc.version));
}

}  // namespace sinew::io
