#include "contact/ElasticFoundationForce.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "contact/ContactKernels.h"
#include "contact/ContactTriangleMesh.h"
#include "contact/fcl/MeshBvh.h"

namespace sinew {

/// Per mesh-mesh pair: face labels and the flood-fill queue, sized once.
struct MeshMeshWorkspace {
  enum Label : signed char { kUnvisited = 0, kBoundary, kInside, kOutside };
  std::vector<signed char> labelsA, labelsB;
  std::vector<int> queue;
  contact_detail::TrianglePairScratch scratch;
};

struct ElasticFoundationWorkspace {
  std::vector<ContactPairReport> reports;
  std::vector<MeshMeshWorkspace> meshMesh;
};

namespace {

using contact_detail::BodyMotion;
using Label = MeshMeshWorkspace::Label;

// Marks every face of `mesh` that is inside `other` (labels: kBoundary faces
// given; the rest become kInside or kOutside, one signed-distance query per
// connected component of non-boundary faces). X_OM places mesh M in other's frame O.
void labelFaces(const ContactTriangleMesh& mesh, const ContactTriangleMesh& other,
                const Transform& X_OM, std::vector<signed char>& labels,
                std::vector<int>& queue) {
  const int n = mesh.getNumFaces();
  for (int start = 0; start < n; ++start) {
    if (labels[start] != Label::kUnvisited) continue;
    const bool inside =
        other.findNearestPoint(X_OM * mesh.getFaceCentroid(start)).signedDistance < 0;
    const signed char label = inside ? Label::kInside : Label::kOutside;
    int head = 0, tail = 0;
    queue[tail++] = start;
    labels[start] = label;
    while (head < tail) {
      const int f = queue[head++];
      for (int e = 0; e < 3; ++e) {
        const int g = mesh.getFaceNeighbor(f, e);
        if (labels[g] != Label::kUnvisited) continue;
        labels[g] = label;
        queue[tail++] = g;
      }
    }
  }
}

// The force sink: one spring's force on both bodies, accumulated per pair.
struct ForceSink {
  double transitionVelocity = 0.01;
  ContactPairReport* report = nullptr;
  BodyMotion body1{}, body2{};
  // Velocity of body 2 relative to body 1 at point Q: v21 + w21 x p_GQ.
  Vec3 v21 = Vec3::Zero(), w21 = Vec3::Zero();
  // The pair's force on body 1 and its moment about G's origin, summed locally.
  Vec3 force1 = Vec3::Zero(), moment1 = Vec3::Zero();
  // The normal forces' sum and their first moment (for the mean contact point).
  double normalForce = 0;
  Vec3 weightedPoint_G = Vec3::Zero();
  double energy = 0;
  int springs = 0;

  void beginPair(const BodyMotion& m1, const BodyMotion& m2, ContactPairReport& r) {
    endPair();
    body1 = m1;
    body2 = m2;
    report = &r;
    w21 = m2.w_GB - m1.w_GB;
    v21 = (m2.v_GBo - m2.w_GB.cross(m2.p_GBo)) - (m1.v_GBo - m1.w_GB.cross(m1.p_GBo));
    force1.setZero();
    moment1.setZero();
    normalForce = 0;
    weightedPoint_G.setZero();
    energy = 0;
    springs = 0;
  }
  // Writes the pair's totals, shifted to each body's origin, into its report.
  void endPair() {
    if (report == nullptr) return;
    report->F_G1 = spatialVec(moment1 - body1.p_GBo.cross(force1), force1);
    report->F_G2 = spatialVec(body2.p_GBo.cross(force1) - moment1, -force1);
    report->potentialEnergy = energy;
    report->activeSprings = springs;
    report->normalForce = normalForce;
    report->p_GP = normalForce > 0 ? Vec3(weightedPoint_G / normalForce)
                                   : Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    report = nullptr;
  }
  // Spring at centroid C (of a face on body 1 when meshOnBody1) pressing toward Q.
  void spring(bool meshOnBody1, const Vec3& p_GC, const Vec3& p_GQ, double stiffnessTimesArea,
              const ContactMaterial& m) {
    const Vec3 displacement = p_GQ - p_GC;
    const double x = displacement.norm();
    if (x == 0) return;
    spring(meshOnBody1, p_GQ, x, displacement / x, stiffnessTimesArea, m);
  }
  // The same with the displacement x > 0 and its direction known.
  void spring(bool meshOnBody1, const Vec3& p_GQ, double x, const Vec3& direction,
              double stiffnessTimesArea, const ContactMaterial& m) {
    energy += 0.5 * stiffnessTimesArea * x * x;
    // v: the other body's point Q relative to the mesh body's.
    const Vec3 v21AtQ = v21 + w21.cross(p_GQ);
    const Vec3 v = meshOnBody1 ? v21AtQ : Vec3(-v21AtQ);
    const double vNormal = v.dot(direction);
    const double f = stiffnessTimesArea * x * (1 + m.dissipation * vNormal);
    if (!(f > 0)) return;
    normalForce += f;
    weightedPoint_G += f * p_GQ;
    Vec3 force = f * direction;
    const Vec3 vSlip = v - vNormal * direction;
    const double slipSpeed = vSlip.norm();
    if (slipSpeed != 0) {
      force += (f * contact_detail::frictionPerNormalForce(slipSpeed, transitionVelocity,
                                                           m.staticFriction, m.dynamicFriction,
                                                           m.viscousFriction) /
                slipSpeed) * vSlip;
    }
    const Vec3 onBody1 = meshOnBody1 ? force : Vec3(-force);
    force1 += onBody1;
    moment1 += p_GQ.cross(onBody1);
    ++springs;
  }
};

// The potential-energy sink (Position stage: no velocities).
struct EnergySink {
  double energy = 0;
  void beginPair(const BodyMotion&, const BodyMotion&, ContactPairReport&) {}
  void spring(bool, const Vec3& p_GC, const Vec3& p_GQ, double stiffnessTimesArea,
              const ContactMaterial&) {
    energy += 0.5 * stiffnessTimesArea * (p_GQ - p_GC).squaredNorm();
  }
  void spring(bool, const Vec3&, double x, const Vec3&, double stiffnessTimesArea,
              const ContactMaterial&) {
    energy += 0.5 * stiffnessTimesArea * x * x;
  }
};

// Springs of mesh M (body 1) against the half-space H: depth x_H of each
// centroid, computed in M (the plane carried into M once).
template <class Sink>
void meshHalfSpaceSprings(const ContactTriangleMesh& mesh, const ContactMaterial& m,
                          const Transform& X_GM, const Transform& X_GH, Sink& sink) {
  const Vec3 n_G = X_GH.R().x();  // inward normal of H
  const Vec3 outward_G = -n_G;    // the springs' direction: C toward the surface
  const double offset = n_G.dot(X_GH.p());
  const Vec3 n_M = X_GM.R().transpose() * n_G;
  const double offset_M = offset - n_G.dot(X_GM.p());
  if (n_M.dot(mesh.getBoundingCenter()) + mesh.getBoundingRadius() <= offset_M) return;
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const double depth = n_M.dot(mesh.getFaceCentroid(f)) - offset_M;
    if (depth <= 0) continue;
    const Vec3 p_GQ = X_GM * mesh.getFaceCentroid(f) - depth * n_G;
    sink.spring(true, p_GQ, depth, outward_G, m.stiffness * mesh.getFaceArea(f), m);
  }
}

// Springs of mesh M (body 1) against sphere S: depth R - |C - centre|.
template <class Sink>
void meshSphereSprings(const ContactTriangleMesh& mesh, const ContactMaterial& m,
                       const Transform& X_GM, const Transform& X_GS, double radius,
                       Sink& sink) {
  const Vec3 p_MS = X_GM.inverse() * X_GS.p();
  if ((p_MS - mesh.getBoundingCenter()).norm() >= radius + mesh.getBoundingRadius()) return;
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const Vec3 p_SC_M = mesh.getFaceCentroid(f) - p_MS;
    const double distance2 = p_SC_M.squaredNorm();
    if (distance2 >= radius * radius || distance2 == 0) continue;
    const Vec3 p_GC = X_GM * mesh.getFaceCentroid(f);
    const Vec3 p_SC_G = p_GC - X_GS.p();
    sink.spring(true, p_GC, X_GS.p() + (radius / std::sqrt(distance2)) * p_SC_G,
                m.stiffness * mesh.getFaceArea(f), m);
  }
}

// Springs of mesh M's boundary and inside faces against `other` (frame O), at
// half area.
template <class Sink>
void meshSpringsAgainstMesh(bool meshOnBody1, const ContactTriangleMesh& mesh,
                            const ContactMaterial& m, const Transform& X_GM,
                            const ContactTriangleMesh& other, const Transform& X_GO,
                            const std::vector<signed char>& labels, Sink& sink) {
  const Transform X_OM = X_GO.inverse() * X_GM;
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    if (labels[f] != Label::kBoundary && labels[f] != Label::kInside) continue;
    const ContactTriangleMesh::NearestPoint q =
        other.findNearestPoint(X_OM * mesh.getFaceCentroid(f));
    if (!(q.signedDistance < 0)) continue;
    sink.spring(meshOnBody1, X_GM * mesh.getFaceCentroid(f), X_GO * q.p_MQ,
                0.5 * m.stiffness * mesh.getFaceArea(f), m);
  }
}

}  // namespace

ElasticFoundationForce::ElasticFoundationForce(std::string name, double transitionVelocity)
    : ForceElement(std::move(name)), transitionVelocity_(transitionVelocity) {
  requireTransitionVelocity(getName(), transitionVelocity);
}

void ElasticFoundationForce::requireNotBuilt(const char* caller) const {
  if (built_) {
    throw std::logic_error(getName() + ": " + caller +
                           " after the System was built; add geometry before buildSystem()");
  }
}

int ElasticFoundationForce::addMesh(ContactMesh mesh, const ContactMaterial& material) {
  requireNotBuilt("addMesh");
  requireValidMaterial(getName(), mesh.getName(), material);
  geometries_.push_back({std::move(mesh), material});
  return getNumGeometries() - 1;
}

int ElasticFoundationForce::addHalfSpace(ContactHalfSpace halfSpace) {
  requireNotBuilt("addHalfSpace");
  geometries_.push_back({std::move(halfSpace), {}});
  return getNumGeometries() - 1;
}

int ElasticFoundationForce::addSphere(ContactSphere sphere) {
  requireNotBuilt("addSphere");
  geometries_.push_back({std::move(sphere), {}});
  return getNumGeometries() - 1;
}

const std::string& ElasticFoundationForce::getGeometryName(int g) const {
  return std::visit([](const auto& shape) -> const std::string& { return shape.getName(); },
                    geometries_.at(g).shape);
}

void ElasticFoundationForce::allocate(StateLayout& layout) {
  pairs_.clear();
  ElasticFoundationWorkspace w;
  for (int i = 0; i < getNumGeometries(); ++i) {
    for (int j = i + 1; j < getNumGeometries(); ++j) {
      const Geometry& gi = geometries_[i];
      const Geometry& gj = geometries_[j];
      if (gi.body() == gj.body()) continue;
      const bool iMesh = std::holds_alternative<ContactMesh>(gi.shape);
      const bool jMesh = std::holds_alternative<ContactMesh>(gj.shape);
      if (!iMesh && !jMesh) continue;
      const int mesh = iMesh ? i : j, other = iMesh ? j : i;
      const Geometry& go = geometries_[other];
      Pair pair{PairKind::MeshMesh, mesh, other, -1};
      if (std::holds_alternative<ContactHalfSpace>(go.shape)) {
        pair.kind = PairKind::MeshHalfSpace;
      } else if (std::holds_alternative<ContactSphere>(go.shape)) {
        pair.kind = PairKind::MeshSphere;
      } else {
        pair.workspace = static_cast<int>(w.meshMesh.size());
        const int nA = std::get<ContactMesh>(geometries_[mesh].shape).getMesh().getNumFaces();
        const int nB = std::get<ContactMesh>(go.shape).getMesh().getNumFaces();
        MeshMeshWorkspace& mm = w.meshMesh.emplace_back();
        mm.labelsA.assign(nA, Label::kUnvisited);
        mm.labelsB.assign(nB, Label::kUnvisited);
        mm.queue.assign(std::max(nA, nB), 0);
        mm.scratch.pairs.reserve(static_cast<size_t>(4 * (nA + nB)));
      }
      pairs_.push_back(pair);
      ContactPairReport& r = w.reports.emplace_back();
      r.geometry1 = mesh;
      r.geometry2 = other;
      r.body1 = geometries_[mesh].body();
      r.body2 = go.body();
    }
  }
  workspace_ = layout.addCacheEntry(getName() + " workspace", Stage::Position, std::move(w));
  built_ = true;
}

template <class Sink>
void ElasticFoundationForce::meshMeshSprings(const Pair& pair, const Transform& X_GA,
                                             const Transform& X_GB,
                                             ElasticFoundationWorkspace& w, Sink& sink) const {
  const ContactMesh& meshA = std::get<ContactMesh>(geometries_[pair.mesh].shape);
  const ContactMesh& meshB = std::get<ContactMesh>(geometries_[pair.other].shape);
  const ContactTriangleMesh& a = meshA.getMesh();
  const ContactTriangleMesh& b = meshB.getMesh();
  const Transform X_AB = X_GA.inverse() * X_GB;
  if ((X_AB * b.getBoundingCenter() - a.getBoundingCenter()).norm() >=
      a.getBoundingRadius() + b.getBoundingRadius()) {
    return;
  }
  MeshMeshWorkspace& mm = w.meshMesh[pair.workspace];
  a.getBvh().findIntersectingFaces(b.getBvh(), X_AB.R().matrix(), X_AB.p(), mm.scratch);
  if (mm.scratch.pairs.empty()) return;
  std::fill(mm.labelsA.begin(), mm.labelsA.end(), Label::kUnvisited);
  std::fill(mm.labelsB.begin(), mm.labelsB.end(), Label::kUnvisited);
  for (const auto& [faceA, faceB] : mm.scratch.pairs) {
    mm.labelsA[faceA] = Label::kBoundary;
    mm.labelsB[faceB] = Label::kBoundary;
  }
  labelFaces(a, b, X_AB.inverse(), mm.labelsA, mm.queue);
  labelFaces(b, a, X_AB, mm.labelsB, mm.queue);
  const ContactMaterial& mA = geometries_[pair.mesh].material;
  const ContactMaterial& mB = geometries_[pair.other].material;
  meshSpringsAgainstMesh(true, a, mA, X_GA, b, X_GB, mm.labelsA, sink);
  meshSpringsAgainstMesh(false, b, mB, X_GB, a, X_GA, mm.labelsB, sink);
}

template <class Sink>
void ElasticFoundationForce::forEachSpring(const MultibodyTree& tree, const State& s,
                                           ElasticFoundationWorkspace& w, Sink&& sink) const {
  for (size_t i = 0; i < pairs_.size(); ++i) {
    const Pair& pair = pairs_[i];
    const Geometry& g1 = geometries_[pair.mesh];
    const Geometry& g2 = geometries_[pair.other];
    ContactPairReport& report = w.reports[i];
    sink.beginPair(BodyMotion::of(tree, s, report.body1), BodyMotion::of(tree, s, report.body2),
                   report);
    const Transform X_G1 = tree.getBodyTransform(s, report.body1) * g1.X_BG();
    const Transform X_G2 = tree.getBodyTransform(s, report.body2) * g2.X_BG();
    const ContactTriangleMesh& mesh = std::get<ContactMesh>(g1.shape).getMesh();
    switch (pair.kind) {
      case PairKind::MeshHalfSpace:
        meshHalfSpaceSprings(mesh, g1.material, X_G1, X_G2, sink);
        break;
      case PairKind::MeshSphere:
        meshSphereSprings(mesh, g1.material, X_G1, X_G2,
                          std::get<ContactSphere>(g2.shape).getRadius(), sink);
        break;
      case PairKind::MeshMesh:
        meshMeshSprings(pair, X_G1, X_G2, w, sink);
        break;
    }
  }
}

void ElasticFoundationForce::calcForces(const MultibodyTree& tree, const State& s,
                                        ForceAccumulator& forces) const {
  ElasticFoundationWorkspace& w = s.updCacheEntry(workspace_);
  ForceSink sink;
  sink.transitionVelocity = transitionVelocity_;
  forEachSpring(tree, s, w, sink);
  sink.endPair();
  for (const ContactPairReport& r : w.reports) {
    forces.bodyForces_G[r.body1.value] += r.F_G1;
    forces.bodyForces_G[r.body2.value] += r.F_G2;
  }
}

double ElasticFoundationForce::calcPotentialEnergy(const MultibodyTree& tree,
                                                   const State& s) const {
  EnergySink sink;
  forEachSpring(tree, s, s.updCacheEntry(workspace_), sink);
  return sink.energy;
}

const std::vector<ContactPairReport>& ElasticFoundationForce::getPairReports(
    const State& s) const {
  s.requireStage(Stage::Dynamics, "ElasticFoundationForce::getPairReports");
  return s.getCacheEntry(workspace_).reports;
}

}  // namespace sinew
