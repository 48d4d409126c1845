#pragma once
// A closed, outward-oriented triangle mesh prepared for contact: per-face
// centroid, area, unit normal and neighbours, the pseudo-normals that give a
// point's signed distance its sign (Baerentzen & Aanaes 2005: face, edge and
// angle-weighted vertex normals), and FCL's bounding-volume hierarchy (kept
// behind contact/fcl/MeshBvh.h). Everything is in the mesh frame M and is never
// rebuilt; a ContactTriangleMesh is immutable and shared by its ContactMeshes.
//
// Checked on construction (std::invalid_argument naming the source and the
// first bad edge or face):
//   closed                  every edge is shared by exactly two faces
//   consistently oriented   the two faces traverse a shared edge in opposite directions
//   outward                 the enclosed volume is positive (counter-clockwise seen from outside)
//   no degenerate faces     every face has a positive area
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/spatial/Spatial.h"
#include "io/mesh/Mesh.h"

namespace sinew {

namespace contact_detail {
class MeshBvh;
}

class ContactTriangleMesh {
 public:
  /// `source` (a path or a description) names the mesh in messages.
  ContactTriangleMesh(const io::Mesh& mesh, std::string source);
  /// Reads .obj, .stl or .vtp (io/mesh/MeshReader.h) and checks it.
  static std::shared_ptr<const ContactTriangleMesh> fromFile(const std::filesystem::path& path);
  ~ContactTriangleMesh();
  ContactTriangleMesh(const ContactTriangleMesh&) = delete;
  ContactTriangleMesh& operator=(const ContactTriangleMesh&) = delete;

  const std::string& getSource() const { return source_; }
  int getNumFaces() const { return static_cast<int>(faces_.size()); }
  int getNumVertices() const { return static_cast<int>(vertices_.size()); }
  const std::vector<Vec3>& getVertices() const { return vertices_; }
  const std::array<int, 3>& getFace(int f) const { return faces_[f]; }
  const Vec3& getFaceCentroid(int f) const { return centroids_[f]; }  ///< in M
  double getFaceArea(int f) const { return areas_[f]; }
  const Vec3& getFaceNormal(int f) const { return normals_[f]; }      ///< outward, unit, in M
  /// The face across edge i (vertex i to vertex i+1) of face f.
  int getFaceNeighbor(int f, int edge) const { return neighbors_[f][edge]; }
  double getVolume() const { return volume_; }
  double getSurfaceArea() const { return surfaceArea_; }
  /// A sphere holding every vertex (centre in M).
  const Vec3& getBoundingCenter() const { return boundingCenter_; }
  double getBoundingRadius() const { return boundingRadius_; }

  /// The nearest surface point to point P, and P's signed distance (negative inside).
  struct NearestPoint {
    Vec3 p_MQ = Vec3::Zero();  ///< nearest point Q on the surface, in M
    double signedDistance = 0;
    int face = -1;
  };
  /// Exact: branch-and-bound descent of the hierarchy's oriented boxes, the
  /// closest point on each candidate triangle (Ericson 2005, 5.1.5), the sign
  /// from the pseudo-normal of the feature it lies on. Allocates nothing.
  NearestPoint findNearestPoint(const Vec3& p_MP) const;
  /// The same by testing every face (for tests).
  NearestPoint findNearestPointBruteForce(const Vec3& p_MP) const;

  const contact_detail::MeshBvh& getBvh() const { return *bvh_; }

 private:
  void checkAndBuildTopology();
  void computeFaceData();
  void computePseudoNormals();
  void closestOnFace(int f, const Vec3& p_MP, NearestPoint& best, double& bestDistance2) const;

  std::string source_;
  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 3>> faces_;
  std::vector<Vec3> centroids_, normals_;
  std::vector<double> areas_;
  std::vector<std::array<int, 3>> neighbors_;
  std::vector<std::array<Vec3, 3>> edgeNormals_;  ///< per face and edge: n_f + n_neighbour, unit
  std::vector<Vec3> vertexNormals_;               ///< angle-weighted, unit
  double volume_ = 0, surfaceArea_ = 0;
  Vec3 boundingCenter_ = Vec3::Zero();
  double boundingRadius_ = 0;
  std::unique_ptr<contact_detail::MeshBvh> bvh_;
};

}  // namespace sinew
