#pragma once
// Spatial algebra on Eigen: the basic types and operators of Sinew's engine.
//
// Notation (monogram, as in the OpenSim/Simbody guide 5.4):
//   G            ground frame; B a body frame; P the parent body; F/M a mobilizer's
//                inboard (on P) and outboard (on B) frames; Bo the origin of B.
//   R_AB         orientation of frame B measured in A (columns: B's axes in A).
//   X_AB         pose of frame B in A (R_AB, p_AB); inner letters cancel:
//                X_AC = X_AB * X_BC.
//   p_AS         position vector from A's origin to point S, expressed in A; a
//                different expressed-in frame gets a suffix: p_PoBo_G.
//   V_GB         spatial velocity of B in G: [w_GB; v_GBo], angular first, the
//                linear part being the velocity of B's origin; expressed in G.
//   A_GB         spatial acceleration of B in G: [b_GB; a_GBo] (classical: the
//                time derivatives, in G, of the parts of V_GB).
//   F_GB         spatial force on B: [moment about Bo; force], expressed in G.
//   M_Bo         spatial inertia of B about Bo; P_Bo an articulated-body inertia.
//
// Spatial vectors are [angular; linear]. Shifting a spatial quantity from point
// Po to point Bo, with p = p_PoBo, uses Jain's rigid-body transformation
//   phi(p) = [1  [p]x; 0  1]:  V_B = phi^T V_P,  F_P = phi F_B,  P_P = phi P_B phi^T.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sinew {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat33 = Eigen::Matrix3d;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using SpatialVec = Eigen::Matrix<double, 6, 1>;
using SpatialMat = Eigen::Matrix<double, 6, 6>;

inline constexpr double kPi = 3.14159265358979323846;

inline Eigen::VectorBlock<SpatialVec, 3> angular(SpatialVec& v) { return v.head<3>(); }
inline Eigen::VectorBlock<SpatialVec, 3> linear(SpatialVec& v) { return v.tail<3>(); }
inline Eigen::VectorBlock<const SpatialVec, 3> angular(const SpatialVec& v) { return v.head<3>(); }
inline Eigen::VectorBlock<const SpatialVec, 3> linear(const SpatialVec& v) { return v.tail<3>(); }

inline SpatialVec spatialVec(const Vec3& angularPart, const Vec3& linearPart) {
  SpatialVec v;  // by halves: the comma initializer is often left out of line
  v.head<3>() = angularPart;
  v.tail<3>() = linearPart;
  return v;
}

/// The cross-product matrix [v]x, so that crossMatrix(v) * w == v.cross(w).
inline Mat33 crossMatrix(const Vec3& v) {
  Mat33 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Velocity shift V_B = phi(p)^T V_P: same angular velocity, v_B = v_P + w x p.
inline SpatialVec shiftVelocity(const SpatialVec& V_P, const Vec3& p_PB) {
  return spatialVec(angular(V_P), linear(V_P) + angular(V_P).cross(p_PB));
}

/// Force shift F_P = phi(p) F_B: the moment about P gains p x f.
inline SpatialVec shiftForce(const SpatialVec& F_B, const Vec3& p_PB) {
  return spatialVec(angular(F_B) + p_PB.cross(linear(F_B)), linear(F_B));
}

/// Spatial motion cross product (Featherstone's v x m) for [w; v] vectors.
inline SpatialVec crossMotion(const SpatialVec& a, const SpatialVec& b) {
  return spatialVec(angular(a).cross(angular(b)),
                    angular(a).cross(linear(b)) + linear(a).cross(angular(b)));
}

/// Spatial force cross product (Featherstone's v x* f) for [w; v] and [n; f].
inline SpatialVec crossForce(const SpatialVec& v, const SpatialVec& f) {
  return spatialVec(angular(v).cross(angular(f)) + linear(v).cross(linear(f)),
                    angular(v).cross(linear(f)));
}

}  // namespace sinew
