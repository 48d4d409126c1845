#pragma once
// Simbody 3.7's elastic foundation between a triangle mesh (an .obj file) on a
// free body and one geometry fixed on ground: the model both the contact oracle
// (SimbodyContactPeer.cpp) and the contact benchmark
// (bench/simbody/bench_simbody_contact.cpp) build. C++17, Simbody headers: only
// for the Simbody-side translation units.
#include <Simbody.h>

#include <string>

namespace sinew::oracle {

class SimbodyMeshContact {
 public:
  /// `other` is placed on ground at X_GO; the mesh's body has mass properties `body`.
  SimbodyMeshContact(const std::string& meshFile, const SimTK::MassProperties& body,
                     const SimTK::ContactGeometry& other, const SimTK::Transform& X_GO)
      : matter_(system_), forces_(system_), contacts_(system_), set_(contacts_.createContactSet()),
        free_(matter_.Ground(), SimTK::Transform(), SimTK::Body::Rigid(body), SimTK::Transform()),
        contact_(addBodiesAndMakeForce(meshFile, other, X_GO)) {}
  SimbodyMeshContact(const SimbodyMeshContact&) = delete;  // the subsystems refer to system_
  SimbodyMeshContact& operator=(const SimbodyMeshContact&) = delete;

  /// The floor: the half-space x > 0 of a frame rotated -90 degrees about z (y < 0).
  static SimTK::Transform floorFrame() { return SimTK::Transform(SimTK::Rotation(-0.5 * SimTK::Pi, SimTK::ZAxis)); }

  /// The mesh's material (surface 0) and the friction transition velocity.
  void setMaterial(double stiffness, double dissipation, double staticFriction, double dynamicFriction,
                   double viscousFriction, double transitionVelocity) {
    contact_.setBodyParameters(SimTK::ContactSurfaceIndex(0), stiffness, dissipation, staticFriction,
                                dynamicFriction, viscousFriction);
    contact_.setTransitionVelocity(transitionVelocity);
  }

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MobilizedBody::Free& body() const { return free_; }
  /// The spatial force on the mesh's body (about its origin, in G) at s (Dynamics).
  const SimTK::SpatialVec& bodyForce(const SimTK::State& s) const {
    return system_.getRigidBodyForces(s, SimTK::Stage::Dynamics)[free_.getMobilizedBodyIndex()];
  }

 private:
  // The mesh and the other geometry, then the force over them (declared last, so
  // the bodies exist when it is made).
  SimTK::ElasticFoundationForce addBodiesAndMakeForce(const std::string& meshFile,
                                                      const SimTK::ContactGeometry& other,
                                                      const SimTK::Transform& X_GO) {
    SimTK::PolygonalMesh mesh;
    mesh.loadObjFile(meshFile);
    contacts_.addBody(set_, free_, SimTK::ContactGeometry::TriangleMesh(mesh), SimTK::Transform());
    contacts_.addBody(set_, matter_.updGround(), other, X_GO);
    return SimTK::ElasticFoundationForce(forces_, contacts_, set_);
  }

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::GeneralContactSubsystem contacts_;
  SimTK::ContactSetIndex set_;
  SimTK::MobilizedBody::Free free_;
  SimTK::ElasticFoundationForce contact_;
};

}  // namespace sinew::oracle
