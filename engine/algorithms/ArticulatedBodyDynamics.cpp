// Articulated-body forward dynamics in O(n) (Featherstone 2008, Table 7.1, in
// the ground-frame form of Jain 2011, Algorithm 7.1) and M^-1 v with the same
// articulated inertias. The inward passes pull from the children (each body
// adds its children's phi P+ phi^T and phi z+), so every body is finished in
// one visit and forward dynamics can compute P and z in the same loop.
#include "engine/spatial/SmallKernels.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {
namespace {

// Inputs: P (complete: body inertia plus children), H. Outputs: D^-1, G = P H
// D^-1 and, when the parent is a body (Ground reads nothing), P+ = P - G H^T P,
// which is what the parent sees through the joint.
template <int N>
void articulatedKernelMobile(int nu, const BodyPositionCache& pc, BodyArticulatedCache& ac,
                             bool formPplus) {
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
  if (!formPplus) return;
  ac.Pplus.A.noalias() = P.A - G.template topRows<3>() * PH.template topRows<3>().transpose();
  ac.Pplus.B.noalias() = P.B - G.template topRows<3>() * PH.template bottomRows<3>().transpose();
  ac.Pplus.C.noalias() =
      P.C - G.template bottomRows<3>() * PH.template bottomRows<3>().transpose();
}

// The same for one mobility (Pin, Slider, Screw): y = P h, D = h^T y, G = y / D,
// and P+ = P - y y^T / D, a symmetric rank-1 downdate (Featherstone 2008, Table 7.1).
// A Pin whose axis passes through Bo has no linear part, which halves y = P h.
void articulatedKernelOne(const BodyPositionCache& pc, BodyArticulatedCache& ac, bool formPplus) {
  const ArticulatedInertia& P = ac.P;
  const Vec3 ha = pc.H_GB.col(0).head<3>(), hl = pc.H_GB.col(0).tail<3>();
  Vec3 ya = mulSymmetric(P.A, ha), yl = mulTransposed(P.B, ha);
  if (!hl.isZero(0.0)) {
    ya += mul(P.B, hl);
    yl += mulSymmetric(P.C, hl);
  }
  const double DInv = 1.0 / (ha.dot(ya) + hl.dot(yl));
  const Vec3 ga = DInv * ya, gl = DInv * yl;
  ac.DInv(0, 0) = DInv;
  ac.G.col(0).head<3>() = ga;
  ac.G.col(0).tail<3>() = gl;
  if (!formPplus) return;
  symmetricDowndate(P.A, ga, ya, ac.Pplus.A);
  downdate(P.B, ga, yl, ac.Pplus.B);
  symmetricDowndate(P.C, gl, yl, ac.Pplus.C);
}

// The articulated-inertia step of one body, by its number of mobilities.
template <int N>
void articulatedKernel(int nu, const BodyPositionCache& pc, BodyArticulatedCache& ac,
                       bool formPplus) {
  if constexpr (N == Eigen::Dynamic) {  // a function-based mobilizer: often one mobility
    if (nu == 1) return articulatedKernel<1>(1, pc, ac, formPplus);
  }
  if constexpr (N == 0) {
    if (formPplus) ac.Pplus = ac.P;
  } else if constexpr (N == 1) {
    articulatedKernelOne(pc, ac, formPplus);
  } else {
    articulatedKernelMobile<N>(nu, pc, ac, formPplus);
  }
}

// Inputs: the body's spatial inertia about Bo, its children's P+.
// Output: P = M_Bo + sum over children of phi P+ phi^T (Featherstone 2008, Table 7.1).
void gatherArticulatedInertia(const Body& body, const std::vector<BodyPositionCache>& pc,
                              std::vector<BodyArticulatedCache>& ac, int b) {
  ArticulatedInertia& P = ac[b].P;
  P.assign(pc[b].M_Bo_G);
  for (BodyIndex child : body.children) ac[child].Pplus.addShiftedTo(P, pc[child].p_PoBo_G);
}

// Inputs: the body's Coriolis acceleration a, gyroscopic force b, applied force F,
// P, and the children's z+. Output: z = P a + b - F + sum over children of phi z+.
SpatialVec gatherBiasForce(const Body& body, const std::vector<BodyPositionCache>& pc,
                           const BodyVelocityCache& vc, const ArticulatedInertia& P,
                           const SpatialVec& F, const std::vector<BodyAccelerationCache>& acc) {
  const Vec3 aw = vc.coriolis_G.head<3>(), av = vc.coriolis_G.tail<3>();
  Vec3 zw = vc.gyroscopic_G.head<3>() - F.head<3>();
  Vec3 zv = vc.gyroscopic_G.tail<3>() - F.tail<3>();
  zw += mulSymmetric(P.A, aw) + mul(P.B, av);
  zv += mulTransposed(P.B, aw) + mulSymmetric(P.C, av);
  for (BodyIndex child : body.children) {
    const SpatialVec& zc = acc[child].zPlus;
    zw += zc.head<3>() + pc[child].p_PoBo_G.cross(zc.tail<3>());
    zv += zc.tail<3>();
  }
  return spatialVec(zw, zv);
}

// Inward step of the bias-force pass: eps = tau - H^T z, nu = D^-1 eps,
// z+ = z + G eps (Featherstone 2008, Table 7.1). Writes nu into `nuOut`.
template <int N>
void biasForceKernel(int nu, const BodyPositionCache& pc, const BodyArticulatedCache& ac,
                     const double* tau, const SpatialVec& z, SpatialVec& zPlus, double* nuOut) {
  if constexpr (N == Eigen::Dynamic) {
    if (nu == 1) return biasForceKernel<1>(1, pc, ac, tau, z, zPlus, nuOut);
  }
  if constexpr (N == 0) {
    zPlus = z;
  } else if constexpr (N == 1) {
    const double eps = tau[0] - pc.H_GB.col(0).dot(z);
    nuOut[0] = ac.DInv(0, 0) * eps;
    zPlus = z + eps * ac.G.col(0);
  } else {
    const auto H = firstColumns<N>(pc.H_GB, nu);
    const Eigen::Map<const JointVector<N>> tauB(tau, nu);
    const JointVector<N> eps = tauB - H.transpose() * z;
    Eigen::Map<JointVector<N>>(nuOut, nu).noalias() = leadingBlock<N>(ac.DInv, nu) * eps;
    zPlus = z;
    zPlus.noalias() += firstColumns<N>(ac.G, nu) * eps;
  }
}

// Outward step: udot = nu - G^T A+, A = A+ + H udot + a, with A+ = phi^T A_P.
template <int N>
void accelerationKernel(int nu, const BodyPositionCache& pc, const BodyArticulatedCache& ac,
                        const SpatialVec& A_parent, const SpatialVec& coriolis, double* udotB,
                        SpatialVec& A) {
  if constexpr (N == Eigen::Dynamic) {
    if (nu == 1) return accelerationKernel<1>(1, pc, ac, A_parent, coriolis, udotB, A);
  }
  const Vec3 Aw = A_parent.head<3>();
  const Vec3 Av = A_parent.tail<3>() + Aw.cross(pc.p_PoBo_G);
  if constexpr (N == 1) {
    const auto g = ac.G.col(0);
    udotB[0] -= g.head<3>().dot(Aw) + g.tail<3>().dot(Av);
    const auto h = pc.H_GB.col(0);
    A.head<3>() = Aw + coriolis.head<3>() + udotB[0] * h.head<3>();
    A.tail<3>() = Av + coriolis.tail<3>() + udotB[0] * h.tail<3>();
  } else {
    SpatialVec Aplus;
    Aplus << Aw, Av;
    Eigen::Map<JointVector<N>> udot(udotB, nu);
    if constexpr (N != 0) udot.noalias() -= firstColumns<N>(ac.G, nu).transpose() * Aplus;
    A = Aplus + coriolis;
    if constexpr (N != 0) A.noalias() += firstColumns<N>(pc.H_GB, nu) * udot;
  }
}

}  // namespace

const ArticulatedInertiaCache& MultibodyTree::getArticulatedInertias(const State& s) const {
  s.requireStage(Stage::Position, "MultibodyTree::getArticulatedInertias");
  ArticulatedInertiaCache& cache = s.updCacheEntry(articulatedIndex_);
  if (s.isCacheEntryValid(articulatedIndex_)) return cache;
  const TreeCache& c = getCache(s);
  auto& ac = cache.bodies;
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    gatherArticulatedInertia(body, c.position, ac, b);
    visitNu(body.mobilizer, [&](auto n) {
      articulatedKernel<decltype(n)::value>(body.nu, c.position[b], ac[b], body.parent != kGround);
    });
  }
  ++cache.evaluations;  // Ground's entry is not used and is not computed.
  s.markCacheEntryValid(articulatedIndex_);
  return cache;
}

// Forward dynamics. When the articulated inertias are not yet valid for this q,
// they are computed in the bias-force loop (and the lazy entry marked valid).
// The inward step forms P, D, G, P+ and z, z+ in one sweep over the bodies;
// Ground's children form no P+, since nobody reads it.
void MultibodyTree::realizeAcceleration(const State& s, const Vector& mobilityForces,
                                        const std::vector<SpatialVec>& bodyForces_G,
                                        Vector& udot) const {
  s.requireStage(Stage::Position, "MultibodyTree::realizeAcceleration");
  ArticulatedInertiaCache& cache = s.updCacheEntry(articulatedIndex_);
  const bool computeInertias = !s.isCacheEntryValid(articulatedIndex_);
  auto& ac = cache.bodies;
  TreeCache& c = updCache(s);
  forEachBodyTipToBase([&](const auto& mob, int b) {
    constexpr int N = std::decay_t<decltype(mob)>::kNu;
    const Body& body = bodies_[b];
    if (computeInertias) {
      gatherArticulatedInertia(body, c.position, ac, b);
      articulatedKernel<N>(body.nu, c.position[b], ac[b], body.parent != kGround);
    }
    const SpatialVec z = gatherBiasForce(body, c.position, c.velocity[b], ac[b].P,
                                         bodyForces_G[b], c.acceleration);
    biasForceKernel<N>(body.nu, c.position[b], ac[b], mobilityForces.data() + body.uStart, z,
                       c.acceleration[b].zPlus, udot.data() + body.uStart);
  });
  if (computeInertias) {
    ++cache.evaluations;
    s.markCacheEntryValid(articulatedIndex_);
  }
  c.acceleration[0].A_GB.setZero();
  forEachBodyBaseToTip([&](const auto& mob, int b) {
    constexpr int N = std::decay_t<decltype(mob)>::kNu;
    const Body& body = bodies_[b];
    accelerationKernel<N>(body.nu, c.position[b], ac[b], c.acceleration[body.parent].A_GB,
                          c.velocity[b].coriolis_G, udot.data() + body.uStart,
                          c.acceleration[b].A_GB);
  });
}

void MultibodyTree::calcMInvV(const State& s, const Vector& v, Vector& MInvV) const {
  const auto& ac = getArticulatedInertias(s).bodies;
  TreeCache& c = updCache(s);
  MInvV.resize(nu_);
  auto& z = c.scratchForces;
  auto& A = c.scratchMotions;
  for (auto& zb : z) zb.setZero();
  SpatialVec zPlus;
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      biasForceKernel<decltype(n)::value>(body.nu, c.position[b], ac[b], v.data() + body.uStart,
                                          z[b], zPlus, MInvV.data() + body.uStart);
    });
    z[body.parent] += shiftForce(zPlus, c.position[b].p_PoBo_G);
  }
  A[0].setZero();
  const SpatialVec noCoriolis = SpatialVec::Zero();
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      accelerationKernel<decltype(n)::value>(body.nu, c.position[b], ac[b], A[body.parent],
                                             noCoriolis, MInvV.data() + body.uStart, A[b]);
    });
  }
}

}  // namespace sinew
