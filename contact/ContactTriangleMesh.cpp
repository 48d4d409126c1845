#include "contact/ContactTriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "contact/fcl/MeshBvh.h"
#include "io/mesh/MeshReader.h"

namespace sinew {
namespace {

[[noreturn]] void failMesh(const std::string& source, const std::string& what) {
  throw std::invalid_argument("contact mesh " + source + ": " + what);
}

std::uint64_t directedEdgeKey(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

// Feature of a triangle a closest point lies on: vertex i, edge i (vertex i to
// i+1) or the face.
enum class Feature { Vertex0, Vertex1, Vertex2, Edge0, Edge1, Edge2, Face };

// Closest point Q on triangle (a, b, c) to P and the feature holding it, by
// Voronoi regions (Ericson 2005, Real-Time Collision Detection, 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            Feature& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { feature = Feature::Vertex0; return a; }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { feature = Feature::Vertex1; return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    feature = Feature::Edge0;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { feature = Feature::Vertex2; return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    feature = Feature::Edge2;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    feature = Feature::Edge1;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  feature = Feature::Face;
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// Squared distance from P to an oriented box (zero inside).
double distanceSquaredToBox(const contact_detail::BvhNode& box, const Vec3& p_MP) {
  const Vec3 local = box.R_MB.transpose() * (p_MP - box.p_MB);
  const Vec3 outside = (local.cwiseAbs() - box.halfExtents).cwiseMax(0.0);
  return outside.squaredNorm();
}

}  // namespace

ContactTriangleMesh::ContactTriangleMesh(const io::Mesh& mesh, std::string source)
    : source_(std::move(source)), vertices_(mesh.vertices), faces_(mesh.triangles) {
  if (faces_.size() < 4) {
    std::ostringstream out;
    out << "a closed mesh needs at least 4 triangles; got " << faces_.size();
    failMesh(source_, out.str());
  }
  for (size_t f = 0; f < faces_.size(); ++f) {
    for (int v : faces_[f]) {
      if (v < 0 || v >= getNumVertices()) {
        std::ostringstream out;
        out << "face " << f << " refers to vertex " << v << "; expected 0 to "
            << getNumVertices() - 1;
        failMesh(source_, out.str());
      }
    }
  }
  computeFaceData();
  checkAndBuildTopology();
  computePseudoNormals();
  bvh_ = std::make_unique<contact_detail::MeshBvh>(vertices_, faces_);
}

ContactTriangleMesh::~ContactTriangleMesh() = default;

std::shared_ptr<const ContactTriangleMesh> ContactTriangleMesh::fromFile(
    const std::filesystem::path& path) {
  return std::make_shared<const ContactTriangleMesh>(io::readMesh(path), path.string());
}

void ContactTriangleMesh::computeFaceData() {
  const size_t n = faces_.size();
  centroids_.resize(n);
  normals_.resize(n);
  areas_.resize(n);
  volume_ = surfaceArea_ = 0;
  for (size_t f = 0; f < n; ++f) {
    const Vec3& a = vertices_[faces_[f][0]];
    const Vec3& b = vertices_[faces_[f][1]];
    const Vec3& c = vertices_[faces_[f][2]];
    const Vec3 cross = (b - a).cross(c - a);
    const double twiceArea = cross.norm();
    if (!(twiceArea > 0) || !std::isfinite(twiceArea)) {
      std::ostringstream out;
      out << "face " << f << " (vertices " << faces_[f][0] << ", " << faces_[f][1] << ", "
          << faces_[f][2] << ") has zero area; remove degenerate triangles";
      failMesh(source_, out.str());
    }
    centroids_[f] = (a + b + c) / 3;
    normals_[f] = cross / twiceArea;
    areas_[f] = 0.5 * twiceArea;
    surfaceArea_ += areas_[f];
    volume_ += a.dot(b.cross(c)) / 6;
  }
  boundingCenter_ = Vec3::Zero();
  for (const Vec3& v : vertices_) boundingCenter_ += v;
  boundingCenter_ /= static_cast<double>(vertices_.size());
  boundingRadius_ = 0;
  for (const Vec3& v : vertices_) {
    boundingRadius_ = std::max(boundingRadius_, (v - boundingCenter_).norm());
  }
}

void ContactTriangleMesh::checkAndBuildTopology() {
  // Every directed edge once (else two faces traverse it the same way, or more
  // than two faces share it); its reverse once (else the mesh has a hole).
  std::unordered_map<std::uint64_t, int> edgeOwner;  // directed edge -> 3 f + i
  edgeOwner.reserve(3 * faces_.size());
  for (size_t f = 0; f < faces_.size(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const int from = faces_[f][i], to = faces_[f][(i + 1) % 3];
      const auto [it, inserted] =
          edgeOwner.emplace(directedEdgeKey(from, to), static_cast<int>(3 * f) + i);
      if (!inserted) {
        std::ostringstream out;
        out << "faces " << it->second / 3 << " and " << f << " both traverse edge " << from
            << " -> " << to
            << " in the same direction: the faces are not consistently oriented (a flipped "
               "face?) or more than two faces share the edge";
        failMesh(source_, out.str());
      }
    }
  }
  neighbors_.assign(faces_.size(), {-1, -1, -1});
  for (size_t f = 0; f < faces_.size(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const int from = faces_[f][i], to = faces_[f][(i + 1) % 3];
      const auto twin = edgeOwner.find(directedEdgeKey(to, from));
      if (twin == edgeOwner.end()) {
        std::ostringstream out;
        out << "edge " << from << " - " << to << " of face " << f
            << " belongs to no other face: the mesh is not closed (a hole?); "
               "contact meshes must be closed surfaces";
        failMesh(source_, out.str());
      }
      neighbors_[f][i] = twin->second / 3;
    }
  }
  if (!(volume_ > 0)) {
    std::ostringstream out;
    out << "the enclosed volume is " << volume_
        << ", expected positive: the faces are oriented inward; reverse every triangle's "
           "vertex order";
    failMesh(source_, out.str());
  }
}

void ContactTriangleMesh::computePseudoNormals() {
  edgeNormals_.resize(faces_.size());
  vertexNormals_.assign(vertices_.size(), Vec3::Zero());
  for (size_t f = 0; f < faces_.size(); ++f) {
    for (int i = 0; i < 3; ++i) {
      edgeNormals_[f][i] = (normals_[f] + normals_[neighbors_[f][i]]).normalized();
      const Vec3& corner = vertices_[faces_[f][i]];
      const Vec3 e1 = (vertices_[faces_[f][(i + 1) % 3]] - corner).normalized();
      const Vec3 e2 = (vertices_[faces_[f][(i + 2) % 3]] - corner).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      vertexNormals_[faces_[f][i]] += angle * normals_[f];
    }
  }
  for (Vec3& n : vertexNormals_) {
    if (n.squaredNorm() > 0) n.normalize();
  }
}

void ContactTriangleMesh::closestOnFace(int f, const Vec3& p_MP, NearestPoint& best,
                                        double& bestDistance2) const {
  const std::array<int, 3>& v = faces_[f];
  Feature feature = Feature::Face;
  const Vec3 q = closestPointOnTriangle(p_MP, vertices_[v[0]], vertices_[v[1]], vertices_[v[2]],
                                        feature);
  const double d2 = (p_MP - q).squaredNorm();
  if (d2 >= bestDistance2) return;
  bestDistance2 = d2;
  const int k = static_cast<int>(feature);
  const Vec3& pseudoNormal = k <= 2   ? vertexNormals_[v[k]]
                             : k <= 5 ? edgeNormals_[f][k - 3]
                                      : normals_[f];
  const double distance = std::sqrt(d2);
  best.p_MQ = q;
  best.face = f;
  best.signedDistance = (p_MP - q).dot(pseudoNormal) < 0 ? -distance : distance;
}

ContactTriangleMesh::NearestPoint ContactTriangleMesh::findNearestPoint(
    const Vec3& p_MP) const {
  struct Pending {
    int node;
    double lowerBound2;
  };
  constexpr int kMaxPending = 256;  // depth-first: at most one pending sibling per level
  std::array<Pending, kMaxPending> pending;
  const std::vector<contact_detail::BvhNode>& nodes = bvh_->nodes();
  NearestPoint best;
  double bestDistance2 = std::numeric_limits<double>::infinity();
  int count = 0;
  pending[count++] = {0, 0.0};
  while (count > 0) {
    const Pending next = pending[--count];
    if (next.lowerBound2 >= bestDistance2) continue;
    const contact_detail::BvhNode& node = nodes[next.node];
    if (node.face >= 0) {
      closestOnFace(node.face, p_MP, best, bestDistance2);
      continue;
    }
    const int left = node.firstChild, right = node.firstChild + 1;
    const double dLeft = distanceSquaredToBox(nodes[left], p_MP);
    const double dRight = distanceSquaredToBox(nodes[right], p_MP);
    if (count + 2 > kMaxPending) {  // never seen: FCL's trees are far shallower
      throw std::logic_error("ContactTriangleMesh::findNearestPoint: hierarchy too deep");
    }
    // The nearer child is popped first.
    if (dLeft <= dRight) {
      pending[count++] = {right, dRight};
      pending[count++] = {left, dLeft};
    } else {
      pending[count++] = {left, dLeft};
      pending[count++] = {right, dRight};
    }
  }
  return best;
}

ContactTriangleMesh::NearestPoint ContactTriangleMesh::findNearestPointBruteForce(
    const Vec3& p_MP) const {
  NearestPoint best;
  double bestDistance2 = std::numeric_limits<double>::infinity();
  for (int f = 0; f < getNumFaces(); ++f) closestOnFace(f, p_MP, best, bestDistance2);
  return best;
}

}  // namespace sinew
