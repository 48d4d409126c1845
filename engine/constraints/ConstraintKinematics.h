#pragma once
// Kinematic building blocks of the constraint kinds, on the tree's public API.
//
// Stations: a point S fixed on body B at p_BS, r = R_GB p_BS its offset from Bo
// in G. For a body velocity V = [w; v] and acceleration A = [alpha; a] (about Bo):
//   v_S = v + w x r,   a_S = a + alpha x r + w_s x (w_s x r)
// where w_s is the state's angular velocity (the quadratic term belongs to the
// state, whatever V or A is being mapped). A force f at S is the spatial force
// [r x f; f] about Bo, whose power against V is f . v_S.
//
// Coordinates: q_i, coordinate `whichQ` of a body's mobilizer, and its rates
//   qdot_i = (N(q) u)_i,   qddot_i = (N udot + Ndot u)_i,
// computed with the mobilizer's own calcQDot / calcQDotDot. Row i of N maps
// the body's u to qdot_i; N_i^T lambda is the generalized force dual to it.
// Quaternion components are refused (they are not independent coordinates).
//
// Body motion from speeds (O(n), base to tip, the tree's position cache):
//   V_B = phi^T V_P + H_B v                 (J v; calcBodyVelocitiesFromU)
//   A_B = phi^T A_P + H_B udot + a_B        (calcBodyAccelerationsFromUDot)
// with a_B the Coriolis acceleration of the velocity stage.
#include <span>
#include <string>
#include <vector>

#include "engine/constraints/Constraint.h"

namespace sinew {

/// r = R_GB p_BS.
inline Vec3 stationOffset(const ConstraintContext& c, BodyIndex b, const Vec3& p_BS) {
  return c.X_GB(b).rotate(p_BS);
}
inline Vec3 stationVelocity(const SpatialVec& V, const Vec3& r) {
  return linear(V) + angular(V).cross(r);
}
/// a + alpha x r + w x (w x r), w the state's angular velocity of the body.
inline Vec3 stationAcceleration(const SpatialVec& A, const Vec3& w, const Vec3& r) {
  return linear(A) + angular(A).cross(r) + w.cross(w.cross(r));
}
/// [r x f; f], about Bo.
inline SpatialVec stationForce(const Vec3& r, const Vec3& f) { return spatialVec(r.cross(f), f); }

/// A station b on body B against a plane fixed on body A through station c
/// (on A) with unit normal n (fixed in A); in G, with d = p_b - p_c:
///   perr = n . d
///   verr = n . (v_b - v_C),   C the point of A coincident with b
///   aerr = (alpha_A x n + w_A x (w_A x n)) . d + 2 (w_A x n) . (v_b - v_c)
///          + n . (a_b - a_c)
/// One row of PointInPlane, two of PointOnLine. G^T lambda: lambda n at b on B,
/// -lambda n at C on A.
struct PointPlaneRow {
  BodyIndex a, b;
  Vec3 n_A;   ///< unit normal, in A
  Vec3 p_AC;  ///< the plane's point c, in A
  Vec3 p_BB;  ///< the station b, in B
  double perr(const ConstraintContext& c) const;
  double verr(const ConstraintContext& c, std::span<const SpatialVec> V_GB) const;
  double aerr(const ConstraintContext& c, std::span<const SpatialVec> A_GB) const;
  /// Adds the forces of G^T lambda to F_GB[slotA], F_GB[slotB].
  void addInForces(const ConstraintContext& c, double lambda, SpatialVec& F_A,
                   SpatialVec& F_B) const;
};

/// One coordinate of one body's mobilizer, bound to the tree.
struct CoordinateRef {
  BodyIndex body;
  int whichQ = 0;   ///< within the body's q
  int qIndex = 0;   ///< global q index
  int uStart = 0;   ///< the body's first global u
  int nu = 0;       ///< the body's number of u
  int slot = 0;     ///< first of the body's u among the constraint's constrained mobilities
  bool qdotIsU = false;  ///< N = 1 for this body: qdot_i = u_i
};

/// Checks `body` and `whichQ` (throws std::invalid_argument with `owner`'s name
/// and kind) and fills everything but `slot`.
CoordinateRef bindCoordinate(const MultibodyTree& tree, BodyIndex body, int whichQ,
                             const std::string& owner, const char* kind);

inline double coordinateValue(const ConstraintContext& c, const CoordinateRef& r) {
  return c.state().getQ()[r.qIndex];
}
/// (N(q) u)_i for the speeds u (all mobilities).
double coordinateRate(const ConstraintContext& c, const CoordinateRef& r,
                      std::span<const double> u);
/// (N udot + Ndot u)_i at the state's u.
double coordinateSecondRate(const ConstraintContext& c, const CoordinateRef& r,
                            std::span<const double> udot);
/// Row i of N(q): the body's nu coefficients of qdot_i (row[0..nu)).
void coordinateNRow(const ConstraintContext& c, const CoordinateRef& r, double* row);
/// Adds N_i^T lambda to the body's generalized forces f[slot .. slot + nu).
void addInCoordinateForce(const ConstraintContext& c, const CoordinateRef& r, double lambda,
                          std::span<double> f);

/// V = J v for every body (Position stage). V sized to the number of bodies.
void calcBodyVelocitiesFromU(const MultibodyTree& tree, const State& s,
                             std::span<const double> v, std::span<SpatialVec> V_GB);
/// A = J udot + (Coriolis terms) for every body (Velocity stage): the body
/// accelerations that `udot` would produce at the state's q and u.
void calcBodyAccelerationsFromUDot(const MultibodyTree& tree, const State& s,
                                   std::span<const double> udot, std::span<SpatialVec> A_GB);

}  // namespace sinew
