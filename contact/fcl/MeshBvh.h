#pragma once
// Internal to contact/: the one place FCL is used. FCL 0.7 builds the bounding-
// volume hierarchy (BVHModel<OBBRSS>) and finds the intersecting triangle pairs
// of two meshes; everything else (depths, signed distances) is ours. This
// header includes no FCL header and passes only Vec3, Mat33, ints and doubles,
// so its callers' Eigen alignment does not matter (contact/CMakeLists.txt).
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "engine/spatial/Spatial.h"

namespace sinew::contact_detail {

/// One node of FCL's hierarchy, copied out once: an oriented box in the mesh
/// frame M. Children are firstChild and firstChild + 1; a leaf holds one face.
struct BvhNode {
  Mat33 R_MB;        ///< the box's axes (columns) in M
  Vec3 p_MB;         ///< the box's centre in M
  Vec3 halfExtents;  ///< along the box's axes
  int firstChild = -1;
  int face = -1;     ///< >= 0 for a leaf
};

/// FCL's result storage for the triangle-pair query, kept between calls (a State
/// cache entry) so that repeated queries reuse its capacity.
class TrianglePairScratch {
 public:
  TrianglePairScratch();
  ~TrianglePairScratch();
  TrianglePairScratch(const TrianglePairScratch&);
  TrianglePairScratch& operator=(const TrianglePairScratch&);
  /// (face of A, face of B) for every intersecting pair, after findIntersectingFaces.
  std::vector<std::pair<int, int>> pairs;

 private:
  friend class MeshBvh;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class MeshBvh {
 public:
  MeshBvh(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& faces);
  ~MeshBvh();
  MeshBvh(const MeshBvh&) = delete;
  MeshBvh& operator=(const MeshBvh&) = delete;

  /// The hierarchy, root first.
  const std::vector<BvhNode>& nodes() const { return nodes_; }

  /// The intersecting triangle pairs of this mesh (A, at identity) and `other`
  /// (B, placed at R_AB, p_AB) into scratch.pairs (FCL's mesh-mesh collide).
  void findIntersectingFaces(const MeshBvh& other, const Mat33& R_AB, const Vec3& p_AB,
                             TrianglePairScratch& scratch) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<BvhNode> nodes_;
};

}  // namespace sinew::contact_detail
