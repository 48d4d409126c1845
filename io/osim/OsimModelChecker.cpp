#include "io/osim/OsimModelChecker.h"

#include <cmath>
#include <algorithm>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "io/osim/XmlValues.h"

namespace sinew::io {
namespace {

const std::vector<XmlElement>& objectsOf(const XmlElement& model, std::string_view setTag) {
  static const std::vector<XmlElement> kNone;
  const XmlElement* set = model.child(setTag);
  const XmlElement* objects = set ? set->child("objects") : nullptr;
  return objects ? objects->children : kNone;
}

std::string describe(const XmlElement& e) {
  return e.tag + " '" + std::string(e.name()) + "'";
}

std::string listNames(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 12;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  if (names.size() > kShown) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out.empty() ? "(none)" : out;
}

class ModelChecker {
 public:
  ModelChecker(const XmlElement& model, const std::string& file, OsimWarnings& warnings)
      : model_(model), file_(file), warnings_(warnings) {}

  void run() {
    collect();
    checkBodies();
    checkJoints();
    checkOtherFrameReferences();
    checkCoordinateReferences();
  }

 private:
  struct Frame {
    const XmlElement* element;
    const XmlElement* joint;  // owner when a joint's own frame, else null
  };

  void collect();
  void checkBodies();
  void checkJoints();
  void checkOtherFrameReferences();
  void checkCoordinateReferences();
  // The body (or "ground") a frame reference ends on; throws when it names nothing.
  std::string resolveBody(std::string_view path, const XmlElement* joint, const XmlElement& owner,
                          const XmlElement& socket, int depth = 0) const;
  std::optional<Frame> findFrame(std::string_view path, const XmlElement* joint) const;
  void requireCoordinate(std::string_view name, const XmlElement& owner, const XmlElement& where,
                         const std::vector<std::string>* allowed = nullptr) const;
  [[noreturn]] void failFrame(const XmlElement& owner, const XmlElement& socket) const;

  const XmlElement& model_;
  const std::string& file_;
  OsimWarnings& warnings_;
  std::unordered_set<std::string> bodies_;
  std::vector<std::string> bodyNames_;
  std::unordered_map<std::string, Frame> componentFrames_;
  std::unordered_map<std::string, const XmlElement*> joints_;
  std::unordered_set<std::string> coordinates_;
  std::vector<std::string> coordinateNames_;
};

void ModelChecker::collect() {
  for (const XmlElement& b : objectsOf(model_, "BodySet")) {
    bodies_.insert(std::string(b.name()));
    bodyNames_.emplace_back(b.name());
  }
  if (const XmlElement* components = model_.child("components"))
    for (const XmlElement& c : components->children) {
      if (c.tag == "Body") {
        bodies_.insert(std::string(c.name()));
        bodyNames_.emplace_back(c.name());
      } else if (c.child("socket_parent")) {
        componentFrames_[std::string(c.name())] = {&c, nullptr};
      }
    }
  for (const XmlElement& j : objectsOf(model_, "JointSet")) {
    joints_[std::string(j.name())] = &j;
    if (const XmlElement* coordinates = j.child("coordinates"))
      for (const XmlElement& c : coordinates->children)
        if (coordinates_.insert(std::string(c.name())).second) coordinateNames_.emplace_back(c.name());
  }
}

void ModelChecker::checkBodies() {
  for (const XmlElement& b : objectsOf(model_, "BodySet")) {
    const std::string owner = describe(b);  // ValueSource holds views: keep it alive
    const ValueSource source{file_, owner};
    const XmlElement* massElement = b.child("mass");
    if (!massElement)
      throw OsimError(file_, b.line, describe(b), "the body has no <mass>",
                      "add <mass> with the body's mass in kg");
    const double mass = readDouble(*massElement, source);
    if (!std::isfinite(mass) || mass < 0)
      throw OsimError(file_, massElement->line, describe(b),
                      "mass is " + formatDouble(mass) + "; expected a finite value >= 0",
                      "set <mass> to the body's mass in kg");
    const XmlElement* inertiaElement = b.child("inertia");
    if (!inertiaElement) continue;
    const std::vector<double> I = readDoubleList(*inertiaElement, source, 6);
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(I[i]) || (i < 3 && I[i] < 0))
        throw OsimError(file_, inertiaElement->line, describe(b),
                        "inertia element " + std::to_string(i + 1) + " is " + formatDouble(I[i]) +
                            "; expected finite values, the first three (Ixx Iyy Izz) >= 0",
                        "give <inertia> as Ixx Iyy Izz Ixy Ixz Iyz about the mass center, in kg m^2");
    const double tolerance = 1e-9 * (I[0] + I[1] + I[2]);
    if (I[0] + I[1] < I[2] - tolerance || I[1] + I[2] < I[0] - tolerance ||
        I[0] + I[2] < I[1] - tolerance)
      warnings_.push_back({file_, inertiaElement->line, describe(b),
                           "the moments of inertia " + formatDoubleList(I.data(), 3) +
                               " break the triangle inequality (Ixx + Iyy >= Izz, ...); no rigid "
                               "body has them"});
    if (mass == 0 && (I[0] != 0 || I[1] != 0 || I[2] != 0))
      warnings_.push_back({file_, inertiaElement->line, describe(b),
                           "the body is massless but has a non-zero inertia"});
  }
}

std::optional<ModelChecker::Frame> ModelChecker::findFrame(std::string_view path,
                                                           const XmlElement* joint) const {
  auto inJoint = [&](const XmlElement* j, std::string_view name) -> std::optional<Frame> {
    const XmlElement* frames = j ? j->child("frames") : nullptr;
    if (!frames) return std::nullopt;
    for (const XmlElement& f : frames->children)
      if (f.name() == name) return Frame{&f, j};
    return std::nullopt;
  };
  if (path.starts_with("/jointset/")) {
    std::string_view rest = path.substr(10);
    const std::size_t slash = rest.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const auto it = joints_.find(std::string(rest.substr(0, slash)));
    if (it == joints_.end()) return std::nullopt;
    return inJoint(it->second, rest.substr(slash + 1));
  }
  std::string_view name = path;
  while (name.starts_with("../")) name.remove_prefix(3);
  if (name.starts_with("/componentset/")) name.remove_prefix(14);
  else if (name.starts_with("/")) name.remove_prefix(1);
  if (std::optional<Frame> f = inJoint(joint, name)) return f;
  const auto it = componentFrames_.find(std::string(name));
  if (it == componentFrames_.end()) return std::nullopt;
  return it->second;
}

std::string ModelChecker::resolveBody(std::string_view path, const XmlElement* joint,
                                      const XmlElement& owner, const XmlElement& socket,
                                      int depth) const {
  std::string_view name = path;
  const bool relative = name.starts_with("../");
  while (name.starts_with("../")) name.remove_prefix(3);
  std::string absolute;  // "../../../bodyset/ball" from a joint's frame is "/bodyset/ball"
  if (relative && (name.starts_with("bodyset/") || name.starts_with("jointset/"))) {
    absolute = "/";
    absolute.append(name);
    name = absolute;
    path = absolute;
  }
  if (name == "/ground" || name == "ground") return "ground";
  if (name.starts_with("/bodyset/")) {
    if (bodies_.count(std::string(name.substr(9)))) return std::string(name.substr(9));
    failFrame(owner, socket);
  }
  if (bodies_.count(std::string(name.starts_with("/") ? name.substr(1) : name)))
    return std::string(name.starts_with("/") ? name.substr(1) : name);
  const std::optional<Frame> frame = findFrame(path, joint);
  if (!frame || depth > 32) failFrame(owner, socket);  // depth: a loop of offset frames
  const Frame f = *frame;
  const XmlElement* parent = f.element->child("socket_parent");
  if (!parent) failFrame(owner, socket);
  return resolveBody(parent->text, f.joint, *f.element, *parent, depth + 1);
}

void ModelChecker::failFrame(const XmlElement& owner, const XmlElement& socket) const {
  throw OsimError(file_, socket.line, describe(owner),
                  "<" + socket.tag + "> '" + socket.text + "' names no body or frame in the model",
                  "use /ground, /bodyset/<body> or the name of one of the joint's <frames>; the "
                  "bodies are: " + listNames(bodyNames_));
}

// Union-find over bodies: a joint between two bodies already joined closes a cycle.
void ModelChecker::checkJoints() {
  std::unordered_map<std::string, std::string> root;
  auto find = [&](std::string b) {
    while (root.count(b) && root[b] != b) b = root[b];
    return b;
  };
  for (const XmlElement& j : objectsOf(model_, "JointSet")) {
    const XmlElement* parent = j.child("socket_parent_frame");
    const XmlElement* child = j.child("socket_child_frame");
    if (!parent || !child)
      throw OsimError(file_, j.line, describe(j),
                      std::string("the joint has no <") +
                          (parent ? "socket_child_frame" : "socket_parent_frame") + ">",
                      "give both socket_parent_frame and socket_child_frame (frame paths)");
    if (const XmlElement* frames = j.child("frames"))
      for (const XmlElement& f : frames->children)
        if (const XmlElement* p = f.child("socket_parent")) resolveBody(p->text, &j, f, *p);
    const std::string p = resolveBody(parent->text, &j, j, *parent);
    const std::string c = resolveBody(child->text, &j, j, *child);
    if (p == c)
      throw OsimError(file_, j.line, describe(j),
                      "the joint joins body '" + p + "' to itself",
                      "make the child frame belong to another body");
    const std::string rp = find(p), rc = find(c);
    if (rp == rc)
      throw OsimError(file_, j.line, describe(j),
                      "the joint between '" + p + "' and '" + c +
                          "' closes a cycle in the joint graph (the two bodies are already joined "
                          "through other joints)",
                      "remove the joint, or replace it by a constraint (e.g. a WeldConstraint or "
                      "PointConstraint) to close the loop");
    root[rp] = rc;
    root.try_emplace(rc, rc);
  }
}

void ModelChecker::checkOtherFrameReferences() {
  if (const XmlElement* components = model_.child("components"))
    for (const XmlElement& c : components->children)
      if (const XmlElement* p = c.child("socket_parent")) resolveBody(p->text, nullptr, c, *p);
  for (const XmlElement& m : objectsOf(model_, "MarkerSet"))
    if (const XmlElement* p = m.child("socket_parent_frame")) resolveBody(p->text, nullptr, m, *p);
  for (const XmlElement& c : objectsOf(model_, "ConstraintSet"))
    for (const char* socket : {"socket_body_1", "socket_body_2", "socket_line_body",
                               "socket_follower_body"})
      if (const XmlElement* p = c.child(socket)) resolveBody(p->text, nullptr, c, *p);
}

void ModelChecker::requireCoordinate(std::string_view name, const XmlElement& owner,
                                     const XmlElement& where,
                                     const std::vector<std::string>* allowed) const {
  const bool ok = allowed ? std::find(allowed->begin(), allowed->end(), name) != allowed->end()
                          : coordinates_.count(std::string(name)) > 0;
  if (ok) return;
  throw OsimError(file_, where.line, describe(owner),
                  "<" + where.tag + "> names coordinate '" + std::string(name) + "', which " +
                      (allowed ? "is not one of the joint's coordinates" : "no joint has"),
                  "use one of: " + listNames(allowed ? *allowed : coordinateNames_));
}

void ModelChecker::checkCoordinateReferences() {
  for (const XmlElement& f : objectsOf(model_, "ForceSet"))
    if (f.tag == "CoordinateActuator" || f.tag == "CoordinateLimitForce" ||
        f.tag == "SpringGeneralizedForce")
      if (const XmlElement* c = f.child("coordinate")) requireCoordinate(c->text, f, *c);
  for (const XmlElement& k : objectsOf(model_, "ConstraintSet")) {
    if (k.tag != "CoordinateCouplerConstraint") continue;
    if (const XmlElement* d = k.child("dependent_coordinate_name")) requireCoordinate(d->text, k, *d);
    if (const XmlElement* i = k.child("independent_coordinate_names"))
      forEachToken(i->text, [&](std::string_view n) { requireCoordinate(n, k, *i); });
  }
  for (const XmlElement& j : objectsOf(model_, "JointSet")) {
    const XmlElement* transform = j.child("SpatialTransform");
    if (!transform) continue;
    std::vector<std::string> own;
    if (const XmlElement* coordinates = j.child("coordinates"))
      for (const XmlElement& c : coordinates->children) own.emplace_back(c.name());
    for (const XmlElement& axis : transform->children)
      if (const XmlElement* c = axis.child("coordinates"))
        forEachToken(c->text, [&](std::string_view n) { requireCoordinate(n, j, *c, &own); });
  }
}

}  // namespace

void checkOsimModel(const XmlElement& model, const std::string& file, OsimWarnings& warnings) {
  ModelChecker(model, file, warnings).run();
}

}  // namespace sinew::io
