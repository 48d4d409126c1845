#pragma once
// Hunt-Crossley point contact (Simbody's HuntCrossleyForce, as OpenSim's
// HuntCrossleyForce uses it), for sphere-half-space, sphere-sphere and
// sphere-mesh pairs (every two such geometries on different bodies).
//
// Per contact (depth x, normal n from geometry 1 to 2, effective radius R):
//   k_i' = k_i^(2/3)         each geometry's stiffness, as Simbody stores it
//   s1 = k2'/(k1' + k2')     k = k1' s1 (series), c = c1 s1 + c2 (1 - s1)
//   location                 the middle of the overlap, moved by x (1/2 - s1) n
//   fH = (4/3) k x sqrt(R k x) = (4/3) sqrt(R) k^(3/2) x^(3/2)
//   f  = fH (1 + 1.5 c xdot), xdot = (v1 - v2).n at the location; applied when f > 0
//   friction f mu(vs) along the slip (contact/ContactKernels.h), coefficients
//   combined by harmonic mean 2ab/(a+b); PE = (2/5) fH x.
// R: the sphere's radius against a half-space or a mesh (the mesh taken as
// locally flat at the nearest point; Simbody has no sphere-mesh point contact),
// R1 R2/(R1 + R2) for two spheres. Force -F on body 1, +F on body 2.
// Differences from Simbody: friction only when f > 0 (Simbody lets a negative f
// scale the friction).
#include <string>
#include <variant>
#include <vector>

#include "contact/ContactGeometry.h"
#include "engine/system/ForceElement.h"

namespace sinew {

class HuntCrossleyForce final : public ForceElement {
 public:
  explicit HuntCrossleyForce(std::string name = "Hunt-Crossley",
                             double transitionVelocity = 0.01);

  /// Each returns the geometry's index; throws std::logic_error once built and
  /// std::invalid_argument for a negative or non-finite material value.
  int addSphere(ContactSphere sphere, const ContactMaterial& material);
  int addHalfSpace(ContactHalfSpace halfSpace, const ContactMaterial& material);
  int addMesh(ContactMesh mesh, const ContactMaterial& material);

  double getTransitionVelocity() const { return transitionVelocity_; }
  int getNumGeometries() const { return static_cast<int>(geometries_.size()); }
  int getNumPairs() const { return static_cast<int>(pairs_.size()); }

  void allocate(StateLayout& layout) override;
  void calcForces(const MultibodyTree& tree, const State& s,
                  ForceAccumulator& forces) const override;
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;

  /// Forces per pair from the last evaluation (Dynamics stage).
  const std::vector<ContactPairReport>& getPairReports(const State& s) const;

  /// One point contact in G (for tests and reporting).
  struct PointContact {
    double depth = 0;              ///< > 0 when in contact
    Vec3 normal = Vec3::Zero();    ///< unit, from geometry 1 toward geometry 2
    Vec3 location = Vec3::Zero();  ///< the middle of the overlap
    double radius = 0;             ///< effective radius of curvature
  };

 private:
  using Geometry = ContactGeometryEntry;
  int add(Geometry geometry, const std::string& name);
  PointContact findContact(int g1, int g2, const Transform& X_G1, const Transform& X_G2) const;

  double transitionVelocity_;
  std::vector<Geometry> geometries_;
  std::vector<std::pair<int, int>> pairs_;
  bool built_ = false;
  CacheIndex<std::vector<ContactPairReport>> reports_;
};

}  // namespace sinew
