// The per-body kernels of the position and velocity passes, included by
// Kinematics.cpp once per instruction set (engine/tree/KernelSet.h), each time
// inside its own namespace, which also declares the tag type `Isa` that the
// entry points take first (so that the drivers pick a set by argument-dependent
// lookup). Not a header: it has no include guard on purpose.

// Kinds whose H_FM does not depend on q, so (dH/dt) u vanishes.
template <class Mob>
inline constexpr bool kHasConstantH =
    std::is_same_v<Mob, WeldMobilizer> || std::is_same_v<Mob, PinMobilizer> ||
    std::is_same_v<Mob, SliderMobilizer> || std::is_same_v<Mob, ScrewMobilizer> ||
    std::is_same_v<Mob, TranslationMobilizer>;

// X_GM = X_GF X_FM(q), through the kind's fast path when it has one.
template <class Mob>
Transform calcX_GM(const Mob& mob, const Rotation& R_GF, const Vec3& p_GF, const double* q,
                   const SinCos& pinAngle) {
  if constexpr (std::is_same_v<Mob, PinMobilizer>)
    return Transform(R_GF.postRotateAboutZ(pinAngle), p_GF);
  else if constexpr (requires { mob.calcX_GM(R_GF, p_GF, q); })
    return mob.calcX_GM(R_GF, p_GF, q);
  else
    return Transform(R_GF, p_GF) * mob.calcX_FM(q);
}

// H_FM re-expressed in G (still at Mo) into the first columns of H, through the
// kind's fast path when it has one.
template <class Mob>
void calcH_FM_InG(const Mob& mob, const double* q, const Mat33& R_GF, Matrix6x6& H) {
  if constexpr (requires { mob.calcH_FM_InG(R_GF, H); }) {
    mob.calcH_FM_InG(R_GF, H);
  } else {
    constexpr int N = Mob::kNu;
    JointMatrix<N> H_FM(6, mob.nu());
    mob.calcH_FM(q, H_FM);
    auto H_G = firstColumns<N>(H, mob.nu());
    H_G.template topRows<3>().noalias() = R_GF * H_FM.template topRows<3>();
    H_G.template bottomRows<3>().noalias() = R_GF * H_FM.template bottomRows<3>();
  }
}

// Kinds whose Mo stays at Fo and whose H has no linear part at Mo: with Bo at
// Mo (X_BM a pure rotation) the body turns about its own origin, so v_FM = 0 and
// p_PoMo = p_PoBo, which the velocity pass uses to skip their terms.
template <class Mob>
inline constexpr bool kTurnsAboutMo =
    std::is_same_v<Mob, PinMobilizer> || std::is_same_v<Mob, UniversalMobilizer> ||
    std::is_same_v<Mob, GimbalMobilizer> || std::is_same_v<Mob, BallMobilizer> ||
    std::is_same_v<Mob, BallEulerMobilizer>;

// The body's rotational inertia about Bo re-expressed in G, R_GB I_Bo_B R_GB^T:
// 39 flops instead of 75 when I_Bo_B is diagonal (rods, boxes, bodies whose
// mass center lies on a principal axis).
SINEW_ALWAYS_INLINE void rotateInertiaToGround(const Body& body, const Mat33& R_GB,
                                               Mat33& I_Bo_G) {
  if (body.I_Bo_BIsDiagonal)
    rotateDiagonal(R_GB, body.I_Bo_B.moments(), I_Bo_G);
  else
    rotateSymmetric(R_GB, body.I_Bo_B.matrix(), I_Bo_G);
}

// The body's spatial inertia about Bo in G, from its pose out.X_GB.
SINEW_ALWAYS_INLINE void setSpatialInertiaInGround(const Body& body, BodyPositionCache& out) {
  const Mat33& R_GB = out.X_GB.R().matrix();
  out.M_Bo_G.mass = body.massProperties.mass;
  out.M_Bo_G.c = mul(R_GB, body.massProperties.p_BBc);
  rotateInertiaToGround(body, R_GB, out.M_Bo_G.I_O);
}

// Inputs: the body's q, its parent's pose, R_GF and p_PoFo (frame F on the
// parent, in G). Outputs: X_GB, the shift vectors, H_GB (the mobility
// velocities about Bo in G), R_GF for the kinds whose H_FM varies, and the
// spatial inertia in G.
template <class Mob>
SINEW_ALWAYS_INLINE void placeBody(const Mob& mob, const Body& body, const Rotation& R_GF,
                                   const Vec3& p_PoFo_G, const double* qb,
                                   const SinCos& pinAngle, const BodyPositionCache& parent,
                                   BodyPositionCache& out) {
  const Vec3& p_GP = parent.X_GB.p();
  const Vec3 p_GF = p_GP + p_PoFo_G;
  if (body.MoIsBo) {  // X_GB = X_GM, or X_GM turned by the rotation X_MB
    out.X_GB = calcX_GM(mob, R_GF, p_GF, qb, pinAngle);
    if (!body.X_BMIsIdentity) out.X_GB.setR(out.X_GB.R() * body.X_MB.R());
    out.p_PoBo_G = out.X_GB.p() - p_GP;
    out.p_PoMo_G = out.p_PoBo_G;
    out.p_MoBo_G.setZero();
  } else {
    const Transform X_GM = calcX_GM(mob, R_GF, p_GF, qb, pinAngle);
    out.X_GB = X_GM * body.X_MB;
    out.p_MoBo_G = out.X_GB.p() - X_GM.p();
    out.p_PoMo_G = X_GM.p() - p_GP;
    out.p_PoBo_G = out.X_GB.p() - p_GP;
  }
  if constexpr (!kHasConstantH<Mob>) out.R_GF = R_GF.matrix();

  constexpr int N = Mob::kNu;
  if constexpr (N != 0) {
    calcH_FM_InG(mob, qb, R_GF.matrix(), out.H_GB);
    if (!body.MoIsBo)  // the linear parts move from Mo to Bo
      for (int j = 0; j < mob.nu(); ++j) {
        const Vec3 w_j = out.H_GB.col(j).template head<3>();
        out.H_GB.col(j).template tail<3>() += w_j.cross(out.p_MoBo_G);
      }
  }

  setSpatialInertiaInGround(body, out);
}

// sin and cos of four angles at once (AVX2 set): sinCos's reduction and
// series (SinCos.h) lane by lane, with the quadrant chosen by masks. Four angles
// of which one is beyond sinCos's range go to sinCos one by one.
template <class V>
SINEW_ALWAYS_INLINE void sinCosOfFour(const V& x, V& sine, V& cosine) {
  using namespace sincos_detail;
  using Bits = long long __attribute__((vector_size(32)));
  const V absX = reinterpret_cast<V>(reinterpret_cast<Bits>(x) & 0x7fffffffffffffffLL);
  const Bits inRange = absX <= kLimit;  // false for NaN
  if (!(inRange[0] && inRange[1] && inRange[2] && inRange[3])) {
    for (int i = 0; i < 4; ++i) {
      const SinCos sc = sinCos(x[i]);
      sine[i] = sc.sin, cosine[i] = sc.cos;
    }
    return;
  }
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds
  const V shifted = x * kTwoOverPi + kRound;
  const Bits kBits = reinterpret_cast<Bits>(shifted);  // k in the low bits
  V s, c;
  series(reduce(x, shifted - kRound), s, c);
  // angle = k pi/2 + r: odd k swaps sin r and cos r; k mod 4 of 2 or 3 negates
  // the sine, of 1 or 2 the cosine (the sign bit flipped).
  const Bits odd = -(kBits & 1);
  const Bits sBits = reinterpret_cast<Bits>(s), cBits = reinterpret_cast<Bits>(c);
  sine = reinterpret_cast<V>(((odd & cBits) | (~odd & sBits)) ^ ((kBits & 2) << 62));
  cosine = reinterpret_cast<V>(((odd & sBits) | (~odd & cBits)) ^ (((kBits + 1) & 2) << 62));
}

// sin and cos of q[angles[i]] into out[angles[i]], i < n. Each sinCos is a long
// chain of dependent operations; formed here, apart from the pass's chain from
// parent to child, they overlap (and the AVX2 set forms four in one chain).
// `angles` is padded to a multiple of four (the last repeated) for the AVX2 set.
inline void sinCosOfPins(Isa, const double* q, const int* angles, int n, SinCos* out) {
  static_assert(sizeof(SinCos) == 2 * sizeof(double) && std::is_standard_layout_v<SinCos>);
  if constexpr (std::is_same_v<L, Lanes4>) {
    for (int i = 0; i < n; i += 4) {
      const int* a = angles + i;
      Lanes4 sine, cosine;
      sinCosOfFour<Lanes4>(Lanes4{q[a[0]], q[a[1]], q[a[2]], q[a[3]]}, sine, cosine);
      const Lanes4 pairs02 = __builtin_shufflevector(sine, cosine, 0, 4, 2, 6);  // s0 c0 s2 c2
      const Lanes4 pairs13 = __builtin_shufflevector(sine, cosine, 1, 5, 3, 7);  // s1 c1 s3 c3
      using Pair = double __attribute__((vector_size(16)));
      const Pair p0 = {pairs02[0], pairs02[1]}, p2 = {pairs02[2], pairs02[3]};
      const Pair p1 = {pairs13[0], pairs13[1]}, p3 = {pairs13[2], pairs13[3]};
      double* pairs = &out[0].sin;  // {sin, cos} by angle
      std::memcpy(pairs + 2 * a[0], &p0, sizeof p0);
      std::memcpy(pairs + 2 * a[1], &p1, sizeof p1);
      std::memcpy(pairs + 2 * a[2], &p2, sizeof p2);
      std::memcpy(pairs + 2 * a[3], &p3, sizeof p3);
    }
  } else {
    for (int i = 0; i < n; ++i) out[angles[i]] = sinCos(q[angles[i]]);
  }
}

// A pose X = (R, p) as the AVX2 set loads and stores it: its 12 doubles (R by
// columns, then p) as three 4-lane windows, always the same three, so that a
// child's loads of its parent's pose are served by the parent's stores (a load
// that straddles two stores waits for both to reach the cache).
struct PaddedPose {
  Lanes4 r0, r1, r2, p;  ///< R's columns and p, zero-padded
};
SINEW_ALWAYS_INLINE PaddedPose loadPose(const Transform& X) {
  Lanes4 w0, w1, w2;
  std::memcpy(&w0, X.storage(), sizeof w0);
  std::memcpy(&w1, X.storage() + 4, sizeof w1);
  std::memcpy(&w2, X.storage() + 8, sizeof w2);
  return {zeroPad(w0), zeroPad(__builtin_shufflevector(w0, w1, 3, 4, 5, 5)),
          zeroPad(__builtin_shufflevector(w1, w2, 2, 3, 4, 4)),
          zeroPad(__builtin_shufflevector(w2, w2, 1, 2, 3, 3))};
}
SINEW_ALWAYS_INLINE void storePose(const PaddedPose& X, Transform& out) {
  const Lanes4 w0 = __builtin_shufflevector(X.r0, X.r1, 0, 1, 2, 4);
  const Lanes4 w1 = __builtin_shufflevector(X.r1, X.r2, 1, 2, 4, 5);
  const Lanes4 w2 = __builtin_shufflevector(X.r2, X.p, 2, 4, 5, 6);
  double* data = out.updStorage();
  std::memcpy(data, &w0, sizeof w0);
  std::memcpy(data + 4, &w1, sizeof w1);
  std::memcpy(data + 8, &w2, sizeof w2);
}

// Column j of R diag(d) R^T for R's padded columns r0, r1, r2: the sum over k
// of d_k r_k (r_k)_j, each product formed as r_k (r_k)_j so that entries (i, j)
// and (j, i) are the same operations on the same numbers (exactly symmetric).
template <int j>
SINEW_ALWAYS_INLINE Lanes4 rotatedDiagonalColumn(const PaddedPose& X, const Vec3& d) {
  return (X.r0 * broadcast<j>(X.r0)) * d.x() + (X.r1 * broadcast<j>(X.r1)) * d.y() +
         (X.r2 * broadcast<j>(X.r2)) * d.z();
}

// What placePinAboutBo places: a Pin's body whose origin is on the axis, with M
// = B and a diagonal inertia, on an F that is its parent's frame or a translation of it.
SINEW_ALWAYS_INLINE bool isPinAboutBo(const Body& body, bool X_PFIsTranslation) {
  return body.MoIsBo && body.X_BMIsIdentity && body.I_Bo_BIsDiagonal &&
         (body.X_PFIsIdentity || X_PFIsTranslation);
}

// A Pin turning about Bo (MoIsBo, X_MB the identity, I_Bo_B diagonal) whose F
// is the parent's frame translated by p_PF, in the AVX2 set's lanes:
// R_GB = R_GP R(Z, q), p_GB = p_GP + R_GP p_PF, H = [R_GP z; 0], and the
// spatial inertia from R_GB. p_MoBo and H's linear part stay the zeros the
// cache was made with.
SINEW_ALWAYS_INLINE void placePinAboutBo(const Body& body, const SinCos& sc,
                                         const BodyPositionCache& parent,
                                         BodyPositionCache& out) {
  const PaddedPose P = loadPose(parent.X_GB);
  const Vec3& p_PF = body.X_PF.p();
  const Lanes4 p_PoBo = P.r0 * p_PF.x() + P.r1 * p_PF.y() + P.r2 * p_PF.z();
  const PaddedPose X{sc.cos * P.r0 + sc.sin * P.r1, sc.cos * P.r1 - sc.sin * P.r0, P.r2,
                     P.p + p_PoBo};
  storePose(X, out.X_GB);
  store3(p_PoBo, out.p_PoBo_G.data());
  store3(p_PoBo, out.p_PoMo_G.data());
  store3(P.r2, out.H_GB.col(0).data());
  const Vec3& c_B = body.massProperties.p_BBc;
  const Lanes4 c = X.r0 * c_B.x() + X.r1 * c_B.y() + X.r2 * c_B.z();
  const Vec3 d = body.I_Bo_B.moments();
  out.M_Bo_G.mass = body.massProperties.mass;
  store3(c, out.M_Bo_G.c.data());
  double* I_O = out.M_Bo_G.I_O.data();
  store3(rotatedDiagonalColumn<0>(X, d), I_O);
  store3(rotatedDiagonalColumn<1>(X, d), I_O + 3);
  store3(rotatedDiagonalColumn<2>(X, d), I_O + 6);
}

// A Pin about Bo on a parent welded to Ground: R_GB from its linear form in q,
// the origin and the axis as finalize() found them.
template <class FixedPin>
SINEW_ALWAYS_INLINE void placePinOnFixedParent(const FixedPin& pin, const Body& body,
                                               const SinCos& q, const BodyPositionCache& parent,
                                               BodyPositionCache& out) {
  out.X_GB = Transform(pin.R_GB.at(q), pin.p_GB);
  out.p_PoBo_G = pin.p_GB - parent.X_GB.p();
  out.p_PoMo_G = out.p_PoBo_G;
  out.p_MoBo_G.setZero();
  out.H_GB.col(0).head<3>() = pin.h_G;
  out.H_GB.col(0).tail<3>().setZero();
  setSpatialInertiaInGround(body, out);
}

// The general placement of body b (positionRun takes the Pins' fast ones first):
// X_GF = X_GP X_PF is composed only as far as X_PF needs (identity, a pure
// translation, or general); placeBody does the rest. Flattened, so that the
// kind's X_GM comes back in registers, not through memory.
template <class Mob>
[[gnu::flatten]] void positionKernel(Isa, const Mob& mob, const Body& body, bool X_PFIsTranslation,
                                     const double* q, const SinCos* qSinCos,
                                     const BodyPositionCache& parent, BodyPositionCache& out) {
  const double* qb = q + body.qStart;
  const SinCos& sc = std::is_same_v<Mob, PinMobilizer> ? qSinCos[body.qStart] : SinCos{};
  const Rotation& R_GP = parent.X_GB.R();
  if (body.X_PFIsIdentity)
    placeBody(mob, body, R_GP, Vec3::Zero(), qb, sc, parent, out);
  else if (X_PFIsTranslation)
    placeBody(mob, body, R_GP, mul(R_GP.matrix(), body.X_PF.p()), qb, sc, parent, out);
  else
    placeBody(mob, body, R_GP * body.X_PF.R(), mul(R_GP.matrix(), body.X_PF.p()), qb, sc,
              parent, out);
}

// The gyroscopic force b_B = [w x I_Bo w; m w x (w x c)] of a body turning at w.
SINEW_ALWAYS_INLINE void setGyroscopicForce(const SpatialInertia& M, const Vec3& w_B,
                                            BodyVelocityCache& out) {
  out.gyroscopic_G.head<3>() = w_B.cross(mulSymmetric(M.I_O, w_B));
  out.gyroscopic_G.tail<3>() = M.mass * w_B.cross(w_B.cross(M.c));
}

// A Pin turning about Bo (M's origin at Bo): H = [h; 0], so V_GB = [w_P + h u;
// v_P + w_P x p_PoBo] and a_B = [w_P x h u; w_P x (w_P x p_PoBo)].
// On a parent welded to Ground (w_P = v_P = 0): V_GB = [h u; 0] and a_B = 0.
SINEW_ALWAYS_INLINE void pinVelocityKernel(const Body& body, const double* u,
                                           const BodyPositionCache& pc,
                                           const BodyVelocityCache& parent,
                                           BodyVelocityCache& out) {
  const Vec3 w_FM = u[body.uStart] * pc.H_GB.col(0).head<3>();
  if (body.parentFixedToGround) {
    out.V_GB.head<3>() = w_FM;
    out.V_GB.tail<3>().setZero();
    out.coriolis_G.setZero();
    return setGyroscopicForce(pc.M_Bo_G, w_FM, out);
  }
  const Vec3 w_P = parent.V_GB.head<3>();
  const Vec3 w_B = w_P + w_FM;
  const Vec3 w_PxP = w_P.cross(pc.p_PoBo_G);
  out.V_GB.head<3>() = w_B;
  out.V_GB.tail<3>() = parent.V_GB.tail<3>() + w_PxP;
  out.coriolis_G.head<3>() = w_P.cross(w_FM);
  out.coriolis_G.tail<3>() = w_P.cross(w_PxP);
  setGyroscopicForce(pc.M_Bo_G, w_B, out);
}

// Inputs: q, u, this body's position cache, the parent's velocity.
// Outputs: V_GB, the Coriolis acceleration a_B (all of A_GB that is neither
// parent acceleration nor H udot) and the gyroscopic force b_B (Jain 2011,
// sec. 5.1; derivation in docs/ARCHITECTURE.md).
template <class Mob>
SINEW_ALWAYS_INLINE void velocityKernel(const Mob& mob, const Body& body, const double* q,
                                        const double* u, const BodyPositionCache& pc,
                                        const BodyVelocityCache& parent,
                                        BodyVelocityCache& out) {
  if constexpr (std::is_same_v<Mob, PinMobilizer>) {
    if (body.MoIsBo) return pinVelocityKernel(body, u, pc, parent, out);
  }
  constexpr int N = Mob::kNu;
  // Turning about Bo = Mo: H has no linear part, v_FM = 0 and p_PoMo = p_PoBo.
  const bool turnsAboutBo = kTurnsAboutMo<Mob> && body.MoIsBo;
  Vec3 w_FM, v_rel;  // H u, at Bo
  if constexpr (N == 1) {
    w_FM = u[body.uStart] * pc.H_GB.col(0).head<3>();
    v_rel = turnsAboutBo ? Vec3::Zero() : Vec3(u[body.uStart] * pc.H_GB.col(0).tail<3>());
  } else {
    const Eigen::Map<const JointVector<N>> ub(u + body.uStart, mob.nu());
    const SpatialVec V_rel = firstColumns<N>(pc.H_GB, mob.nu()) * ub;
    w_FM = V_rel.head<3>();
    v_rel = V_rel.tail<3>();
  }
  const Vec3 w_P = parent.V_GB.head<3>();
  const Vec3 w_B = w_P + w_FM;
  const Vec3 w_PxP = w_P.cross(pc.p_PoBo_G);
  out.V_GB.head<3>() = w_B;
  out.V_GB.tail<3>() = parent.V_GB.tail<3>() + w_PxP + v_rel;

  Vec3 alphaBias = w_P.cross(w_FM);
  Vec3 linearBias;
  if (turnsAboutBo) {  // the linear bias is w_P x (w_P x p_PoBo)
    linearBias = w_P.cross(w_PxP);
  } else {
    const Vec3 v_FM = body.MoIsBo ? v_rel : Vec3(v_rel - w_FM.cross(pc.p_MoBo_G));
    linearBias = w_P.cross(w_P.cross(pc.p_PoMo_G) + 2.0 * v_FM);
  }
  if constexpr (!kHasConstantH<Mob>) {
    const SpatialVec HDotU_F = mob.calcHDotU_FM(q + body.qStart, u + body.uStart);
    alphaBias += mul(pc.R_GF, HDotU_F.head<3>());
    linearBias += mul(pc.R_GF, HDotU_F.tail<3>());
  }
  if (!body.MoIsBo)
    linearBias += alphaBias.cross(pc.p_MoBo_G) + w_B.cross(w_B.cross(pc.p_MoBo_G));
  out.coriolis_G.head<3>() = alphaBias;
  out.coriolis_G.tail<3>() = linearBias;

  setGyroscopicForce(pc.M_Bo_G, w_B, out);
}

// The velocity kernels of a run [first, end) of bodies of one mobilizer kind,
// base to tip: one call per run, not per body.
template <class Mob>
[[gnu::noinline]] void velocityRun(Isa, std::type_identity<Mob>, const Body* bodies, int first,
                                   int end, const double* q, const double* u,
                                   const BodyPositionCache* position,
                                   BodyVelocityCache* velocity) {
  for (int b = first; b < end; ++b) {
    const Body& body = bodies[b];
    velocityKernel(*std::get_if<Mob>(&body.mobilizer), body, q, u, position[b],
                   velocity[body.parent], velocity[b]);
  }
}

// The position steps of a run [first, end) of bodies of one mobilizer kind,
// base to tip, in one call: the Pins' two lane-wise placements inline (what a
// chain of Pins takes), every other body through a call of positionKernel
// (inlined here, the general placement measured 25% slower on the humanoid).
template <class Mob, class FixedPin>
[[gnu::noinline]] void positionRun(Isa, std::type_identity<Mob>, const Body* bodies, int first,
                                   int end, const char* X_PFIsTranslation,
                                   const int* pinOnFixedParentOf,
                                   const FixedPin* pinsOnFixedParent, const double* q,
                                   const SinCos* qSinCos, BodyPositionCache* position) {
  for (int b = first; b < end; ++b) {
    const Body& body = bodies[b];
    const BodyPositionCache& parent = position[body.parent];
    if constexpr (std::is_same_v<Mob, PinMobilizer>) {
      const SinCos& sc = qSinCos[body.qStart];
      const int pin = pinOnFixedParentOf[b];
      if (pin >= 0) {
        placePinOnFixedParent(pinsOnFixedParent[pin], body, sc, parent, position[b]);
        continue;
      }
      if constexpr (std::is_same_v<L, Lanes4>) {
        if (isPinAboutBo(body, X_PFIsTranslation[b])) {
          placePinAboutBo(body, sc, parent, position[b]);
          continue;
        }
      }
    }
    positionKernel(Isa{}, *std::get_if<Mob>(&body.mobilizer), body, X_PFIsTranslation[b], q,
                   qSinCos, parent, position[b]);
  }
}
