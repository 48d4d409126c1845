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
Transform calcX_GM(const Mob& mob, const Rotation& R_GF, const Vec3& p_GF, const double* q) {
  if constexpr (requires { mob.calcX_GM(R_GF, p_GF, q); })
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
                                   const BodyPositionCache& parent, BodyPositionCache& out) {
  const Vec3& p_GP = parent.X_GB.p();
  const Vec3 p_GF = p_GP + p_PoFo_G;
  if (body.MoIsBo) {  // X_GB = X_GM, or X_GM turned by the rotation X_MB
    out.X_GB = calcX_GM(mob, R_GF, p_GF, qb);
    if (!body.X_BMIsIdentity) out.X_GB.setR(out.X_GB.R() * body.X_MB.R());
    out.p_PoBo_G = out.X_GB.p() - p_GP;
    out.p_PoMo_G = out.p_PoBo_G;
    out.p_MoBo_G.setZero();
  } else {
    const Transform X_GM = calcX_GM(mob, R_GF, p_GF, qb);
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

// A Pin about Bo on a parent welded to Ground: R_GB from its linear form in q,
// the origin and the axis as finalize() found them.
template <class FixedPin>
SINEW_ALWAYS_INLINE void placePinOnFixedParent(const FixedPin& pin, const Body& body,
                                               const double* qb,
                                               const BodyPositionCache& parent,
                                               BodyPositionCache& out) {
  out.X_GB = Transform(pin.R_GB.at(sinCos(qb[0])), pin.p_GB);
  out.p_PoBo_G = pin.p_GB - parent.X_GB.p();
  out.p_PoMo_G = out.p_PoBo_G;
  out.p_MoBo_G.setZero();
  out.H_GB.col(0).head<3>() = pin.h_G;
  out.H_GB.col(0).tail<3>().setZero();
  setSpatialInertiaInGround(body, out);
}

// X_GF = X_GP X_PF is composed only as far as X_PF needs (identity, a pure
// translation, or general); placeBody does the rest. Flattened, so that the
// kind's X_GM comes back in registers, not through memory.
template <class Mob, class FixedPin>
[[gnu::flatten]] void positionKernel(Isa, const Mob& mob, const Body& body, bool X_PFIsTranslation,
                                     const FixedPin* pinOnFixedParent, const double* q,
                                     const BodyPositionCache& parent, BodyPositionCache& out) {
  const double* qb = q + body.qStart;
  if constexpr (std::is_same_v<Mob, PinMobilizer>) {
    if (pinOnFixedParent) return placePinOnFixedParent(*pinOnFixedParent, body, qb, parent, out);
  }
  const Rotation& R_GP = parent.X_GB.R();
  if (body.X_PFIsIdentity)
    placeBody(mob, body, R_GP, Vec3::Zero(), qb, parent, out);
  else if (X_PFIsTranslation)
    placeBody(mob, body, R_GP, mul(R_GP.matrix(), body.X_PF.p()), qb, parent, out);
  else
    placeBody(mob, body, R_GP * body.X_PF.R(), mul(R_GP.matrix(), body.X_PF.p()), qb, parent,
              out);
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
void pinVelocityKernel(const Body& body, const double* u, const BodyPositionCache& pc,
                       const BodyVelocityCache& parent, BodyVelocityCache& out) {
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
void velocityKernel(Isa, const Mob& mob, const Body& body, const double* q, const double* u,
                    const BodyPositionCache& pc, const BodyVelocityCache& parent,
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

