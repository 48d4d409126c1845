#pragma once
// Simbody 3.7's ElasticFoundationForce on one contact: a triangle mesh (read from
// an .obj file) on a free body, against a half-space or a sphere fixed on ground.
// Plain C++17 (no Simbody or engine types), shared by the C++20 oracle test and the
// C++17 Simbody side (SimbodyContactPeer.cpp).
#include <array>
#include <string>

namespace sinew::oracle {

struct PeerMeshContactCase {
  std::string meshFile;
  std::array<double, 4> quaternion{1, 0, 0, 0};  ///< R_GB as (w, x, y, z)
  std::array<double, 3> position{};              ///< p_GB
  std::array<double, 3> angularVelocity{};       ///< w_GB, in G
  std::array<double, 3> linearVelocity{};        ///< v of the body origin, in G
  double stiffness = 0, dissipation = 0, staticFriction = 0, dynamicFriction = 0,
         viscousFriction = 0, transitionVelocity = 0.01;
  /// The other geometry on ground: the half-space x > 0 of a frame rotated -90 deg
  /// about z (the floor y < 0), or, with sphereRadius > 0, a sphere at sphereCenter.
  double sphereRadius = 0;
  std::array<double, 3> sphereCenter{};
};

/// The spatial force Simbody applies to the mesh's body: torque about the body
/// origin and force, in G (Stage::Dynamics; there is no gravity).
struct PeerSpatialForce {
  std::array<double, 3> torque{}, force{};
};

PeerSpatialForce simbodyElasticFoundationForce(const PeerMeshContactCase& c);

}  // namespace sinew::oracle
