#pragma once
// Elastic-foundation contact (Simbody's ElasticFoundationForce, as OpenSim's
// ElasticFoundationForce uses it): a bed of independent springs, one at the
// centroid C of every mesh face, each pressing on the other geometry.
//
// Per spring (face area A, mesh material k, c, mu_s, mu_d, mu_v):
//   Q      the nearest point of the other surface to C, when C is inside it
//   x      |Q - C|, the displacement; d = (Q - C)/x the force direction
//   v      velocity of Q on the other body minus that on the mesh body; vn = v.d
//   f      k A x (1 + c vn), applied only when f > 0 (no adhesion)
//   ft     f mu(vs) along the slip (v - vn d), contact/ContactKernels.h
//   the force f d + ft acts on the mesh body at Q, its opposite on the other body;
//   potential energy 1/2 k A x^2 for every spring inside.
// Pairs (every two geometries on different bodies, at least one a mesh):
//   mesh-half-space and mesh-sphere   a loop over the faces, depth in closed form
//   mesh-mesh                         both meshes carry springs at half area; faces
//      that cross the other surface come from FCL's triangle-pair query, faces
//      wholly inside from a flood fill over face adjacency (one signed-distance
//      query per connected component); the depth is the exact signed distance
//      (ContactTriangleMesh::findNearestPoint). Full containment without any
//      crossing gives no force, as in Simbody.
// Nothing allocates during an evaluation once the State exists (a cache entry
// holds the workspace). Reporting: getPairReports() after Dynamics.
#include <string>
#include <variant>
#include <vector>

#include "contact/ContactGeometry.h"
#include "engine/system/ForceElement.h"

namespace sinew {

struct ElasticFoundationWorkspace;

class ElasticFoundationForce final : public ForceElement {
 public:
  /// transitionVelocity: the slip speed of peak (static) friction, m/s (> 0).
  explicit ElasticFoundationForce(std::string name = "elastic foundation",
                                  double transitionVelocity = 0.01);

  /// Each returns the geometry's index. Only meshes carry springs, so only
  /// they take a material. Throws std::logic_error once the System is built.
  int addMesh(ContactMesh mesh, const ContactMaterial& material);
  int addHalfSpace(ContactHalfSpace halfSpace);
  int addSphere(ContactSphere sphere);

  double getTransitionVelocity() const { return transitionVelocity_; }
  int getNumGeometries() const { return static_cast<int>(geometries_.size()); }
  const std::string& getGeometryName(int g) const;
  /// The contact pairs (formed when the System is built).
  int getNumPairs() const { return static_cast<int>(pairs_.size()); }

  void allocate(StateLayout& layout) override;
  void calcForces(const MultibodyTree& tree, const State& s,
                  ForceAccumulator& forces) const override;
  double calcPotentialEnergy(const MultibodyTree& tree, const State& s) const override;

  /// Forces and springs per pair from the last evaluation (Dynamics stage).
  const std::vector<ContactPairReport>& getPairReports(const State& s) const;

  enum class PairKind { MeshHalfSpace, MeshSphere, MeshMesh };
  struct Pair {
    PairKind kind;
    int mesh;       ///< geometry index of the (first) mesh: body 1 of the report
    int other;      ///< the half-space, sphere or second mesh: body 2
    int workspace;  ///< mesh-mesh pairs: index of their flood-fill workspace, else -1
  };

 private:
  using Geometry = ContactGeometryEntry;
  template <class Sink>
  void forEachSpring(const MultibodyTree& tree, const State& s, ElasticFoundationWorkspace& w,
                     Sink&& sink) const;
  template <class Sink>
  void meshMeshSprings(const Pair& pair, const Transform& X_GA, const Transform& X_GB,
                       ElasticFoundationWorkspace& w, Sink& sink) const;
  void requireNotBuilt(const char* caller) const;

  double transitionVelocity_;
  std::vector<Geometry> geometries_;
  std::vector<Pair> pairs_;
  bool built_ = false;
  CacheIndex<ElasticFoundationWorkspace> workspace_;
};

}  // namespace sinew
