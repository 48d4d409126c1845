#include "model/BuildContext.h"

#include <stdexcept>

#include "model/Model.h"

namespace sinew::model {
namespace {

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> segments;
  std::string current;
  for (char c : path) {
    if (c == '/') {
      if (!current.empty()) segments.push_back(std::move(current)), current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) segments.push_back(std::move(current));
  return segments;
}

/// The child of `parent` named `segment`: an item of one of its ObjectList
/// properties, a Set property itself (by its name), or an Object property's object.
const Component* findChild(const Component& parent, const std::string& segment) {
  for (int i = 0; i < parent.getNumProperties(); ++i) {
    const Property& p = parent.getProperty(i);
    if (p.getKind() == PropertyKind::ObjectList) {
      if (const Component* c = p.findListItem(segment)) return c;
    } else if (p.getKind() == PropertyKind::Object && p.hasObject() &&
               p.getObject().getName() == segment) {
      return &p.getObject();
    }
  }
  return nullptr;
}

const Component* walk(const Model& model, const std::vector<std::string>& segments) {
  const Component* at = &model;
  const Property* set = nullptr;  // after a set's name, the next segment is an item of it
  for (const auto& segment : segments) {
    if (set) {
      at = set->findListItem(segment);
      set = nullptr;
    } else if (const Property* p = at->findProperty(segment);
               p && p->getKind() == PropertyKind::ObjectList) {
      set = p;
      continue;
    } else {
      at = findChild(*at, segment);
    }
    if (!at) return nullptr;
  }
  return set ? nullptr : at;
}

}  // namespace

BuildContext::FrameOnComponent BuildContext::resolveFrameComponent(const Component& owner,
                                                                   const char* socket,
                                                                   const std::string& path,
                                                                   const Property* ownFrames) const {
  return resolveAt(owner, socket, path, ownFrames, 0);
}

BuildContext::FrameOnComponent BuildContext::resolveAt(const Component& owner, const char* socket,
                                                       const std::string& path,
                                                       const Property* ownFrames, int depth) const {
  auto failSocket = [&](const std::string& why) {
    throw std::invalid_argument(owner.describe() + ": socket '" + socket + "' = '" + path + "': " + why);
  };
  if (path.empty()) failSocket("no frame given");
  if (depth > 64) failSocket("the offset frames form a cycle (a frame is its own ancestor)");
  const Component* found = nullptr;
  std::string rest = path;
  while (rest.rfind("../", 0) == 0) rest = rest.substr(3);
  if (rest == "..") rest.clear();
  if (!rest.empty() && rest.front() == '/') {
    found = walk(model_, splitPath(rest));
  } else if (!rest.empty()) {
    if (ownFrames) found = ownFrames->findListItem(rest);
    if (!found) found = walk(model_, splitPath(rest));  // relative to the model
    if (!found && rest.find('/') == std::string::npos) {
      // A bare body name (OpenSim 3 style), or "ground".
      if (rest == model_.getGround().getName()) found = &model_.getGround();
      for (int i = 0; !found && i < model_.getNumBodies(); ++i)
        if (model_.getBody(i).getName() == rest) found = &model_.getBody(i);
    }
  }
  if (!found) failSocket("no such frame in the model");
  if (!found->isA("Frame")) failSocket(std::string("names a ") + found->category() + ", not a frame");
  if (const auto* offset = dynamic_cast<const PhysicalOffsetFrame*>(found)) {
    offset->validate();
    const FrameOnComponent parent =
        resolveAt(*offset, "socket_parent", offset->getParentPath(), ownFrames, depth + 1);
    return FrameOnComponent{parent.base, parent.X_BF * offset->calcOffsetTransform()};
  }
  return FrameOnComponent{found, Transform()};
}

FrameOnBody BuildContext::resolveFrame(const Component& owner, const char* socket,
                                       const std::string& path, const Property* ownFrames) const {
  const FrameOnComponent f = resolveFrameComponent(owner, socket, path, ownFrames);
  for (const auto& [component, index] : bodies)
    if (component == f.base) return FrameOnBody{index, f.X_BF};
  throw std::invalid_argument(owner.describe() + ": socket '" + socket + "' = '" + path +
                              "': its body " + f.base->describe() + " is not in the built tree");
}

FrameOnBody BuildContext::resolveFrame(const Component& owner, const char* socket,
                                       const Property* ownFrames) const {
  return resolveFrame(owner, socket, owner.getProperty(socket).getString(), ownFrames);
}

const CoordinateSlot& BuildContext::findCoordinate(const Component& owner, const char* property,
                                                   const std::string& name) const {
  const auto segments = splitPath(name);
  const std::string last = segments.empty() ? name : segments.back();
  for (const auto& slot : coordinates)
    if (slot.coordinate->getName() == last) return slot;
  std::string known;
  for (const auto& slot : coordinates) known += (known.empty() ? "" : ", ") + slot.coordinate->getName();
  owner.failProperty(property, "no coordinate of that name in the model; its coordinates: " +
                                   (known.empty() ? std::string("none") : known));
}

BodyIndex BuildContext::findBody(const Component& owner, const char* property,
                                 const std::string& name) const {
  const auto segments = splitPath(name);
  const std::string last = segments.empty() ? name : segments.back();
  for (const auto& [component, index] : bodies)
    if (component->getName() == last) return index;
  owner.failProperty(property, "no body of that name in the model");
}

}  // namespace sinew::model
