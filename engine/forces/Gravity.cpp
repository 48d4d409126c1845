#include "engine/forces/Gravity.h"

namespace sinew {

void Gravity::calcForces(const MultibodyTree& tree, const State& s,
                         ForceAccumulator& forces) const {
  // Per body: f = m g at the mass center, i.e. [c x f; f] about Bo.
  // Locals, so that the stores below cannot alias them (or the tree's vectors).
  const BodyPositionCache* position = tree.getCache(s).position.data();
  const int numBodies = tree.getNumBodies();
  const Vec3 g = g_G_;
  SpatialVec* F = forces.bodyForces_G.data();
  for (int b = 1; b < numBodies; ++b) {
    const SpatialInertia& M = position[b].M_Bo_G;
    const Vec3 f = M.mass * g;
    F[b].head<3>() += M.c.cross(f);
    F[b].tail<3>() += f;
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
