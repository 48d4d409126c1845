#pragma once
// Shared pieces of the mobilizer kinds. Every kind provides (see PinMobilizer.h
// for the contract in full):
//   kNq, kNu (or Eigen::Dynamic), nq(), nu(), kindName()
//   Transform calcX_FM(const double* q)                       X_FM(q)
//   void calcH_FM(const double* q, JointMatrix<kNu>& H_FM)   V_FM = H_FM u (at Mo, in F)
//   SpatialVec calcHDotU_FM(const double* q, const double* u) (d/dt H_FM) u, in F
//   void calcQDot(q, u, qdot)                                 qdot = N(q) u
//   void calcQDotDot(q, u, udot, qdotdot)                     N udot + Ndot u
//   void calcUFromQDot(q, qdot, u)                            u = N^-1 qdot
//   void setDefaultQ(double* q)                               the reference pose
//   bool normalizeQ(double* q)                                quaternions; false if none
#include <algorithm>

#include "engine/spatial/Transform.h"
#include "engine/tree/JointMatrix.h"

namespace sinew {

/// For mobilizers whose generalized speeds are the coordinate rates (N = 1).
template <int NQ>
struct QDotEqualsU {
  void calcQDot(const double*, const double* u, double* qdot) const { std::copy(u, u + NQ, qdot); }
  void calcQDotDot(const double*, const double*, const double* udot, double* qdotdot) const {
    std::copy(udot, udot + NQ, qdotdot);
  }
  void calcUFromQDot(const double*, const double* qdot, double* u) const {
    std::copy(qdot, qdot + NQ, u);
  }
  void setDefaultQ(double* q) const { std::fill(q, q + NQ, 0.0); }
  bool normalizeQ(double*) const { return false; }
};

}  // namespace sinew
