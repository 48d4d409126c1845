#pragma once
// Contact geometry attached to a body: a half-space, a sphere or a closed
// triangle mesh, each placed on its body B by a Transform (X_BH, X_BS, X_BM:
// the geometry's own frame measured in B). The contact force elements
// (ElasticFoundationForce.h, HuntCrossleyForce.h) take them by value; a mesh's
// precomputed data is immutable and shared.
//
// Conventions (OpenSim's):
//   ContactHalfSpace  the region x > 0 of its frame H is inside; the surface is
//                     the plane x = 0 and its outward normal is -x_H.
//   ContactSphere     centred on its frame's origin.
//   ContactMesh       vertices in its frame M; closed and outward-oriented
//                     (ContactTriangleMesh.h checks it).
#include <limits>
#include <memory>
#include <string>
#include <variant>

#include "engine/spatial/Spatial.h"
#include "engine/spatial/Transform.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {

class ContactTriangleMesh;

/// OpenSim's ContactParameters for one geometry: elastic-foundation stiffness
/// (N/m^3) or Hunt-Crossley stiffness (Pa, entering as k^(2/3)), dissipation
/// (s/m), friction coefficients (viscous in s/m).
struct ContactMaterial {
  double stiffness = 0;
  double dissipation = 0;
  double staticFriction = 0;
  double dynamicFriction = 0;
  double viscousFriction = 0;
};

class ContactHalfSpace {
 public:
  ContactHalfSpace(BodyIndex body, const Transform& X_BH, std::string name = "half-space")
      : body_(body), X_BH_(X_BH), name_(std::move(name)) {}
  BodyIndex getBody() const { return body_; }
  const Transform& getTransform() const { return X_BH_; }  ///< X_BH
  const std::string& getName() const { return name_; }

 private:
  BodyIndex body_;
  Transform X_BH_;
  std::string name_;
};

class ContactSphere {
 public:
  /// Throws std::invalid_argument naming the sphere unless radius > 0 and finite.
  ContactSphere(BodyIndex body, const Transform& X_BS, double radius,
                std::string name = "sphere");
  BodyIndex getBody() const { return body_; }
  const Transform& getTransform() const { return X_BS_; }  ///< X_BS
  double getRadius() const { return radius_; }
  const std::string& getName() const { return name_; }

 private:
  BodyIndex body_;
  Transform X_BS_;
  double radius_;
  std::string name_;
};

class ContactMesh {
 public:
  /// Throws std::invalid_argument naming the geometry when `mesh` is null.
  ContactMesh(BodyIndex body, const Transform& X_BM,
              std::shared_ptr<const ContactTriangleMesh> mesh, std::string name = "mesh");
  BodyIndex getBody() const { return body_; }
  const Transform& getTransform() const { return X_BM_; }  ///< X_BM
  const ContactTriangleMesh& getMesh() const { return *mesh_; }
  const std::shared_ptr<const ContactTriangleMesh>& getSharedMesh() const { return mesh_; }
  const std::string& getName() const { return name_; }

 private:
  BodyIndex body_;
  Transform X_BM_;
  std::shared_ptr<const ContactTriangleMesh> mesh_;
  std::string name_;
};

/// What one contact pair did at the last force evaluation (Dynamics stage):
/// the total contact force on each body, about its origin, in G.
struct ContactPairReport {
  int geometry1 = -1, geometry2 = -1;  ///< indices into the force element's geometry list
  BodyIndex body1, body2;
  SpatialVec F_G1 = SpatialVec::Zero();  ///< on body1, about Bo1, in G
  SpatialVec F_G2 = SpatialVec::Zero();  ///< on body2, about Bo2, in G
  int activeSprings = 0;                 ///< springs (or point contacts) in contact
  double potentialEnergy = 0;
  /// The sum of the normal force magnitudes, and the point where they act on
  /// average (their force-weighted mean, in G; NaN when no spring acts).
  double normalForce = 0;
  Vec3 p_GP = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// Throws std::invalid_argument naming `element` and `geometry` unless every value
/// of the material is finite and >= 0.
void requireValidMaterial(const std::string& element, const std::string& geometry,
                          const ContactMaterial& material);

/// Any of the three geometries.
using ContactShape = std::variant<ContactHalfSpace, ContactSphere, ContactMesh>;
/// The body a geometry is attached to.
BodyIndex bodyOf(const ContactShape& shape);

/// A geometry of a contact force element with its material (both elements keep
/// their geometries this way).
struct ContactGeometryEntry {
  ContactShape shape;
  ContactMaterial material;
  BodyIndex body() const;
  const Transform& X_BG() const;  ///< the geometry's frame on its body
};

/// Throws std::invalid_argument naming `element` unless the friction transition
/// velocity is positive and finite.
void requireTransitionVelocity(const std::string& element, double transitionVelocity);

}  // namespace sinew
