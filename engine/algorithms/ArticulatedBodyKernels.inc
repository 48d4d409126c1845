// The per-body kernels of forward dynamics and M^-1 v, included by
// ArticulatedBodyDynamics.cpp once per instruction set (engine/tree/KernelSet.h),
// each time inside its own namespace, which also declares the tag type `Isa`
// that the step functions take first (so that the drivers pick a set by
// argument-dependent lookup), and the register type `L` of engine/spatial/Lanes.h
// that the set computes in. Not a header: it has no include guard on purpose.

// A Pin whose axis passes through Bo (M's origin at Bo): H = [h; 0], so the
// one-mobility kernels skip the linear part. The operators that visit by the
// number of mobilities only (calcMInvV) pass false and compute the zeros.
template <class Mob>
bool hasAxisAtBo(const Mob&, const Body& body) {
  return std::is_same_v<Mob, PinMobilizer> && body.MoIsBo;
}

// Inputs: the body's spatial inertia about Bo, its children's phi P+ phi^T.
// Output: P = M_Bo + sum over children of phi P+ phi^T (Featherstone 2008, Table 7.1),
// in the padded layout (engine/spatial/Lanes.h).
SINEW_ALWAYS_INLINE void gatherArticulatedInertia(const Body& body,
                                                  const BodyPositionCache* pc,
                                                  const BodyArticulatedCache* ac,
                                                  int b, PaddedArticulatedInertia& P) {
  const std::vector<BodyIndex>& children = body.children;
  if (children.empty()) return setSpatialInertia<L>(pc[b].M_Bo_G, P);
  setSum<L>(pc[b].M_Bo_G, ac[children[0]].PplusAtParent, P);
  for (size_t k = 1; k < children.size(); ++k) accumulate<L>(ac[children[k]].PplusAtParent, P);
}

// Column j of H_GB, padded.
SINEW_ALWAYS_INLINE SpatialOf<L> mobilityColumn(const BodyPositionCache& pc, int j) {
  return load6<L>(pc.H_GB.col(j).data());
}

// D^-1 for the joint inertia D = H^T P H (symmetric positive definite): Eigen's
// closed forms up to 4x4; above (Free: 6x6) a Cholesky factor D = L L^T
// (`factor`), L^-1 by forward substitution and D^-1 = L^-T L^-1, in plain loops of fixed size
// (Eigen's general inverse and its Cholesky solve go through dynamic-size
// kernels). A D that is not positive definite (a degenerate H) takes Eigen's
// general inverse, so that it fails as before.
template <int N, class Out>
SINEW_ALWAYS_INLINE void invertJointInertia(const JointSquare<N>& D, Out&& DInv) {
  if constexpr (N != Eigen::Dynamic && N <= 4) {
    DInv = D.inverse();
  } else {
    const int n = static_cast<int>(D.rows());
    JointSquare<N> factor = JointSquare<N>::Zero(n, n), factorInv = JointSquare<N>::Zero(n, n);
    for (int j = 0; j < n; ++j) {
      double d = D(j, j);
      for (int k = 0; k < j; ++k) d -= factor(j, k) * factor(j, k);
      if (!(d > 0)) {
        DInv = D.inverse();
        return;
      }
      factor(j, j) = std::sqrt(d);
      for (int i = j + 1; i < n; ++i) {
        double x = D(i, j);
        for (int k = 0; k < j; ++k) x -= factor(i, k) * factor(j, k);
        factor(i, j) = x / factor(j, j);
      }
    }
    for (int j = 0; j < n; ++j) {
      factorInv(j, j) = 1.0 / factor(j, j);
      for (int i = j + 1; i < n; ++i) {
        double x = 0;
        for (int k = j; k < i; ++k) x -= factor(i, k) * factorInv(k, j);
        factorInv(i, j) = x / factor(i, i);
      }
    }
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) {
        double x = 0;
        for (int k = i; k < n; ++k) x += factorInv(k, i) * factorInv(k, j);
        DInv(i, j) = DInv(j, i) = x;
      }
  }
}

// Inputs: P, H. Outputs: D^-1, G = P H D^-1 and, when the parent is a body
// (Ground reads nothing), P+ = P - G H^T P, what the parent sees through the joint,
// shifted to the parent's origin: with Y = P H (column by column), D = H^T Y and
// phi P+ phi^T = phi P phi^T - sum over k of (phi G_k) (phi Y_k)^T.
template <int N>
void articulatedKernelMobile(int nu, const BodyPositionCache& pc,
                             const PaddedArticulatedInertia& P, BodyArticulatedCache& ac,
                             bool formPplus) {
  SpatialOf<L> H[kMaxOf<N>], Y[kMaxOf<N>], G[kMaxOf<N>];
  for (int j = 0; j < nu; ++j) {
    H[j] = mobilityColumn(pc, j);
    Y[j] = multiply(P, H[j]);
  }
  JointSquare<N> D(nu, nu);
  for (int j = 0; j < nu; ++j)
    for (int i = 0; i <= j; ++i) D(i, j) = D(j, i) = dot(H[i], Y[j]);
  auto DInv = leadingBlock<N>(ac.DInv, nu);
  invertJointInertia<N>(D, DInv);
  for (int j = 0; j < nu; ++j) {
    G[j] = DInv(0, j) * Y[0];
    for (int k = 1; k < nu; ++k) G[j] = G[j] + DInv(k, j) * Y[k];
    toStorage(G[j], ac.G[j]);
  }
  if (!formPplus) return;
  const L p = load3<L>(pc.p_PoBo_G.data());
  PaddedArticulatedInertia& out = ac.PplusAtParent;
  shiftInto<L, false>(P, p, out);
  for (int k = 0; k < nu; ++k) downdate(out, shiftForce(G[k], p), shiftForce(Y[k], p), out);
  symmetrize<L>(out);
}

// The same for one mobility (Pin, Slider, Screw): y = P h, D = h^T y, G = y / D,
// and P+ = P - y y^T / D, a rank-1 downdate (Featherstone 2008, Table 7.1), which
// the parent reads shifted: phi P+ phi^T = phi P phi^T - (phi y) (phi y)^T / D.
// Shifting P rather than P+ takes the shift off the path from a child's P+ to
// its parent's (it runs beside y, D and 1 / D). Every result is exactly symmetric.
// A Pin whose axis passes through Bo (axisAtBo) has no linear part, which halves y = P h.
SINEW_ALWAYS_INLINE void articulatedKernelOne(const BodyPositionCache& pc,
                                              const PaddedArticulatedInertia& P,
                                              BodyArticulatedCache& ac, bool formPplus,
                                              bool axisAtBo) {
  const SpatialOf<L> h = mobilityColumn(pc, 0);
  const SpatialOf<L> y = axisAtBo ? multiplyAngular(P, h.w) : multiply(P, h);
  const double DInv = 1.0 / (axisAtBo ? dot(h.w, y.w) : dot(h, y));
  ac.DInv(0, 0) = DInv;
  toStorage(DInv * y, ac.G[0]);
  if (!formPplus) return;
  const L p = load3<L>(pc.p_PoBo_G.data());
  PaddedArticulatedInertia shifted;
  shiftInto<L, false>(P, p, shifted);
  downdateOne(shifted, shiftForce(y, p), DInv, ac.PplusAtParent);
}

// The articulated-inertia step of body b, by its number of mobilities: gathers
// P from the children, then forms D^-1, G and P+.
template <int N>
SINEW_ALWAYS_INLINE void articulatedStep(const Body& body,
                                         const BodyPositionCache* pc,
                                         BodyArticulatedCache* ac, int b,
                                         bool axisAtBo) {
  if constexpr (N == Eigen::Dynamic) {  // a function-based mobilizer: often one mobility
    if (body.nu == 1) return articulatedStep<1>(body, pc, ac, b, false);
  }
  PaddedArticulatedInertia P;
  gatherArticulatedInertia(body, pc, ac, b, P);
  const bool formPplus = !body.parentFixedToGround;
  if constexpr (N == 0) {
    if (formPplus) shiftInto<L, false>(P, load3<L>(pc[b].p_PoBo_G.data()), ac[b].PplusAtParent);
  } else if constexpr (N == 1) {
    articulatedKernelOne(pc[b], P, ac[b], formPplus, axisAtBo);
  } else {
    articulatedKernelMobile<N>(body.nu, pc[b], P, ac[b], formPplus);
  }
}

// Inputs: the body's gyroscopic force b, applied force F, the children's phi z+.
// Output: w = b - F + sum over children of phi z+ (z without its P a term).
SINEW_ALWAYS_INLINE SpatialOf<L> gatherBiasForce(const Body& body, const SpatialVec& gyroscopic,
                                                 const SpatialVec& F,
                                                 const BodyAccelerationCache* acc) {
  SpatialOf<L> w = load6<L>(gyroscopic.data()) - load6<L>(F.data());
  for (BodyIndex child : body.children) w = w + fromStorage<L>(acc[child].zPlusAtParent);
  return w;
}

// Inward step of the bias-force pass (see the top of the file): eps' = tau - H^T w,
// nu' = D^-1 eps' into `nuOut` and, when the parent reads it, z+ = P+ a + w + G eps'
// at the parent's origin: phi z+ = (phi P+ phi^T) a_P + phi (w + G eps'), with
// a_P = phi^-T a the Coriolis acceleration seen at the parent's origin.
template <int N>
SINEW_ALWAYS_INLINE void biasForceKernel(int nu, const BodyPositionCache& pc,
                                         const BodyArticulatedCache& ac, const double* tau,
                                         const SpatialOf<L>& coriolis, const SpatialOf<L>& w,
                                         bool axisAtBo, bool formZplus, SpatialLanes& zPlus,
                                         double* nuOut) {
  if constexpr (N == Eigen::Dynamic) {
    if (nu == 1)
      return biasForceKernel<1>(1, pc, ac, tau, coriolis, w, false, formZplus, zPlus, nuOut);
  }
  const L p = load3<L>(pc.p_PoBo_G.data());
  // phi (P+ a + w + G eps') with P+ a = phi^-1 (phi P+ phi^T) a_P
  const auto zAtParent = [&](const SpatialOf<L>& wPlusGEps) {
    return multiply(ac.PplusAtParent, shiftMotion(coriolis, p)) + shiftForce(wPlusGEps, p);
  };
  if constexpr (N == 0) {
    if (formZplus) toStorage(zAtParent(w), zPlus);
  } else if constexpr (N == 1) {
    const SpatialOf<L> h = mobilityColumn(pc, 0);
    const double eps = tau[0] - (axisAtBo ? dot(h.w, w.w) : dot(h, w));
    nuOut[0] = ac.DInv(0, 0) * eps;
    if (formZplus) toStorage(zAtParent(w + eps * fromStorage<L>(ac.G[0])), zPlus);
  } else {
    JointVector<N> eps = JointVector<N>::Zero(nu);
    for (int j = 0; j < nu; ++j) eps(j) = tau[j] - dot(mobilityColumn(pc, j), w);
    Eigen::Map<JointVector<N>>(nuOut, nu).noalias() = leadingBlock<N>(ac.DInv, nu) * eps;
    if (!formZplus) return;
    SpatialOf<L> z = w;
    for (int j = 0; j < nu; ++j) z = z + eps(j) * fromStorage<L>(ac.G[j]);
    toStorage(zAtParent(z), zPlus);
  }
}

// Outward step: with Aa = phi^T A_P + a, udot = nu' - G^T Aa and A = Aa + H udot.
template <int N>
SINEW_ALWAYS_INLINE void accelerationKernel(int nu, const BodyPositionCache& pc,
                                            const BodyArticulatedCache& ac,
                                            const SpatialOf<L>& A_parent,
                                            const SpatialOf<L>& coriolis, bool axisAtBo,
                                            double* udotB, SpatialOf<L>& A) {
  if constexpr (N == Eigen::Dynamic) {
    if (nu == 1) return accelerationKernel<1>(1, pc, ac, A_parent, coriolis, false, udotB, A);
  }
  const L p = load3<L>(pc.p_PoBo_G.data());
  const SpatialOf<L> Aa{A_parent.w + coriolis.w, A_parent.v + cross(A_parent.w, p) + coriolis.v};
  if constexpr (N == 0) {
    A = Aa;
  } else if constexpr (N == 1) {
    const double udot = udotB[0] - dot(fromStorage<L>(ac.G[0]), Aa);
    udotB[0] = udot;
    const SpatialOf<L> h = mobilityColumn(pc, 0);
    A = axisAtBo ? SpatialOf<L>{Aa.w + udot * h.w, Aa.v} : Aa + udot * h;
  } else {
    double udot[kMaxOf<N>];
    for (int j = 0; j < nu; ++j) udot[j] = udotB[j] - dot(fromStorage<L>(ac.G[j]), Aa);
    SpatialOf<L> a = Aa;
    for (int j = 0; j < nu; ++j) {
      udotB[j] = udot[j];
      a = a + udot[j] * mobilityColumn(pc, j);
    }
    A = a;
  }
}

// The inward step of forward dynamics for body b: its articulated inertia when
// the pass computes them (else the cache's), then w, nu' and z+ (see the top).
template <class Mob>
SINEW_ALWAYS_INLINE void inwardStep(const Mob& mob, int b, const ForwardDynamicsPass& pass) {
  constexpr int N = Mob::kNu;
  const Body& body = pass.bodies[b];
  const bool axisAtBo = hasAxisAtBo(mob, body);
  if (pass.computeInertias)
    articulatedStep<N>(body, pass.position, pass.articulated, b, axisAtBo);
  const BodyVelocityCache& vc = pass.velocity[b];
  const SpatialOf<L> w = gatherBiasForce(body, vc.gyroscopic_G,
                                         pass.bodyForces_G[b], pass.acceleration);
  biasForceKernel<N>(body.nu, pass.position[b], pass.articulated[b], pass.tau + body.uStart,
                     load6<L>(vc.coriolis_G.data()), w, axisAtBo, !body.parentFixedToGround,
                     pass.acceleration[b].zPlusAtParent, pass.udot + body.uStart);
}

// The articulated-inertia steps alone (M^-1 v and the lazy cache entry) of a
// run [first, end) of bodies of one mobilizer kind, tip to base.
template <class Mob>
[[gnu::noinline]] void inertiaRun(Isa, std::type_identity<Mob>, const Body* bodies,
                                  int first, int end, const BodyPositionCache* pc,
                                  BodyArticulatedCache* ac) {
  for (int b = end - 1; b >= first; --b) {
    const Body& body = bodies[b];
    articulatedStep<Mob::kNu>(body, pc, ac, b,
                              hasAxisAtBo(*std::get_if<Mob>(&body.mobilizer), body));
  }
}

// The outward step for body b: udot and A_GB from the parent's A_GB.
template <class Mob>
SINEW_ALWAYS_INLINE void outwardStep(const Mob& mob, int b, const ForwardDynamicsPass& pass) {
  const Body& body = pass.bodies[b];
  SpatialOf<L> A;
  accelerationKernel<Mob::kNu>(body.nu, pass.position[b], pass.articulated[b],
                               fromStorage<L>(pass.acceleration[body.parent].A_GB_padded),
                               load6<L>(pass.velocity[b].coriolis_G.data()),
                               hasAxisAtBo(mob, body), pass.udot + body.uStart, A);
  BodyAccelerationCache& out = pass.acceleration[b];
  store6(A, out.A_GB.data());
  toStorage(A, out.A_GB_padded);
}

// The inward steps of a run [first, end) of bodies of one mobilizer kind, tip to
// base, and the outward steps, base to tip: one call per run, not per body.
template <class Mob>
[[gnu::noinline]] void inwardRun(Isa, std::type_identity<Mob>, int first, int end,
                                 const ForwardDynamicsPass& passIn) {
  const ForwardDynamicsPass pass = passIn;  // a local: no store in the loop can change it
  for (int b = end - 1; b >= first; --b)
    inwardStep(*std::get_if<Mob>(&pass.bodies[b].mobilizer), b, pass);
}

template <class Mob>
[[gnu::noinline]] void outwardRun(Isa, std::type_identity<Mob>, int first, int end,
                                  const ForwardDynamicsPass& passIn) {
  const ForwardDynamicsPass pass = passIn;  // a local: no store in the loop can change it
  for (int b = first; b < end; ++b)
    outwardStep(*std::get_if<Mob>(&pass.bodies[b].mobilizer), b, pass);
}
