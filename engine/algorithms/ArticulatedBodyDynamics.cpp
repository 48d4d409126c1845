// Articulated-body forward dynamics in O(n) (Featherstone 2008, Table 7.1, in
// the ground-frame form of Jain 2011, Algorithm 7.1) and M^-1 v with the same
// articulated inertias.
#include "engine/tree/MultibodyTree.h"

namespace sinew {
namespace {

template <int N>
void articulatedKernelMobile(int nu, const BodyPositionCache& pc, BodyArticulatedCache& ac);
template <int N>
void biasForceKernelMobile(int nu, const BodyPositionCache& pc, const BodyArticulatedCache& ac,
                           const double* tau, BodyAccelerationCache& acc, double* nuOut);

// Inputs: P (complete: body inertia plus children), H. Outputs: D^-1, G = P H
// D^-1 and P+ = P - G H^T P, which is what the parent sees through the joint.
template <int N>
void articulatedKernel(int nu, const BodyPositionCache& pc, BodyArticulatedCache& ac) {
  if constexpr (N == 0) {
    ac.Pplus = ac.P;
  } else {
    articulatedKernelMobile<N>(nu, pc, ac);
  }
}

template <int N>
void articulatedKernelMobile(int nu, const BodyPositionCache& pc, BodyArticulatedCache& ac) {
  const auto H = firstColumns<N>(pc.H_GB, nu);
  const ArticulatedInertia& P = ac.P;
  JointMatrix<N> PH(6, nu);
  PH.template topRows<3>().noalias() = P.A * H.template topRows<3>();
  PH.template topRows<3>().noalias() += P.B * H.template bottomRows<3>();
  PH.template bottomRows<3>().noalias() = P.B.transpose() * H.template topRows<3>();
  PH.template bottomRows<3>().noalias() += P.C * H.template bottomRows<3>();
  const JointSquare<N> D = H.transpose() * PH;
  auto DInv = leadingBlock<N>(ac.DInv, nu);
  DInv = D.inverse();
  auto G = firstColumns<N>(ac.G, nu);
  G.noalias() = PH * DInv;
  ac.Pplus.A.noalias() = P.A - G.template topRows<3>() * PH.template topRows<3>().transpose();
  ac.Pplus.B.noalias() = P.B - G.template topRows<3>() * PH.template bottomRows<3>().transpose();
  ac.Pplus.C.noalias() =
      P.C - G.template bottomRows<3>() * PH.template bottomRows<3>().transpose();
}

// Inward step of the bias-force pass: eps = tau - H^T z, nu = D^-1 eps,
// z+ = z + G eps. Writes nu into `nuOut` (the body's slots).
template <int N>
void biasForceKernel(int nu, const BodyPositionCache& pc, const BodyArticulatedCache& ac,
                     const double* tau, BodyAccelerationCache& acc, double* nuOut) {
  if constexpr (N == 0) {
    acc.zPlus = acc.z;
  } else {
    biasForceKernelMobile<N>(nu, pc, ac, tau, acc, nuOut);
  }
}

template <int N>
void biasForceKernelMobile(int nu, const BodyPositionCache& pc, const BodyArticulatedCache& ac,
                           const double* tau, BodyAccelerationCache& acc, double* nuOut) {
  const auto H = firstColumns<N>(pc.H_GB, nu);
  const Eigen::Map<const JointVector<N>> tauB(tau, nu);
  const JointVector<N> eps = tauB - H.transpose() * acc.z;
  Eigen::Map<JointVector<N>>(nuOut, nu).noalias() = leadingBlock<N>(ac.DInv, nu) * eps;
  acc.zPlus = acc.z;
  acc.zPlus.noalias() += firstColumns<N>(ac.G, nu) * eps;
}

// Outward step: udot = nu - G^T A+, A = A+ + H udot + a, with A+ = phi^T A_P.
template <int N>
void accelerationKernel(int nu, const BodyPositionCache& pc, const BodyArticulatedCache& ac,
                        const SpatialVec& A_parent, const SpatialVec& coriolis,
                        double* udotB, SpatialVec& A) {
  const SpatialVec Aplus = shiftVelocity(A_parent, pc.p_PoBo_G);
  Eigen::Map<JointVector<N>> udot(udotB, nu);
  udot.noalias() -= firstColumns<N>(ac.G, nu).transpose() * Aplus;
  A = Aplus + coriolis;
  A.noalias() += firstColumns<N>(pc.H_GB, nu) * udot;
}

template <class F>
void visitNu(const Body& body, F&& f) {
  std::visit([&](const auto& mob) {
    using Mob = std::decay_t<decltype(mob)>;
    f(std::integral_constant<int, Mob::kNu>{});
  }, body.mobilizer);
}

}  // namespace

const ArticulatedInertiaCache& MultibodyTree::getArticulatedInertias(const State& s) const {
  s.requireStage(Stage::Position, "MultibodyTree::getArticulatedInertias");
  ArticulatedInertiaCache& cache = s.updCacheEntry(articulatedIndex_);
  if (s.isCacheEntryValid(articulatedIndex_)) return cache;
  const TreeCache& c = getCache(s);
  auto& ac = cache.bodies;
  for (int b = 0; b < getNumBodies(); ++b)
    ac[b].P = ArticulatedInertia::fromSpatialInertia(c.position[b].M_Bo_G);
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    visitNu(body, [&](auto n) { articulatedKernel<decltype(n)::value>(body.nu, c.position[b], ac[b]); });
    ac[b].Pplus.addShiftedTo(ac[body.parent].P, c.position[b].p_PoBo_G);
  }
  ++cache.evaluations;
  s.markCacheEntryValid(articulatedIndex_);
  return cache;
}

void MultibodyTree::realizeAcceleration(const State& s, const Vector& mobilityForces,
                                        const std::vector<SpatialVec>& bodyForces_G,
                                        Vector& udot) const {
  const auto& ac = getArticulatedInertias(s).bodies;
  TreeCache& c = updCache(s);
  for (auto& acc : c.acceleration) acc.z.setZero();
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    BodyAccelerationCache& acc = c.acceleration[b];
    acc.z += ac[b].P * c.velocity[b].coriolis_G;
    acc.z += c.velocity[b].gyroscopic_G - bodyForces_G[b];
    visitNu(body, [&](auto n) {
      biasForceKernel<decltype(n)::value>(body.nu, c.position[b], ac[b],
                                          mobilityForces.data() + body.uStart, acc,
                                          udot.data() + body.uStart);
    });
    c.acceleration[body.parent].z += shiftForce(acc.zPlus, c.position[b].p_PoBo_G);
  }
  c.acceleration[0].A_GB.setZero();
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    visitNu(body, [&](auto n) {
      accelerationKernel<decltype(n)::value>(body.nu, c.position[b], ac[b],
                                             c.acceleration[body.parent].A_GB,
                                             c.velocity[b].coriolis_G,
                                             udot.data() + body.uStart, c.acceleration[b].A_GB);
    });
  }
}

void MultibodyTree::calcMInvV(const State& s, const Vector& v, Vector& MInvV) const {
  const auto& ac = getArticulatedInertias(s).bodies;
  TreeCache& c = updCache(s);
  MInvV.resize(nu_);
  auto& z = c.scratchForces;
  auto& A = c.scratchMotions;
  for (auto& zb : z) zb.setZero();
  BodyAccelerationCache work;
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    work.z = z[b];
    visitNu(body, [&](auto n) {
      biasForceKernel<decltype(n)::value>(body.nu, c.position[b], ac[b], v.data() + body.uStart,
                                          work, MInvV.data() + body.uStart);
    });
    z[body.parent] += shiftForce(work.zPlus, c.position[b].p_PoBo_G);
  }
  A[0].setZero();
  const SpatialVec noCoriolis = SpatialVec::Zero();
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    visitNu(body, [&](auto n) {
      accelerationKernel<decltype(n)::value>(body.nu, c.position[b], ac[b], A[body.parent],
                                             noCoriolis, MInvV.data() + body.uStart, A[b]);
    });
  }
}

}  // namespace sinew
