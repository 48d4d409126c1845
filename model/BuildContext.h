#pragma once
// What Model::initSystem() hands to forces and constraints while it builds the
// engine System: the system under construction, socket-path resolution and
// coordinate lookup. Errors name the component and the socket.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/system/System.h"
#include "model/Coordinate.h"

namespace sinew::model {

class Model;
class Actuator;
class Force;
struct ModelBuild;

/// A model frame located on an engine body: X_BF places frame F on body B.
struct FrameOnBody {
  BodyIndex body;
  Transform X_BF;
};

/// A coordinate of the built tree.
struct CoordinateSlot {
  const Coordinate* coordinate = nullptr;
  BodyIndex body;
  int whichQ = 0;           ///< index among the body's q (= among its u)
  MotionType motionType = MotionType::Undefined;
  bool qDotIsU = true;      ///< false for Ball/Free/Ellipsoid rotations
};

class BuildContext {
 public:
  BuildContext(const Model& model, System& system, std::vector<std::string>& warnings)
      : model_(model), system_(system), warnings_(warnings) {}

  System& system() { return system_; }
  const MultibodyTree& tree() const { return system_.getTree(); }
  const Model& model() const { return model_; }
  void warn(std::string message) { warnings_.push_back(std::move(message)); }
  /// Warns only the first time `key` is given during this build.
  void warnOnce(const std::string& key, std::string message) {
    for (const std::string& k : warnedKeys_)
      if (k == key) return;
    warnedKeys_.push_back(key);
    warn(std::move(message));
  }

  /// Resolves socket `socket` of `owner` (value `path`): "/ground",
  /// "/bodyset/<b>", "/bodyset/<b>/<frame>", "/jointset/<j>/<frame>",
  /// "/<component>", or a bare name among `ownFrames` (e.g. a joint's or a
  /// WeldConstraint's `frames`). Throws std::invalid_argument naming owner,
  /// socket and path.
  FrameOnBody resolveFrame(const Component& owner, const char* socket, const std::string& path,
                           const Property* ownFrames = nullptr) const;
  /// The same for the owner's String property `socket`.
  FrameOnBody resolveFrame(const Component& owner, const char* socket,
                           const Property* ownFrames = nullptr) const;
  /// A coordinate by name (or by path ".../<joint>/<name>"); throws naming owner and property.
  const CoordinateSlot& findCoordinate(const Component& owner, const char* property,
                                       const std::string& name) const;
  /// A body (or "ground") by name or path, for properties like PointActuator's `body`.
  BodyIndex findBody(const Component& owner, const char* property, const std::string& name) const;

  /// A frame as a model component on its base body (Body or Ground), before the
  /// engine bodies exist (the joint graph is built from these).
  struct FrameOnComponent {
    const Component* base = nullptr;
    Transform X_BF;
  };
  FrameOnComponent resolveFrameComponent(const Component& owner, const char* socket,
                                         const std::string& path,
                                         const Property* ownFrames = nullptr) const;

  // Filled by Model::initSystem().
  std::vector<CoordinateSlot> coordinates;
  std::vector<std::pair<const Component*, BodyIndex>> bodies;  ///< Ground and every Body
  /// Actuators and their elements, bound once the System is built.
  std::vector<std::pair<const Actuator*, const ControlledElement*>> actuators;
  /// Every force's engine elements, bound once the System is built (Force::bindElements).
  std::vector<std::pair<const Force*, const ForceElement*>> forceElements;
  void recordElement(const Force& owner, const ForceElement& element) {
    forceElements.emplace_back(&owner, &element);
  }
  /// Run by Model::initSystem() once the build is bound (a CustomController's engine
  /// controller keeps a weak reference to it to know its model is still alive).
  std::vector<std::function<void(const std::shared_ptr<const ModelBuild>&)>> whenBuilt;

 private:
  FrameOnComponent resolveAt(const Component& owner, const char* socket, const std::string& path,
                             const Property* ownFrames, int depth) const;

  const Model& model_;
  System& system_;
  std::vector<std::string>& warnings_;
  std::vector<std::string> warnedKeys_;
};

}  // namespace sinew::model
