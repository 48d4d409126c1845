#include "engine/forces/Gravity.h"

namespace sinew {

void Gravity::calcForces(const MultibodyTree& tree, const State& s,
                         ForceAccumulator& forces) const {
  const TreeCache& c = tree.getCache(s);
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const SpatialInertia& M = c.position[b].M_Bo_G;
    const Vec3 f = M.mass * g_G_;
    forces.bodyForces_G[b].head<3>() += M.c.cross(f);
    forces.bodyForces_G[b].tail<3>() += f;
  }
}

double Gravity::calcPotentialEnergy(const MultibodyTree& tree, const State& s) const {
  const TreeCache& c = tree.getCache(s);
  double pe = 0;
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const SpatialInertia& M = c.position[b].M_Bo_G;
    pe -= M.mass * g_G_.dot(c.position[b].X_GB.p() + M.c);
  }
  return pe;
}

}  // namespace sinew
