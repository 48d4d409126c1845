#pragma once
// Model: owns Ground and the sets, and builds the engine System.
// Properties (OpenSim's order), reachable generically like any component:
//   Ground (InlineObject, <Ground name="ground">), gravity (0 -9.80665 0),
//   credits, publications, length_units ("meters"), force_units ("N"),
//   assembly_accuracy (1e-9),
//   BodySet "bodyset", JointSet "jointset", ConstraintSet "constraintset",
//   ForceSet "forceset", MarkerSet "markerset", ContactGeometrySet
//   "contactgeometryset", ControllerSet "controllerset" (Set-form ObjectLists),
//   components (ObjectList: Bodies, Joints, ... placed directly in the model).
// ProbeSet, ModelVisualPreferences and other unknown elements are kept verbatim
// in updExtraXml().
//
// Building: initSystem() validates every component, resolves the sockets,
// builds a sinew::System (bodies in tree order, parent before child; gravity;
// forces; the enabled controllers (model/Controllers.h); constraints; a
// CoordinateLock and a CoordinateClamp per coordinate; a PrescribedMotion per
// prescribed coordinate) and returns the default State
// (coordinates at their defaults, assembled when constraints are enforced,
// realized to Velocity). The System is immutable and shared by every State.
// Structural changes afterwards (addBody, addJoint, addForce, ...) make the
// build stale: State-based calls then throw std::logic_error until the next
// initSystem(). Property edits take effect at the next initSystem().
// Copying a Model copies the components, not the built System.
#include <memory>
#include <string>
#include <vector>

#include "engine/system/System.h"
#include "model/Actuators.h"
#include "model/Constraints.h"
#include "model/Contact.h"
#include "model/Controllers.h"
#include "model/CustomJoint.h"
#include "model/Forces.h"
#include "model/Joints.h"
#include "model/Marker.h"
#include "model/analyses/AnalysisList.h"

namespace sinew::model {

/// One build of a model: the engine System and the stale flag (internal).
struct ModelBuild {
  std::shared_ptr<const System> system;
  std::string modelName;
  double assemblyAccuracy = 1e-9;
  bool stale = false;
  std::string staleReason;
  /// Throws std::logic_error when stale or when s was made by another System.
  void requireCurrent(const char* caller, const State& s) const;
  /// The same test without throwing (what callers check before building a message).
  bool isCurrentFor(const State& s) const { return !stale && system->isOwnState(s); }
};

class Model final : public ComponentBase<Model> {
 public:
  Model();
  explicit Model(std::string name);
  Model(const Model& other);
  Model& operator=(const Model& other);
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;
  ~Model() override;
  const char* typeName() const override { return "Model"; }
  const char* category() const override { return "Model"; }

  // Properties ---------------------------------------------------------------------
  const Ground& getGround() const;
  Ground& updGround();
  const Vec3& getGravity() const { return getVec3(gravity_); }
  void setGravity(const Vec3& g) { setVec3(gravity_, g); }
  const std::string& getCredits() const { return getString(credits_); }
  void setCredits(std::string c) { setString(credits_, std::move(c)); }
  const std::string& getPublications() const { return getString(publications_); }
  void setPublications(std::string p) { setString(publications_, std::move(p)); }

  // Structure (each marks a previous build stale) ------------------------------------
  Body& addBody(std::unique_ptr<Body> body);
  template <class J>
  J& addJoint(std::unique_ptr<J> joint) {
    return static_cast<J&>(addJointImpl(std::move(joint)));
  }
  template <class C>
  C& addConstraint(std::unique_ptr<C> constraint) {
    return static_cast<C&>(addConstraintImpl(std::move(constraint)));
  }
  template <class F>
  F& addForce(std::unique_ptr<F> force) {
    return static_cast<F&>(addForceImpl(std::move(force)));
  }
  Marker& addMarker(std::unique_ptr<Marker> marker);
  template <class G>
  G& addContactGeometry(std::unique_ptr<G> geometry) {
    return static_cast<G&>(addContactGeometryImpl(std::move(geometry)));
  }
  template <class C>
  C& addController(std::unique_ptr<C> controller) {
    return static_cast<C&>(addControllerImpl(std::move(controller)));
  }
  /// Into `components` (a Body, Joint, Force, ... directly in the model).
  Component& addComponent(std::unique_ptr<Component> component);
  /// Removes (and returns) a force or constraint by name; throws when absent.
  std::unique_ptr<Force> removeForce(std::string_view name);
  std::unique_ptr<Constraint> removeConstraint(std::string_view name);

  // Access (bodies, joints, ... include those in `components`) ------------------------
  int getNumBodies() const;
  const Body& getBody(int i) const;
  Body& updBody(int i);
  const Body& getBody(std::string_view name) const;  ///< throws listing the names
  Body& updBody(std::string_view name);
  int getNumJoints() const;
  const Joint& getJoint(int i) const;
  Joint& updJoint(int i);
  const Joint& getJoint(std::string_view name) const;
  Joint& updJoint(std::string_view name);
  int getNumConstraints() const;
  const Constraint& getConstraint(int i) const;
  const Constraint& getConstraint(std::string_view name) const;
  int getNumForces() const;
  const Force& getForce(int i) const;
  Force& updForce(int i);
  const Force& getForce(std::string_view name) const;
  /// The actuators among the forces, in force order.
  std::vector<const Actuator*> getActuators() const;
  int getNumMarkers() const;
  const Marker& getMarker(int i) const;
  const Marker& getMarker(std::string_view name) const;
  int getNumContactGeometries() const;
  const ContactGeometry& getContactGeometry(int i) const;
  const ContactGeometry& getContactGeometry(std::string_view name) const;
  ContactGeometry& updContactGeometry(std::string_view name);
  /// Null when absent.
  const ContactGeometry* findContactGeometry(std::string_view name) const;
  /// " (it has: a, b, c)" or " (it is empty)": for error messages.
  std::string listContactGeometryNames() const;
  int getNumControllers() const;
  const Controller& getController(int i) const;
  Controller& updController(int i);
  const Controller& getController(std::string_view name) const;
  Controller& updController(std::string_view name);
  /// All coordinates: joints in jointset order (then `components`), each joint's in its order.
  int getNumCoordinates() const;
  const Coordinate& getCoordinate(int i) const;
  Coordinate& updCoordinate(int i);
  /// By name, or by path "/jointset/<joint>/<name>"; throws listing the names.
  const Coordinate& getCoordinate(std::string_view name) const;
  Coordinate& updCoordinate(std::string_view name);
  /// The joint owning a coordinate (throws when it is not in this model).
  const Joint& getJointOfCoordinate(const Coordinate& c) const;
  /// Generic access to a set, e.g. "bodyset", "forceset".
  const Property& getSet(std::string_view name) const { return getProperty(name); }
  Property& updSet(std::string_view name) { return updProperty(name); }

  // Analyses (owned, run by model::Manager; OpenSim keeps them out of the model file) -
  /// Adds an analysis and attaches it to this model; returns it.
  template <class A>
  A& addAnalysis(std::unique_ptr<A> analysis) {
    return static_cast<A&>(addAnalysisImpl(std::move(analysis)));
  }
  int getNumAnalyses() const { return analyses_.size(); }
  const Analysis& getAnalysis(int i) const { return analyses_.at(i); }
  /// Also re-attaches it to this model (copies and moves of a Model detach them).
  Analysis& updAnalysis(int i);

  // Building ------------------------------------------------------------------------
  /// Validates, builds the System and returns the default State. Throws
  /// std::invalid_argument naming the component, property or socket.
  State initSystem();
  /// True after initSystem() with no structural change since.
  bool isSystemCurrent() const;
  /// Throws std::logic_error when never built or stale.
  const System& getSystem() const;
  std::shared_ptr<const System> getSystemPtr() const;
  /// The engine body of a model body (or "ground").
  BodyIndex getBodyIndex(std::string_view name) const;
  /// Puts s on the enforced constraints (System::assemble with assembly_accuracy).
  void assemble(State& s) const;
  /// Messages about tolerated bad data (massless body with inertia, ...), from
  /// the last initSystem(). Never printed.
  const std::vector<std::string>& getWarnings() const { return warnings_; }
  /// Whole-model validation: every component, names unique within each set.
  void validate() const override;

 private:
  Joint& addJointImpl(std::unique_ptr<Joint> joint);
  Constraint& addConstraintImpl(std::unique_ptr<Constraint> constraint);
  Force& addForceImpl(std::unique_ptr<Force> force);
  Controller& addControllerImpl(std::unique_ptr<Controller> controller);
  ContactGeometry& addContactGeometryImpl(std::unique_ptr<ContactGeometry> geometry);
  void markStructureChanged(const std::string& reason);
  Analysis& addAnalysisImpl(std::unique_ptr<Analysis> analysis);
  friend class Manager;  // runs the analyses of a const Model (model/Manager.h)
  template <class T>
  std::vector<const T*> collect(int setProperty, std::string_view category) const;

  int ground_, gravity_, credits_, publications_, lengthUnits_, forceUnits_, assemblyAccuracy_,
      bodySet_, jointSet_, constraintSet_, forceSet_, markerSet_, contactGeometrySet_, components_;
  int controllerSet_ = -1;
  NotCopied<std::shared_ptr<ModelBuild>> build_;
  std::vector<std::string> warnings_;
  std::vector<BodyIndex> bodyIndices_;   // per getBody(i), after a build
  AnalysisList analyses_;
};

}  // namespace sinew::model
