// The per-body kernels of forward dynamics and M^-1 v, included by
// ArticulatedBodyDynamics.cpp once per instruction set (engine/tree/KernelSet.h),
// each time inside its own namespace, which also declares the tag type `Isa`
// that the step functions take first (so that the drivers pick a set by
// argument-dependent lookup). Not a header: it has no include guard on purpose.

// A Pin whose axis passes through Bo (M's origin at Bo): H = [h; 0], so the
// one-mobility kernels skip the linear part. The operators that visit by the
// number of mobilities only (calcMInvV) pass false and compute the zeros.
template <class Mob>
bool hasAxisAtBo(const Mob&, const Body& body) {
  return std::is_same_v<Mob, PinMobilizer> && body.MoIsBo;
}

// The shifts of a child's P+ into its parent's P, out of line: measured, the
// inward step is faster (about 10% on chains) with them as calls of their own
// than inlined into it.
[[gnu::noinline]] void setShiftedPlus(const ArticulatedInertia& Pplus, const SpatialInertia& M,
                                      const Vec3& p_PoBo, ArticulatedInertia& P) {
  Pplus.setShiftedPlus(M, p_PoBo, P);
}
[[gnu::noinline]] void addShiftedTo(const ArticulatedInertia& Pplus, ArticulatedInertia& P,
                                    const Vec3& p_PoBo) {
  Pplus.addShiftedTo(P, p_PoBo);
}

// Inputs: the body's spatial inertia about Bo, its children's P+.
// Output: P = M_Bo + sum over children of phi P+ phi^T (Featherstone 2008, Table 7.1).
SINEW_ALWAYS_INLINE void gatherArticulatedInertia(const Body& body,
                                                  const std::vector<BodyPositionCache>& pc,
                                                  const std::vector<BodyArticulatedCache>& ac,
                                                  int b, ArticulatedInertia& P) {
  const std::vector<BodyIndex>& children = body.children;
  if (children.empty()) return P.assign(pc[b].M_Bo_G);
  setShiftedPlus(ac[children[0]].Pplus, pc[b].M_Bo_G, pc[children[0]].p_PoBo_G, P);
  for (size_t k = 1; k < children.size(); ++k)
    addShiftedTo(ac[children[k]].Pplus, P, pc[children[k]].p_PoBo_G);
}

// D^-1 for the joint inertia D = H^T P H (symmetric positive definite): Eigen's
// closed forms up to 4x4; above (Free: 6x6) a Cholesky factor D = L L^T, L^-1
// by forward substitution and D^-1 = L^-T L^-1, in plain loops of fixed size
// (Eigen's general inverse and its Cholesky solve go through dynamic-size
// kernels). A D that is not positive definite (a degenerate H) takes Eigen's
// general inverse, so that it fails as before.
template <int N, class Out>
SINEW_ALWAYS_INLINE void invertJointInertia(const JointSquare<N>& D, Out&& DInv) {
  if constexpr (N != Eigen::Dynamic && N <= 4) {
    DInv = D.inverse();
  } else {
    const int n = static_cast<int>(D.rows());
    JointSquare<N> L = JointSquare<N>::Zero(n, n), LInv = JointSquare<N>::Zero(n, n);
    for (int j = 0; j < n; ++j) {
      double d = D(j, j);
      for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
      if (!(d > 0)) {
        DInv = D.inverse();
        return;
      }
      L(j, j) = std::sqrt(d);
      for (int i = j + 1; i < n; ++i) {
        double x = D(i, j);
        for (int k = 0; k < j; ++k) x -= L(i, k) * L(j, k);
        L(i, j) = x / L(j, j);
      }
    }
    for (int j = 0; j < n; ++j) {
      LInv(j, j) = 1.0 / L(j, j);
      for (int i = j + 1; i < n; ++i) {
        double x = 0;
        for (int k = j; k < i; ++k) x -= L(i, k) * LInv(k, j);
        LInv(i, j) = x / L(i, i);
      }
    }
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) {
        double x = 0;
        for (int k = i; k < n; ++k) x += LInv(k, i) * LInv(k, j);
        DInv(i, j) = DInv(j, i) = x;
      }
  }
}

// Inputs: P, H. Outputs: D^-1, G = P H D^-1 and, when the parent is a body
// (Ground reads nothing), P+ = P - G H^T P, what the parent sees through the joint.
template <int N>
void articulatedKernelMobile(int nu, const BodyPositionCache& pc, const ArticulatedInertia& P,
                             BodyArticulatedCache& ac, bool formPplus) {
  const auto H = firstColumns<N>(pc.H_GB, nu);
  JointMatrix<N> PH(6, nu);
  PH.template topRows<3>().noalias() = P.A * H.template topRows<3>();
  PH.template topRows<3>().noalias() += P.B * H.template bottomRows<3>();
  PH.template bottomRows<3>().noalias() = P.B.transpose() * H.template topRows<3>();
  PH.template bottomRows<3>().noalias() += P.C * H.template bottomRows<3>();
  const JointSquare<N> D = H.transpose() * PH;
  auto DInv = leadingBlock<N>(ac.DInv, nu);
  invertJointInertia<N>(D, DInv);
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
// A Pin whose axis passes through Bo (axisAtBo) has no linear part, which halves y = P h.
SINEW_ALWAYS_INLINE void articulatedKernelOne(const BodyPositionCache& pc,
                                              const ArticulatedInertia& P,
                                              BodyArticulatedCache& ac, bool formPplus,
                                              bool axisAtBo) {
  const Vec3 ha = pc.H_GB.col(0).head<3>(), hl = pc.H_GB.col(0).tail<3>();
  Vec3 ya = mulSymmetric(P.A, ha), yl = mulTransposed(P.B, ha);
  double D = ha.dot(ya);
  if (!axisAtBo) {
    ya += mul(P.B, hl);
    yl += mulSymmetric(P.C, hl);
    D = ha.dot(ya) + hl.dot(yl);
  }
  const double DInv = 1.0 / D;
  const Vec3 ga = DInv * ya, gl = DInv * yl;
  ac.DInv(0, 0) = DInv;
  ac.G.col(0).head<3>() = ga;
  ac.G.col(0).tail<3>() = gl;
  if (!formPplus) return;
  symmetricDowndate(P.A, ga, ya, ac.Pplus.A);
  downdate(P.B, ga, yl, ac.Pplus.B);
  symmetricDowndate(P.C, gl, yl, ac.Pplus.C);
}

// The articulated-inertia step of body b, by its number of mobilities: gathers
// P from the children, then forms D^-1, G and P+.
template <int N>
SINEW_ALWAYS_INLINE void articulatedStep(const Body& body,
                                         const std::vector<BodyPositionCache>& pc,
                                         std::vector<BodyArticulatedCache>& ac, int b,
                                         bool axisAtBo) {
  if constexpr (N == Eigen::Dynamic) {  // a function-based mobilizer: often one mobility
    if (body.nu == 1) return articulatedStep<1>(body, pc, ac, b, false);
  }
  ArticulatedInertia P{ArticulatedInertia::Unset{}};
  gatherArticulatedInertia(body, pc, ac, b, P);
  const bool formPplus = !body.parentFixedToGround;
  if constexpr (N == 0) {
    if (formPplus) ac[b].Pplus = P;
  } else if constexpr (N == 1) {
    articulatedKernelOne(pc[b], P, ac[b], formPplus, axisAtBo);
  } else {
    articulatedKernelMobile<N>(body.nu, pc[b], P, ac[b], formPplus);
  }
}

// Inputs: the body's gyroscopic force b, applied force F, the children's z+.
// Output: w = b - F + sum over children of phi z+ (z without its P a term).
SINEW_ALWAYS_INLINE SpatialVec gatherBiasForce(const Body& body,
                                               const std::vector<BodyPositionCache>& pc,
                                               const SpatialVec& gyroscopic, const SpatialVec& F,
                                               const std::vector<BodyAccelerationCache>& acc) {
  Vec3 ww = gyroscopic.head<3>() - F.head<3>();
  Vec3 wv = gyroscopic.tail<3>() - F.tail<3>();
  for (BodyIndex child : body.children) {
    const SpatialVec& zc = acc[child].zPlus;
    ww += zc.head<3>() + pc[child].p_PoBo_G.cross(zc.tail<3>());
    wv += zc.tail<3>();
  }
  return spatialVec(ww, wv);
}

// Inward step of the bias-force pass (see the top of the file): eps' = tau - H^T w,
// nu' = D^-1 eps' into `nuOut` and, when the parent reads it, z+ = P+ a + w + G eps'.
template <int N>
SINEW_ALWAYS_INLINE void biasForceKernel(int nu, const BodyPositionCache& pc,
                                         const BodyArticulatedCache& ac, const double* tau,
                                         const SpatialVec& coriolis, const SpatialVec& w,
                                         bool axisAtBo, bool formZplus, SpatialVec& zPlus,
                                         double* nuOut) {
  if constexpr (N == Eigen::Dynamic) {
    if (nu == 1)
      return biasForceKernel<1>(1, pc, ac, tau, coriolis, w, false, formZplus, zPlus, nuOut);
  }
  if constexpr (N == 0) {
    if (formZplus) zPlus = ac.Pplus * coriolis + w;
  } else if constexpr (N == 1) {
    const auto h = pc.H_GB.col(0);
    const double hw = axisAtBo ? h.head<3>().dot(w.head<3>()) : h.dot(w);
    const double eps = tau[0] - hw;
    nuOut[0] = ac.DInv(0, 0) * eps;
    if (formZplus) zPlus = ac.Pplus * coriolis + w + eps * ac.G.col(0);
  } else {
    const auto H = firstColumns<N>(pc.H_GB, nu);
    const Eigen::Map<const JointVector<N>> tauB(tau, nu);
    const JointVector<N> eps = tauB - H.transpose() * w;
    Eigen::Map<JointVector<N>>(nuOut, nu).noalias() = leadingBlock<N>(ac.DInv, nu) * eps;
    if (!formZplus) return;
    zPlus = ac.Pplus * coriolis + w;
    zPlus.noalias() += firstColumns<N>(ac.G, nu) * eps;
  }
}

// Outward step: with Aa = phi^T A_P + a, udot = nu' - G^T Aa and A = Aa + H udot.
template <int N>
SINEW_ALWAYS_INLINE void accelerationKernel(int nu, const BodyPositionCache& pc,
                                            const BodyArticulatedCache& ac,
                                            const SpatialVec& A_parent,
                                            const SpatialVec& coriolis, bool axisAtBo,
                                            double* udotB, SpatialVec& A) {
  if constexpr (N == Eigen::Dynamic) {
    if (nu == 1) return accelerationKernel<1>(1, pc, ac, A_parent, coriolis, false, udotB, A);
  }
  const Vec3 Aw = A_parent.head<3>() + coriolis.head<3>();
  const Vec3 Av = A_parent.tail<3>() + A_parent.head<3>().cross(pc.p_PoBo_G) + coriolis.tail<3>();
  if constexpr (N == 1) {
    const auto g = ac.G.col(0);
    const double udot = udotB[0] - (g.head<3>().dot(Aw) + g.tail<3>().dot(Av));
    udotB[0] = udot;
    const auto h = pc.H_GB.col(0);
    A.head<3>() = Aw + udot * h.head<3>();
    A.tail<3>() = axisAtBo ? Av : Vec3(Av + udot * h.tail<3>());
  } else {
    const SpatialVec Aa = spatialVec(Aw, Av);
    A = Aa;
    if constexpr (N != 0) {
      Eigen::Map<JointVector<N>> udot(udotB, nu);
      udot.noalias() -= firstColumns<N>(ac.G, nu).transpose() * Aa;
      A.noalias() += firstColumns<N>(pc.H_GB, nu) * udot;
    }
  }
}


// The inward step of forward dynamics for body b: its articulated inertia when
// the pass computes them (else the cache's), then w, nu' and z+ (see the top).
template <class Mob>
void inwardStep(Isa, const Mob& mob, int b, const ForwardDynamicsPass& pass) {
  constexpr int N = Mob::kNu;
  const Body& body = pass.bodies[b];
  const bool axisAtBo = hasAxisAtBo(mob, body);
  if (pass.computeInertias)
    articulatedStep<N>(body, pass.position, pass.articulated, b, axisAtBo);
  const BodyVelocityCache& vc = pass.velocity[b];
  const SpatialVec w = gatherBiasForce(body, pass.position, vc.gyroscopic_G, pass.bodyForces_G[b],
                                       pass.acceleration);
  biasForceKernel<N>(body.nu, pass.position[b], pass.articulated[b], pass.tau + body.uStart,
                     vc.coriolis_G, w, axisAtBo, !body.parentFixedToGround,
                     pass.acceleration[b].zPlus, pass.udot + body.uStart);
}

// The articulated-inertia step alone (M^-1 v and the lazy cache entry).
template <class Mob>
void inertiaStep(Isa, const Mob& mob, const Body& body, int b,
                 const std::vector<BodyPositionCache>& pc, std::vector<BodyArticulatedCache>& ac) {
  articulatedStep<Mob::kNu>(body, pc, ac, b, hasAxisAtBo(mob, body));
}

// The outward step for body b: udot and A_GB from the parent's A_GB.
template <class Mob>
void outwardStep(Isa, const Mob& mob, int b, const ForwardDynamicsPass& pass) {
  const Body& body = pass.bodies[b];
  accelerationKernel<Mob::kNu>(body.nu, pass.position[b], pass.articulated[b],
                               pass.acceleration[body.parent].A_GB, pass.velocity[b].coriolis_G,
                               hasAxisAtBo(mob, body), pass.udot + body.uStart,
                               pass.acceleration[b].A_GB);
}
