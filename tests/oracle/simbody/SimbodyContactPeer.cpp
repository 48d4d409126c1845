// The Simbody side of SimbodyContactPeer.h (C++17; Simbody headers only here).
#include "tests/oracle/simbody/SimbodyContactPeer.h"

#include <Simbody.h>

namespace sinew::oracle {

PeerSpatialForce simbodyElasticFoundationForce(const PeerMeshContactCase& c) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  GeneralContactSubsystem contacts(system);
  const ContactSetIndex set = contacts.createContactSet();
  const Body::Rigid body(MassProperties(1, Vec3(0), UnitInertia(1)));
  MobilizedBody::Free free(matter.Ground(), Transform(), body, Transform());
  PolygonalMesh mesh;
  mesh.loadObjFile(c.meshFile);
  contacts.addBody(set, free, ContactGeometry::TriangleMesh(mesh), Transform());
  if (c.sphereRadius > 0) {
    contacts.addBody(set, matter.updGround(), ContactGeometry::Sphere(c.sphereRadius),
                     Transform(Vec3(c.sphereCenter[0], c.sphereCenter[1], c.sphereCenter[2])));
  } else {
    contacts.addBody(set, matter.updGround(), ContactGeometry::HalfSpace(),
                     Transform(Rotation(-0.5 * Pi, ZAxis), Vec3(0)));
  }
  ElasticFoundationForce contact(forces, contacts, set);
  contact.setBodyParameters(ContactSurfaceIndex(0), c.stiffness, c.dissipation, c.staticFriction,
                            c.dynamicFriction, c.viscousFriction);
  contact.setTransitionVelocity(c.transitionVelocity);
  State s = system.realizeTopology();
  const Quaternion quaternion(Vec4(c.quaternion[0], c.quaternion[1], c.quaternion[2], c.quaternion[3]));
  free.setQToFitTransform(s, Transform(Rotation(quaternion), Vec3(c.position[0], c.position[1], c.position[2])));
  free.setUToFitVelocity(s, SpatialVec(Vec3(c.angularVelocity[0], c.angularVelocity[1], c.angularVelocity[2]),
                                       Vec3(c.linearVelocity[0], c.linearVelocity[1], c.linearVelocity[2])));
  system.realize(s, Stage::Dynamics);
  const SpatialVec& F = system.getRigidBodyForces(s, Stage::Dynamics)[free.getMobilizedBodyIndex()];
  PeerSpatialForce result;
  for (int i = 0; i < 3; ++i) {
    result.torque[i] = F[0][i];
    result.force[i] = F[1][i];
  }
  return result;
}

}  // namespace sinew::oracle
