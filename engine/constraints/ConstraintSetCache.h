#pragma once
// ConstraintSet's per-State cache entries and small helpers, shared by
// ConstraintSet.cpp (equations, Jacobian, dynamics) and
// ConstraintSetProjection.cpp (projection, assembly). Internal to
// engine/constraints.
#include <cmath>
#include <span>
#include <sstream>
#include <stdexcept>

#include "engine/constraints/ConstraintSet.h"

namespace sinew {

// Instance stage: where each enabled constraint's equations go.
struct ConstraintSet::Equations {
  int mp = 0, m = 0;
  std::vector<int> holonomicRow;     ///< per constraint; -1 if disabled
  std::vector<int> nonholonomicRow;  ///< per constraint; -1 if disabled
  std::vector<int> active;           ///< enabled constraints that have equations
  std::vector<int> enabled;          ///< every enabled constraint (clamps too)
};

// Position stage (lazy): the constraint Jacobian, maxEquations x nu.
struct ConstraintSet::Jacobian {
  Matrix G;
  long evaluations = 0;
};

// Position stage (lazy): M^-1 G^T and the factored G M^-1 G^T.
struct ConstraintSet::Dynamics {
  Matrix MInvGt;
  Matrix S;
  PivotedLdlt factor;
  long evaluations = 0;
};

// Acceleration stage: multipliers and per-constraint forces.
struct ConstraintSet::Results {
  Vector lambda;
  std::vector<ConstraintForces> forces;
  bool forcesZero = false;  ///< every entry of `forces` is zero (nothing to clear)
};

// Scratch, sized at build time.
struct ConstraintSet::Workspace {
  std::vector<SpatialVec> bodyForces;      ///< nb; zero between uses
  std::vector<SpatialVec> bodyMotion;      ///< nb
  std::vector<SpatialVec> totalBodyForces; ///< nb
  std::vector<SpatialVec> localForces;     ///< largest constrained-body count
  Vector localMobility;                    ///< largest constrained-mobility count
  Vector totalMobilityForces, column, column2, du, du2;  ///< nu
  Vector dq, qSaved, qWork;                ///< nq
  Vector uSaved, uWork, uScale;            ///< nu
  Vector perr, verr, rhs, y;               ///< maxEquations
  Matrix normal;                           ///< maxEquations^2: A A^T
  Matrix scaledG;                          ///< maxEquations x nu: G D (projectU)
  PivotedLdlt normalFactor;
};

namespace constraintset {

inline double rms(const Vector& v, int n) {
  return n == 0 ? 0.0 : std::sqrt(v.head(n).squaredNorm() / n);
}

inline std::span<const double> span(const Vector& v) {
  return {v.data(), static_cast<size_t>(v.size())};
}

/// Row of local equation k of a constraint whose rows start at (h, n).
inline int rowOf(const Constraint& c, int h, int n, int k) {
  const int mp = c.getNumHolonomicEquations();
  return k < mp ? h + k : n + (k - mp);
}

inline void requireTolerance(const char* caller, double tolerance) {
  if (tolerance > 0 && std::isfinite(tolerance)) return;
  std::ostringstream out;
  out << caller << ": the constraint tolerance must be positive and finite; got " << tolerance;
  throw std::invalid_argument(out.str());
}

inline void requireEstimateSize(const char* caller, const Vector* estimate, int expected) {
  if (!estimate || estimate->size() == 0 || estimate->size() == expected) return;
  std::ostringstream out;
  out << caller << ": the error estimate has the wrong size; got " << estimate->size()
      << ", expected " << expected << " (or pass an empty vector or nullptr)";
  throw std::invalid_argument(out.str());
}

}  // namespace constraintset
}  // namespace sinew
