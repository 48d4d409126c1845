// The Simbody side of SimbodyContactPeer.h (C++17; Simbody headers only here).
#include "tests/oracle/simbody/SimbodyContactPeer.h"

#include "tests/oracle/simbody/SimbodyMeshContact.h"

namespace sinew::oracle {

PeerSpatialForce simbodyElasticFoundationForce(const PeerMeshContactCase& c) {
  using namespace SimTK;
  const MassProperties unit(1, Vec3(0), UnitInertia(1));
  SimbodyMeshContact model =
      c.sphereRadius > 0
          ? SimbodyMeshContact(c.meshFile, unit, ContactGeometry::Sphere(c.sphereRadius),
                               Transform(Vec3(c.sphereCenter[0], c.sphereCenter[1], c.sphereCenter[2])))
          : SimbodyMeshContact(c.meshFile, unit, ContactGeometry::HalfSpace(), SimbodyMeshContact::floorFrame());
  model.setMaterial(c.stiffness, c.dissipation, c.staticFriction, c.dynamicFriction, c.viscousFriction,
                    c.transitionVelocity);
  State s = model.system().realizeTopology();
  const Quaternion quaternion(Vec4(c.quaternion[0], c.quaternion[1], c.quaternion[2], c.quaternion[3]));
  model.body().setQToFitTransform(
      s, Transform(Rotation(quaternion), Vec3(c.position[0], c.position[1], c.position[2])));
  model.body().setUToFitVelocity(
      s, SpatialVec(Vec3(c.angularVelocity[0], c.angularVelocity[1], c.angularVelocity[2]),
                    Vec3(c.linearVelocity[0], c.linearVelocity[1], c.linearVelocity[2])));
  model.system().realize(s, Stage::Dynamics);
  const SpatialVec& F = model.bodyForce(s);
  PeerSpatialForce result;
  for (int i = 0; i < 3; ++i) {
    result.torque[i] = F[0][i];
    result.force[i] = F[1][i];
  }
  return result;
}

}  // namespace sinew::oracle
