// ConstraintSet: projection onto the constraint manifold and assembly
// (ConstraintSet.h documents the method).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/constraints/ConstraintSetCache.h"
#include "engine/system/System.h"

namespace sinew {

using namespace constraintset;

// Projection -------------------------------------------------------------------------------

void ConstraintSet::factorNormalMatrix(const State& s, int rows) const {
  const Matrix& G = jacobian(s).G;
  Workspace& ws = workspace(s);
  ws.normal.topLeftCorner(rows, rows).noalias() = G.topRows(rows) * G.topRows(rows).transpose();
  ws.normalFactor.factor(ws.normal, rows);
}

void ConstraintSet::minimumNormSolve(const State& s, int rows, const Vector& r,
                                     Vector& du) const {
  const Matrix& G = jacobian(s).G;
  Workspace& ws = workspace(s);
  ws.normalFactor.solve(r, ws.y);
  du.noalias() = G.topRows(rows).transpose() * ws.y.head(rows);
}

void ConstraintSet::factorScaledNormalMatrix(const State& s, int rows) const {
  const Matrix& G = jacobian(s).G;
  Workspace& ws = workspace(s);
  ws.scaledG.topRows(rows).noalias() = G.topRows(rows) * ws.uScale.asDiagonal();
  ws.normal.topLeftCorner(rows, rows).noalias() =
      ws.scaledG.topRows(rows) * ws.scaledG.topRows(rows).transpose();
  ws.normalFactor.factor(ws.normal, rows);
}

void ConstraintSet::scaledMinimumNormSolve(const State& s, int rows, const Vector& r,
                                           Vector& du) const {
  Workspace& ws = workspace(s);
  ws.normalFactor.solve(r, ws.y);
  du.noalias() = ws.scaledG.topRows(rows).transpose() * ws.y.head(rows);
  du.array() *= ws.uScale.array();
}

// Only enabled constraints clamp; with none (and no quaternion) q stays as it is.
bool ConstraintSet::clampQ(State& s) const {
  const MultibodyTree& tree = system_->getTree();
  system_->realize(s, Stage::Instance);  // which constraints are enabled
  const Equations& e = equations(s);
  Workspace& ws = workspace(s);
  ws.qWork = s.getQ();
  bool any = tree.normalizeQ(ws.qWork);
  if (!e.enabled.empty()) {
    const ConstraintContext ctx(tree, s);
    for (int i : e.enabled) any |= constraints_[i]->clampQ(ctx, ws.qWork);
  }
  if (!any || ws.qWork == s.getQ()) return false;
  s.updQ() = ws.qWork;
  return true;
}

bool ConstraintSet::clampU(State& s) const {
  const Equations& e = equations(s);
  if (e.enabled.empty()) return false;
  Workspace& ws = workspace(s);
  ws.uWork = s.getU();
  bool any = false;
  const ConstraintContext ctx(system_->getTree(), s);
  for (int i : e.enabled) any |= constraints_[i]->clampU(ctx, ws.uWork);
  if (!any || ws.uWork == s.getU()) return false;
  s.updU() = ws.uWork;
  return true;
}

ProjectionResult ConstraintSet::projectQ(State& s, double tolerance, Vector* qErrorEstimate,
                                         double projectionLimit) const {
  requireTolerance("System::projectQ", tolerance);
  requireEstimateSize("System::projectQ", qErrorEstimate, system_->getTree().nq());
  const System& system = *system_;
  const MultibodyTree& tree = system.getTree();
  ProjectionResult result;
  result.changed = clampQ(s);
  system.realize(s, Stage::Position);
  const int mp = equations(s).mp;
  Workspace& ws = workspace(s);
  double error = positionErrorNorm(s);
  if (error > projectionLimit) {  // too far for a local Newton iteration
    result.converged = false;
    result.finalError = error;
    return result;
  }
  if (mp > 0 && error > tolerance) {
    ws.qSaved = s.getQ();
    const double original = error;
    double previous = error;
    for (int iteration = 1; iteration <= kMaxProjectionIterations; ++iteration) {
      factorNormalMatrix(s, mp);
      minimumNormSolve(s, mp, ws.perr, ws.du);
      tree.calcQDot(s, ws.du, ws.dq);
      ws.qWork = s.getQ();
      Vector& q = s.updQ();
      q -= ws.dq;
      tree.normalizeQ(q);
      system.realize(s, Stage::Position);
      error = positionErrorNorm(s);
      result.iterations = iteration;
      if (error <= 0.1 * tolerance) break;
      if (iteration >= 2 && error > previous) {  // diverging: back to the previous iterate
        s.updQ() = ws.qWork;
        system.realize(s, Stage::Position);
        error = positionErrorNorm(s);
        break;
      }
      previous = error;
    }
    if (error > tolerance) {
      s.updQ() = ws.qSaved;
      system.realize(s, Stage::Position);
      error = original;
      result.converged = false;
    } else {
      result.changed = true;
    }
  }
  result.finalError = error;
  if (qErrorEstimate && qErrorEstimate->size() > 0 && result.iterations > 0 && result.converged) {
    // e_q -= N A^T (A A^T)^+ A N^+ e_q at the final q.
    tree.calcUFromQDot(s, *qErrorEstimate, ws.du);
    const Matrix& G = jacobian(s).G;
    ws.rhs.head(mp).noalias() = G.topRows(mp) * ws.du;
    factorNormalMatrix(s, mp);
    minimumNormSolve(s, mp, ws.rhs, ws.du2);
    tree.calcQDot(s, ws.du2, ws.dq);
    *qErrorEstimate -= ws.dq;
  }
  return result;
}

// u: the minimum correction in the norm |D^-1 du|, D = diag(max(|u_i|, 1)) from
// the u on entry (Simbody's relative scaling: relative change for |u_i| > 1):
//   A = G D,  du = D A^T (A A^T)^+ verr   (A A^T factored once; G is q's only).
ProjectionResult ConstraintSet::projectU(State& s, double tolerance, Vector* uErrorEstimate,
                                         double projectionLimit) const {
  requireTolerance("System::projectU", tolerance);
  requireEstimateSize("System::projectU", uErrorEstimate, system_->getTree().nu());
  const System& system = *system_;
  ProjectionResult result;
  system.realize(s, Stage::Velocity);
  if (clampU(s)) {
    result.changed = true;
    system.realize(s, Stage::Velocity);
  }
  const int m = equations(s).m;
  Workspace& ws = workspace(s);
  double error = velocityErrorNorm(s);
  if (error > projectionLimit) {
    result.converged = false;
    result.finalError = error;
    return result;
  }
  if (m > 0 && error > tolerance) {
    ws.uSaved = s.getU();
    ws.uScale = s.getU().cwiseAbs().cwiseMax(1.0);
    const double original = error;
    factorScaledNormalMatrix(s, m);
    double previous = error;
    for (int iteration = 1; iteration <= kMaxVelocityProjectionIterations; ++iteration) {
      scaledMinimumNormSolve(s, m, ws.verr, ws.du);
      s.updU() -= ws.du;
      system.realize(s, Stage::Velocity);
      error = velocityErrorNorm(s);
      result.iterations = iteration;
      if (error <= 0.1 * tolerance) break;
      if (iteration >= 2 && error > previous) {  // diverging: back to the previous iterate
        s.updU() += ws.du;
        system.realize(s, Stage::Velocity);
        error = velocityErrorNorm(s);
        break;
      }
      previous = error;
    }
    if (error > tolerance) {
      s.updU() = ws.uSaved;
      system.realize(s, Stage::Velocity);
      error = original;
      result.converged = false;
    } else {
      result.changed = true;
    }
  }
  result.finalError = error;
  if (uErrorEstimate && uErrorEstimate->size() > 0 && result.iterations > 0 && result.converged) {
    // e_u -= D A^T (A A^T)^+ G e_u, with the factorization above.
    const Matrix& G = jacobian(s).G;
    ws.rhs.head(m).noalias() = G.topRows(m) * (*uErrorEstimate);
    scaledMinimumNormSolve(s, m, ws.rhs, ws.du);
    *uErrorEstimate -= ws.du;
  }
  return result;
}

// Assembly -----------------------------------------------------------------------------------

int ConstraintSet::worstConstraint(const State& s, bool velocity, double& error,
                                   int& equation) const {
  const Equations& e = equations(s);
  Workspace& ws = workspace(s);
  if (velocity)
    velocityErrorNorm(s);
  else
    positionErrorNorm(s);
  int worst = -1;
  error = -1;
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const int k = velocity ? c.getNumEquations() : c.getNumHolonomicEquations();
    for (int j = 0; j < k; ++j) {
      const int row = rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], j);
      const double value = std::abs(velocity ? ws.verr[row] : ws.perr[row]);
      if (value > error) {
        error = value;
        worst = i;
        equation = j;
      }
    }
  }
  return worst;
}

// The assembled q nearest the guess q0 (ws.qSaved), from an assembled q:
// Gauss-Newton on  min |d|^2  subject to  perr(q0 + N d) = 0,  d = N^+ (q - q0).
// Linearized at q, the minimizer is d' = A^+ (A d - perr), so the step is
//   d' - d = -A^+ perr - (1 - A^+ A) d :
// the Newton step plus the removal of d's part tangent to the constraints. At
// the solution d is normal to the constraint manifold (q - q0 in range N A^T).
// Kept only if it ends assembled; else the Newton result stays.
void ConstraintSet::moveTowardGuess(State& s, double tolerance) const {
  const System& system = *system_;
  const MultibodyTree& tree = system.getTree();
  const int mp = equations(s).mp;
  Workspace& ws = workspace(s);
  ws.qWork = s.getQ();
  double error = positionErrorNorm(s);
  for (int iteration = 0; iteration < kMaxRefinementIterations; ++iteration) {
    ws.dq = s.getQ() - ws.qSaved;
    tree.calcUFromQDot(s, ws.dq, ws.du2);  // d
    factorNormalMatrix(s, mp);
    const Matrix& G = jacobian(s).G;
    ws.rhs.head(mp).noalias() = G.topRows(mp) * ws.du2;
    minimumNormSolve(s, mp, ws.rhs, ws.du);  // A^+ A d
    ws.du2 -= ws.du;                          // tangential part of d
    const double tangential = ws.du2.norm();
    if (tangential <= tolerance && error <= tolerance) break;
    minimumNormSolve(s, mp, ws.perr, ws.du);  // A^+ perr
    ws.du += ws.du2;
    tree.calcQDot(s, ws.du, ws.dq);
    Vector& q = s.updQ();
    q -= ws.dq;
    tree.normalizeQ(q);
    system.realize(s, Stage::Position);
    error = positionErrorNorm(s);
    if (!std::isfinite(error)) break;
  }
  if (!(error <= tolerance)) {
    s.updQ() = ws.qWork;
    system.realize(s, Stage::Position);
    positionErrorNorm(s);
  }
}

void ConstraintSet::assemble(State& s, double tolerance) const {
  requireTolerance("System::assemble", tolerance);
  const System& system = *system_;
  const MultibodyTree& tree = system.getTree();
  clampQ(s);
  system.realize(s, Stage::Position);
  const int mp = equations(s).mp;
  Workspace& ws = workspace(s);
  double error = positionErrorNorm(s);
  ws.qSaved = s.getQ();
  int iterations = 0;
  bool nudged = false;
  // Damped Newton: the minimum-norm step, halved until the error decreases.
  while (mp > 0 && error > tolerance && iterations < kMaxAssemblyIterations) {
    ++iterations;
    factorNormalMatrix(s, mp);
    minimumNormSolve(s, mp, ws.perr, ws.du);
    tree.calcQDot(s, ws.du, ws.dq);
    ws.qWork = s.getQ();
    double step = 1, trial = error;
    bool decreased = false;
    for (int halving = 0; halving < 12 && !decreased; ++halving, step *= 0.5) {
      Vector& q = s.updQ();
      q = ws.qWork - step * ws.dq;
      tree.normalizeQ(q);
      system.realize(s, Stage::Position);
      trial = positionErrorNorm(s);
      decreased = std::isfinite(trial) && trial < error;
    }
    if (!decreased && !nudged) {
      // Stalled at the first try: the guess may sit where a constraint's gradient
      // vanishes (a distance constraint at zero distance). Step off it once, by a
      // small deterministic displacement, and go on from there.
      nudged = true;
      Vector& q = s.updQ();
      q = ws.qWork;
      for (int i = 0; i < q.size(); ++i) q[i] += kAssemblyNudge * (i % 2 == 0 ? 1.0 : -1.0) * (1 + 0.1 * i);
      tree.normalizeQ(q);
      system.realize(s, Stage::Position);
      error = positionErrorNorm(s);
      continue;
    }
    if (!decreased) {  // stalled: keep the best point
      s.updQ() = ws.qWork;
      system.realize(s, Stage::Position);
      positionErrorNorm(s);
      break;
    }
    error = trial;
  }
  if (mp > 0 && error > tolerance) {
    double worstError = 0;
    int equation = 0;
    const int worst = worstConstraint(s, false, worstError, equation);
    const Constraint& c = *constraints_[worst];
    const std::string unit = c.positionErrorUnit(equation);
    std::ostringstream out;
    out << "assembly failed: constraint '" << c.getName() << "' error " << worstError
        << (unit.empty() ? "" : " ") << unit << " after " << iterations
        << " iterations; the guess may be too far or the constraints inconsistent";
    s.updQ() = ws.qSaved;
    throw std::runtime_error(out.str());
  }
  if (mp > 0) moveTowardGuess(s, tolerance);
  const ProjectionResult velocities =
      projectU(s, tolerance, nullptr, std::numeric_limits<double>::infinity());
  if (!velocities.converged) {
    double worstError = 0;
    int equation = 0;
    system.realize(s, Stage::Velocity);
    const int worst = worstConstraint(s, true, worstError, equation);
    std::ostringstream out;
    out << "assembly failed: the velocities cannot be projected; constraint '"
        << constraints_[worst]->getName() << "' has velocity error " << worstError
        << " (u left unchanged); the velocity constraints may be inconsistent";
    throw std::runtime_error(out.str());
  }
}

}  // namespace sinew
