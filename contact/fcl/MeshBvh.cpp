// FCL 0.7 (Debian): BVHModel<OBBRSS> and the mesh-mesh collide. Measured facts
// behind the choices: the oriented types never copy the model per query; with
// enable_contact = false one Contact per intersecting triangle pair is reported
// (b1 of o1, b2 of o2), and its pos/normal/depth are left uninitialised.
#include "contact/fcl/MeshBvh.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <stdexcept>

namespace sinew::contact_detail {

using FclMesh = fcl::BVHModel<fcl::OBBRSSd>;

struct MeshBvh::Impl {
  FclMesh model;
};

struct TrianglePairScratch::Impl {
  fcl::CollisionResultd result;
};

TrianglePairScratch::TrianglePairScratch() : impl_(std::make_unique<Impl>()) {}
TrianglePairScratch::~TrianglePairScratch() = default;
TrianglePairScratch::TrianglePairScratch(const TrianglePairScratch& other)
    : pairs(other.pairs), impl_(std::make_unique<Impl>()) {}
TrianglePairScratch& TrianglePairScratch::operator=(const TrianglePairScratch& other) {
  pairs = other.pairs;
  return *this;
}

MeshBvh::MeshBvh(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& faces)
    : impl_(std::make_unique<Impl>()) {
  std::vector<fcl::Vector3d> points(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(faces.size());
  for (const auto& f : faces) triangles.emplace_back(f[0], f[1], f[2]);
  FclMesh& model = impl_->model;
  if (model.beginModel(static_cast<int>(faces.size()), static_cast<int>(vertices.size())) !=
          fcl::BVH_OK ||
      model.addSubModel(points, triangles) != fcl::BVH_OK || model.endModel() != fcl::BVH_OK) {
    throw std::runtime_error("MeshBvh: FCL could not build the bounding-volume hierarchy");
  }
  nodes_.resize(static_cast<size_t>(model.getNumBVs()));
  for (int i = 0; i < model.getNumBVs(); ++i) {
    const fcl::BVNode<fcl::OBBRSSd>& node = model.getBV(i);
    BvhNode& out = nodes_[static_cast<size_t>(i)];
    out.R_MB = node.bv.obb.axis;
    out.p_MB = node.bv.obb.To;
    out.halfExtents = node.bv.obb.extent;
    if (node.isLeaf()) {
      out.face = node.primitiveId();
    } else {
      out.firstChild = node.leftChild();
    }
  }
}

MeshBvh::~MeshBvh() = default;

void MeshBvh::findIntersectingFaces(const MeshBvh& other, const Mat33& R_AB, const Vec3& p_AB,
                                    TrianglePairScratch& scratch) const {
  fcl::CollisionRequestd request(1 << 30, false);
  fcl::CollisionResultd& result = scratch.impl_->result;
  result.clear();
  fcl::Transform3d X_AB = fcl::Transform3d::Identity();
  X_AB.linear() = R_AB;
  X_AB.translation() = p_AB;
  fcl::collide(&impl_->model, fcl::Transform3d::Identity(), &other.impl_->model, X_AB, request,
               result);
  scratch.pairs.clear();
  for (size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    // o1 is the first argument here (both are meshes, so FCL does not swap).
    scratch.pairs.emplace_back(c.b1, c.b2);
  }
}

}  // namespace sinew::contact_detail
