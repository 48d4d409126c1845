// Composite-rigid-body mass matrix (Featherstone 2008, Table 6.2, ground-frame
// form), lazily cached until q changes.
#include "engine/tree/MultibodyTree.h"

namespace sinew {

const Matrix& MultibodyTree::getMassMatrix(const State& s) const {
  s.requireStage(Stage::Position, "MultibodyTree::getMassMatrix");
  MassMatrixCache& cache = s.updCacheEntry(massMatrixIndex_);
  if (!s.isCacheEntryValid(massMatrixIndex_)) {
    calcM(s, cache.M);
    ++cache.evaluations;
    s.markCacheEntryValid(massMatrixIndex_);
  }
  return cache.M;
}

void MultibodyTree::calcM(const State& s, Matrix& M) const {
  s.requireStage(Stage::Position, "MultibodyTree::calcM");
  TreeCache& c = updCache(s);
  M.setZero(nu_, nu_);
  auto& composite = c.scratchInertias;  // sized once, so calcM allocates nothing
  for (int b = 0; b < getNumBodies(); ++b) composite[b].assign(c.position[b].M_Bo_G);
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    composite[b].addShiftedTo(composite[bodies_[b].parent], c.position[b].p_PoBo_G);
  }
  using ForceColumns = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    if (body.nu == 0) continue;
    const auto H_b = c.position[b].H_GB.leftCols(body.nu);
    ForceColumns F(6, body.nu);
    for (int j = 0; j < body.nu; ++j) F.col(j) = composite[b] * SpatialVec(H_b.col(j));
    M.block(body.uStart, body.uStart, body.nu, body.nu) = H_b.transpose() * F;
    for (BodyIndex child = BodyIndex(b); bodies_[child].parent != kGround;) {
      const Vec3& p = c.position[child].p_PoBo_G;  // F_P = phi(p) F, in place
      for (int j = 0; j < body.nu; ++j) {
        const Vec3 f = F.col(j).tail<3>();
        F.col(j).head<3>() += p.cross(f);
      }
      child = bodies_[child].parent;
      const Body& ancestor = bodies_[child];
      if (ancestor.nu == 0) continue;
      const auto block = (c.position[child].H_GB.leftCols(ancestor.nu).transpose() * F).eval();
      M.block(ancestor.uStart, body.uStart, ancestor.nu, body.nu) = block;
      M.block(body.uStart, ancestor.uStart, body.nu, ancestor.nu) = block.transpose();
    }
  }
}

}  // namespace sinew
