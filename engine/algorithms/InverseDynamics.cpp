// Recursive Newton-Euler inverse dynamics (Featherstone 2008, Table 5.1, in
// ground-frame form), M*v by the same passes without velocity terms, and the
// transpose of the system Jacobian.
#include <stdexcept>

#include "engine/state/SizeCheck.h"
#include "engine/tree/MultibodyTree.h"

namespace sinew {
namespace {

// Outward: A = phi^T A_P + H udot (+ a when velocity terms are included).
template <int N>
void accelerationOutward(int nu, const BodyPositionCache& pc, const SpatialVec& A_parent,
                         const double* udotB, SpatialVec& A) {
  A = shiftVelocity(A_parent, pc.p_PoBo_G);
  if constexpr (N != 0) {
    const Eigen::Map<const JointVector<N>> udot(udotB, nu);
    A.noalias() += firstColumns<N>(pc.H_GB, nu) * udot;
  }
}

// Inward: the mobility force of the body's joint, H^T F.
template <int N>
void projectOntoMobilities(int nu, const BodyPositionCache& pc, const SpatialVec& F,
                           double* out) {
  if constexpr (N != 0)
    Eigen::Map<JointVector<N>>(out, nu).noalias() = firstColumns<N>(pc.H_GB, nu).transpose() * F;
}

// Every operand is sized by the tree: nu for vectors, one entry per body for forces.
constexpr const char* kSizeFromTree = "size it from the tree (nu(), getNumBodies())";

}  // namespace

void MultibodyTree::calcResidualForce(const State& s, const Vector& udot,
                                      const Vector& mobilityForces,
                                      const std::vector<SpatialVec>& bodyForces_G,
                                      Vector& residual) const {
  s.requireStage(Stage::Velocity, "MultibodyTree::calcResidualForce");
  requireSize("MultibodyTree::calcResidualForce", "udot", udot.size(), nu_, kSizeFromTree);
  requireSize("MultibodyTree::calcResidualForce", "mobilityForces", mobilityForces.size(), nu_,
              kSizeFromTree);
  requireSize("MultibodyTree::calcResidualForce", "bodyForces", bodyForces_G.size(),
              getNumBodies(), kSizeFromTree);
  TreeCache& c = updCache(s);
  residual.resize(nu_);
  auto& A = c.scratchMotions;
  auto& F = c.scratchForces;
  A[0].setZero();
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      accelerationOutward<decltype(n)::value>(body.nu, c.position[b], A[body.parent],
                                              udot.data() + body.uStart, A[b]);
    });
    A[b] += c.velocity[b].coriolis_G;
    F[b] = c.position[b].M_Bo_G * A[b] + c.velocity[b].gyroscopic_G - bodyForces_G[b];
  }
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      projectOntoMobilities<decltype(n)::value>(body.nu, c.position[b], F[b],
                                                residual.data() + body.uStart);
    });
    if (body.parent != kGround) F[body.parent] += shiftForce(F[b], c.position[b].p_PoBo_G);
  }
  residual -= mobilityForces;
}

void MultibodyTree::calcMV(const State& s, const Vector& v, Vector& Mv) const {
  s.requireStage(Stage::Position, "MultibodyTree::calcMV");
  requireSize("MultibodyTree::calcMV", "v", v.size(), nu_, kSizeFromTree);
  TreeCache& c = updCache(s);
  Mv.resize(nu_);
  auto& A = c.scratchMotions;
  auto& F = c.scratchForces;
  A[0].setZero();
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      accelerationOutward<decltype(n)::value>(body.nu, c.position[b], A[body.parent],
                                              v.data() + body.uStart, A[b]);
    });
    F[b] = c.position[b].M_Bo_G * A[b];
  }
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      projectOntoMobilities<decltype(n)::value>(body.nu, c.position[b], F[b],
                                                Mv.data() + body.uStart);
    });
    if (body.parent != kGround) F[body.parent] += shiftForce(F[b], c.position[b].p_PoBo_G);
  }
}

void MultibodyTree::multiplyBySystemJacobianTranspose(const State& s,
                                                      const std::vector<SpatialVec>& F_G,
                                                      Vector& f) const {
  s.requireStage(Stage::Position, "MultibodyTree::multiplyBySystemJacobianTranspose");
  requireSize("MultibodyTree::multiplyBySystemJacobianTranspose", "F_G", F_G.size(),
              getNumBodies(), kSizeFromTree);
  TreeCache& c = updCache(s);
  f.resize(nu_);
  auto& F = c.scratchForces;
  for (int b = 0; b < getNumBodies(); ++b) F[b] = F_G[b];
  for (int b = getNumBodies() - 1; b >= 1; --b) {
    const Body& body = bodies_[b];
    visitNu(body.mobilizer, [&](auto n) {
      projectOntoMobilities<decltype(n)::value>(body.nu, c.position[b], F[b],
                                                f.data() + body.uStart);
    });
    if (body.parent != kGround) F[body.parent] += shiftForce(F[b], c.position[b].p_PoBo_G);
  }
}

void MultibodyTree::addInStationForce(const State& s, BodyIndex b, const Vec3& p_BS,
                                      const Vec3& f_G,
                                      std::vector<SpatialVec>& bodyForces_G) const {
  const Vec3 r_G = getBodyTransform(s, b).rotate(p_BS);
  bodyForces_G[b].head<3>() += r_G.cross(f_G);
  bodyForces_G[b].tail<3>() += f_G;
}

void MultibodyTree::addInBodyTorque(const State&, BodyIndex b, const Vec3& torque_G,
                                    std::vector<SpatialVec>& bodyForces_G) const {
  bodyForces_G[b].head<3>() += torque_G;
}

}  // namespace sinew
