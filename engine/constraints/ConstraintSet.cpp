#include "engine/constraints/ConstraintSet.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/constraints/ConstraintKinematics.h"
#include "engine/system/System.h"

namespace sinew {

// Instance stage: where each enabled constraint's equations go.
struct ConstraintSet::Equations {
  int mp = 0, m = 0;
  std::vector<int> holonomicRow;     ///< per constraint; -1 if disabled
  std::vector<int> nonholonomicRow;  ///< per constraint; -1 if disabled
  std::vector<int> active;           ///< enabled constraints that have equations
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
  Vector uSaved, uWork;                    ///< nu
  Vector perr, verr, rhs, y;               ///< maxEquations
  Matrix normal;                           ///< maxEquations^2: A A^T
  PivotedLdlt normalFactor;
};

namespace {

double rms(const Vector& v, int n) {
  return n == 0 ? 0.0 : std::sqrt(v.head(n).squaredNorm() / n);
}

void requireTolerance(const char* caller, double tolerance) {
  if (tolerance > 0 && std::isfinite(tolerance)) return;
  std::ostringstream out;
  out << caller << ": the constraint tolerance must be positive and finite; got " << tolerance;
  throw std::invalid_argument(out.str());
}

void requireEstimateSize(const char* caller, const Vector* estimate, int expected) {
  if (!estimate || estimate->size() == 0 || estimate->size() == expected) return;
  std::ostringstream out;
  out << caller << ": the error estimate has the wrong size; got " << estimate->size()
      << ", expected " << expected << " (or pass an empty vector or nullptr)";
  throw std::invalid_argument(out.str());
}

std::span<const double> span(const Vector& v) { return {v.data(), static_cast<size_t>(v.size())}; }

}  // namespace

// Building ---------------------------------------------------------------------------

void ConstraintSet::add(std::unique_ptr<Constraint> constraint) {
  if (system_)
    throw std::logic_error("System::addConstraint: cannot add constraint '" +
                           constraint->getName() + "'; the system is already built");
  for (const auto& c : constraints_)
    if (c->getName() == constraint->getName())
      throw std::invalid_argument("System::addConstraint: a constraint named '" +
                                  constraint->getName() +
                                  "' already exists; constraint names must be unique");
  constraints_.push_back(std::move(constraint));
}

void ConstraintSet::build(const System& system, StateLayout& layout) {
  const MultibodyTree& tree = system.getTree();
  const int nb = tree.getNumBodies(), nu = tree.nu(), nq = tree.nq();
  maxEquations_ = 0;
  size_t maxBodies = 0, maxMobilities = 0;
  for (auto& c : constraints_) {
    c->bind(tree);
    c->allocate(layout);
    maxEquations_ += c->getNumEquations();
    maxBodies = std::max(maxBodies, c->getConstrainedBodies().size());
    maxMobilities = std::max(maxMobilities, c->getConstrainedMobilities().size());
  }
  const int n = static_cast<int>(constraints_.size());
  const int m = maxEquations_;

  Equations equations;
  equations.holonomicRow.assign(n, -1);
  equations.nonholonomicRow.assign(n, -1);
  equations.active.reserve(n);
  equationsIndex_ = layout.addCacheEntry("constraints: equations", Stage::Instance,
                                         std::move(equations));
  Jacobian jacobian;
  jacobian.G = Matrix::Zero(m, nu);
  jacobianIndex_ = layout.addCacheEntry("constraints: jacobian", Stage::Position,
                                        std::move(jacobian));
  Dynamics dynamics;
  dynamics.MInvGt = Matrix::Zero(nu, m);
  dynamics.S = Matrix::Zero(m, m);
  dynamics.factor.reserve(m);
  dynamicsIndex_ = layout.addCacheEntry("constraints: G M^-1 G^T", Stage::Position,
                                        std::move(dynamics));
  Results results;
  results.lambda = Vector::Zero(m);
  for (const auto& c : constraints_) {
    ConstraintForces f;
    f.multipliers = Vector::Zero(c->getNumEquations());
    f.bodyForces_G.assign(c->getConstrainedBodies().size(), SpatialVec::Zero());
    f.mobilityForces = Vector::Zero(static_cast<int>(c->getConstrainedMobilities().size()));
    results.forces.push_back(std::move(f));
  }
  resultsIndex_ = layout.addCacheEntry("constraints: forces", Stage::Acceleration,
                                       std::move(results));
  Workspace ws;
  ws.bodyForces.assign(nb, SpatialVec::Zero());
  ws.bodyMotion.assign(nb, SpatialVec::Zero());
  ws.totalBodyForces.assign(nb, SpatialVec::Zero());
  ws.localForces.assign(std::max<size_t>(maxBodies, 1), SpatialVec::Zero());
  ws.localMobility = Vector::Zero(static_cast<int>(std::max<size_t>(maxMobilities, 1)));
  for (Vector* v : {&ws.totalMobilityForces, &ws.column, &ws.column2, &ws.du, &ws.du2,
                    &ws.uSaved, &ws.uWork})
    v->setZero(nu);
  for (Vector* v : {&ws.dq, &ws.qSaved, &ws.qWork}) v->setZero(nq);
  for (Vector* v : {&ws.perr, &ws.verr, &ws.rhs, &ws.y}) v->setZero(m);
  ws.normal = Matrix::Zero(m, m);
  ws.normalFactor.reserve(m);
  workspaceIndex_ = layout.addCacheEntry("constraints: workspace", Stage::Topology,
                                         std::move(ws));
  system_ = &system;
}

int ConstraintSet::findIndex(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (constraints_[i]->getName() == name) return i;
  std::string known;
  for (const auto& c : constraints_) known += (known.empty() ? "" : ", ") + c->getName();
  throw std::invalid_argument("ConstraintSet::findIndex: no constraint named '" + name +
                              "'; known constraints: " + (known.empty() ? "(none)" : known));
}

void ConstraintSet::requireBuilt(const char* caller) const {
  if (!system_)
    throw std::logic_error(std::string(caller) + ": the System is not built; call buildSystem()");
}

// Cache entries ----------------------------------------------------------------------

ConstraintSet::Workspace& ConstraintSet::workspace(const State& s) const {
  return s.updCacheEntry(workspaceIndex_);
}

const ConstraintSet::Equations& ConstraintSet::equations(const State& s) const {
  s.requireStage(Stage::Instance, "ConstraintSet (active equations)");
  Equations& e = s.updCacheEntry(equationsIndex_);
  if (s.isCacheEntryValid(equationsIndex_)) return e;
  e.active.clear();
  int mp = 0, mv = 0;
  for (int i = 0; i < size(); ++i) {
    const Constraint& c = *constraints_[i];
    const bool on = c.getNumEquations() > 0 && c.isEnabled(s);
    e.holonomicRow[i] = on ? mp : -1;
    if (on) {
      e.active.push_back(i);
      mp += c.getNumHolonomicEquations();
    }
  }
  for (int i : e.active) {
    e.nonholonomicRow[i] = mp + mv;
    mv += constraints_[i]->getNumNonholonomicEquations();
  }
  for (int i = 0; i < size(); ++i)
    if (e.holonomicRow[i] < 0) e.nonholonomicRow[i] = -1;
  e.mp = mp;
  e.m = mp + mv;
  s.markCacheEntryValid(equationsIndex_);
  return e;
}

namespace {

// Row of local equation k of a constraint whose rows start at (h, n).
inline int rowOf(const Constraint& c, int h, int n, int k) {
  const int mp = c.getNumHolonomicEquations();
  return k < mp ? h + k : n + (k - mp);
}

}  // namespace

// G, row by row: row k = (G^T e_k)^T, through the constraint's forces and J^T.
const ConstraintSet::Jacobian& ConstraintSet::jacobian(const State& s) const {
  s.requireStage(Stage::Position, "ConstraintSet::getJacobian");
  Jacobian& J = s.updCacheEntry(jacobianIndex_);
  if (s.isCacheEntryValid(jacobianIndex_)) return J;
  const Equations& e = equations(s);
  const MultibodyTree& tree = system_->getTree();
  Workspace& ws = workspace(s);
  const ConstraintContext ctx(tree, s);
  double unit[Constraint::kMaxEquations] = {};
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const auto& bodies = c.getConstrainedBodies();
    const auto& mobilities = c.getConstrainedMobilities();
    const std::span<SpatialVec> F(ws.localForces.data(), bodies.size());
    const std::span<double> f(ws.localMobility.data(), mobilities.size());
    for (int k = 0; k < c.getNumEquations(); ++k) {
      unit[k] = 1;
      c.calcGTransposeLambda(ctx, std::span<const double>(unit, c.getNumEquations()), F, f);
      unit[k] = 0;
      if (bodies.empty()) {
        ws.column.setZero();
      } else {
        for (size_t j = 0; j < bodies.size(); ++j) ws.bodyForces[bodies[j]] += F[j];
        tree.multiplyBySystemJacobianTranspose(s, ws.bodyForces, ws.column);
        for (BodyIndex b : bodies) ws.bodyForces[b].setZero();
      }
      for (size_t j = 0; j < mobilities.size(); ++j) ws.column[mobilities[j]] += f[j];
      J.G.row(rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], k)) = ws.column.transpose();
    }
  }
  ++J.evaluations;
  s.markCacheEntryValid(jacobianIndex_);
  return J;
}

// M^-1 G^T by m O(n) products, then S = G M^-1 G^T, factored.
const ConstraintSet::Dynamics& ConstraintSet::dynamics(const State& s) const {
  Dynamics& D = s.updCacheEntry(dynamicsIndex_);
  if (s.isCacheEntryValid(dynamicsIndex_)) return D;
  const int m = equations(s).m;
  const Matrix& G = jacobian(s).G;
  const MultibodyTree& tree = system_->getTree();
  Workspace& ws = workspace(s);
  for (int k = 0; k < m; ++k) {
    ws.column = G.row(k).transpose();
    tree.calcMInvV(s, ws.column, ws.column2);
    D.MInvGt.col(k) = ws.column2;
  }
  D.S.topLeftCorner(m, m).noalias() = G.topRows(m) * D.MInvGt.leftCols(m);
  D.factor.factor(D.S, m);
  ++D.evaluations;
  s.markCacheEntryValid(dynamicsIndex_);
  return D;
}

// Errors -----------------------------------------------------------------------------

int ConstraintSet::getNumHolonomicEquations(const State& s) const {
  requireBuilt("ConstraintSet::getNumHolonomicEquations");
  return equations(s).mp;
}
int ConstraintSet::getNumEquations(const State& s) const {
  requireBuilt("ConstraintSet::getNumEquations");
  return equations(s).m;
}
int ConstraintSet::getHolonomicRow(const State& s, int i) const {
  get(i);
  return equations(s).holonomicRow[i];
}
int ConstraintSet::getNonholonomicRow(const State& s, int i) const {
  get(i);
  return equations(s).nonholonomicRow[i];
}

double ConstraintSet::positionErrorNorm(const State& s) const {
  const Equations& e = equations(s);
  Workspace& ws = workspace(s);
  const ConstraintContext ctx(system_->getTree(), s);
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const int mp = c.getNumHolonomicEquations();
    if (mp > 0) c.calcPositionErrors(ctx, std::span<double>(ws.perr.data() + e.holonomicRow[i], mp));
  }
  return rms(ws.perr, e.mp);
}

double ConstraintSet::velocityErrorNorm(const State& s) const {
  const Equations& e = equations(s);
  Workspace& ws = workspace(s);
  const MultibodyTree& tree = system_->getTree();
  for (int b = 0; b < tree.getNumBodies(); ++b)
    ws.bodyMotion[b] = tree.getCache(s).velocity[b].V_GB;
  const ConstraintContext ctx(tree, s);
  double local[Constraint::kMaxEquations];
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const int k = c.getNumEquations();
    c.calcVelocityErrors(ctx, ws.bodyMotion, span(s.getU()), std::span<double>(local, k));
    for (int j = 0; j < k; ++j)
      ws.verr[rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], j)] = local[j];
  }
  return rms(ws.verr, e.m);
}

void ConstraintSet::accelerationErrors(const State& s, const std::vector<SpatialVec>& A_GB,
                                       const Vector& udot, Vector& aerr) const {
  const Equations& e = equations(s);
  const ConstraintContext ctx(system_->getTree(), s);
  double local[Constraint::kMaxEquations];
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const int k = c.getNumEquations();
    c.calcAccelerationErrors(ctx, A_GB, span(udot), std::span<double>(local, k));
    for (int j = 0; j < k; ++j)
      aerr[rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], j)] = local[j];
  }
}

void ConstraintSet::calcPositionErrors(const State& s, Vector& perr) const {
  requireBuilt("ConstraintSet::calcPositionErrors");
  s.requireStage(Stage::Position, "ConstraintSet::calcPositionErrors");
  positionErrorNorm(s);
  perr = workspace(s).perr.head(equations(s).mp);
}

void ConstraintSet::calcVelocityErrors(const State& s, Vector& verr) const {
  requireBuilt("ConstraintSet::calcVelocityErrors");
  s.requireStage(Stage::Velocity, "ConstraintSet::calcVelocityErrors");
  velocityErrorNorm(s);
  verr = workspace(s).verr.head(equations(s).m);
}

void ConstraintSet::calcAccelerationErrors(const State& s, Vector& aerr) const {
  requireBuilt("ConstraintSet::calcAccelerationErrors");
  s.requireStage(Stage::Acceleration, "ConstraintSet::calcAccelerationErrors");
  const MultibodyTree& tree = system_->getTree();
  std::vector<SpatialVec> A(tree.getNumBodies());
  for (int b = 0; b < tree.getNumBodies(); ++b) A[b] = tree.getBodyAcceleration(s, BodyIndex(b));
  aerr.resize(equations(s).m);
  accelerationErrors(s, A, s.getUDot(), aerr);
}

void ConstraintSet::calcAccelerationErrors(const State& s, const Vector& udot,
                                           Vector& aerr) const {
  requireBuilt("ConstraintSet::calcAccelerationErrors");
  s.requireStage(Stage::Velocity, "ConstraintSet::calcAccelerationErrors");
  const MultibodyTree& tree = system_->getTree();
  if (udot.size() != tree.nu()) {
    std::ostringstream out;
    out << "ConstraintSet::calcAccelerationErrors: udot has the wrong size; got " << udot.size()
        << ", expected " << tree.nu();
    throw std::invalid_argument(out.str());
  }
  std::vector<SpatialVec> A(tree.getNumBodies());
  calcBodyAccelerationsFromUDot(tree, s, span(udot), A);
  aerr.resize(equations(s).m);
  accelerationErrors(s, A, udot, aerr);
}

void ConstraintSet::calcAccelerationBias(const State& s, Vector& b) const {
  calcAccelerationErrors(s, Vector::Zero(system_->getTree().nu()), b);
  b = -b;
}

const Matrix& ConstraintSet::getJacobian(const State& s) const {
  requireBuilt("ConstraintSet::getJacobian");
  return jacobian(s).G;
}

const Vector& ConstraintSet::getMultipliers(const State& s) const {
  requireBuilt("ConstraintSet::getMultipliers");
  s.requireStage(Stage::Acceleration, "ConstraintSet::getMultipliers");
  return s.getCacheEntry(resultsIndex_).lambda;
}

const ConstraintForces& ConstraintSet::getForces(const State& s, int i) const {
  requireBuilt("ConstraintSet::getForces");
  get(i);
  s.requireStage(Stage::Acceleration, "ConstraintSet::getForces");
  return s.getCacheEntry(resultsIndex_).forces[i];
}

long ConstraintSet::getJacobianEvaluationCount(const State& s) const {
  requireBuilt("ConstraintSet::getJacobianEvaluationCount");
  return s.getCacheEntry(jacobianIndex_).evaluations;
}

long ConstraintSet::getDynamicsEvaluationCount(const State& s) const {
  requireBuilt("ConstraintSet::getDynamicsEvaluationCount");
  return s.getCacheEntry(dynamicsIndex_).evaluations;
}

// Constrained forward dynamics -----------------------------------------------------------

void ConstraintSet::realizeAcceleration(const State& s, const Vector& mobilityForces,
                                        const std::vector<SpatialVec>& bodyForces_G) const {
  const Equations& e = equations(s);
  Results& results = s.updCacheEntry(resultsIndex_);
  for (ConstraintForces& f : results.forces) {
    f.multipliers.setZero();
    for (SpatialVec& F : f.bodyForces_G) F.setZero();
    f.mobilityForces.setZero();
  }
  if (e.m == 0) return;
  const MultibodyTree& tree = system_->getTree();
  Workspace& ws = workspace(s);
  // Right-hand side aerr(udot0), from the unconstrained ABA's accelerations.
  const TreeCache& cache = tree.getCache(s);
  for (int b = 0; b < tree.getNumBodies(); ++b) ws.bodyMotion[b] = cache.acceleration[b].A_GB;
  accelerationErrors(s, ws.bodyMotion, s.updUDotCache(), ws.rhs);
  const Dynamics& D = dynamics(s);
  D.factor.solve(ws.rhs, results.lambda);

  // Constraint forces -G_c^T lambda_c, reported and added to the applied ones.
  ws.totalMobilityForces = mobilityForces;
  for (int b = 0; b < tree.getNumBodies(); ++b) ws.totalBodyForces[b] = bodyForces_G[b];
  const ConstraintContext ctx(tree, s);
  double local[Constraint::kMaxEquations];
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    ConstraintForces& out = results.forces[i];
    const int k = c.getNumEquations();
    for (int j = 0; j < k; ++j)
      local[j] = results.lambda[rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], j)];
    out.multipliers = Eigen::Map<const Vector>(local, k);
    c.calcGTransposeLambda(ctx, std::span<const double>(local, k), out.bodyForces_G,
                           std::span<double>(out.mobilityForces.data(),
                                             static_cast<size_t>(out.mobilityForces.size())));
    const auto& bodies = c.getConstrainedBodies();
    for (size_t j = 0; j < bodies.size(); ++j) {
      out.bodyForces_G[j] = -out.bodyForces_G[j];
      ws.totalBodyForces[bodies[j]] += out.bodyForces_G[j];
    }
    const auto& mobilities = c.getConstrainedMobilities();
    out.mobilityForces = -out.mobilityForces;
    for (size_t j = 0; j < mobilities.size(); ++j)
      ws.totalMobilityForces[mobilities[j]] += out.mobilityForces[j];
  }
  tree.realizeAcceleration(s, ws.totalMobilityForces, ws.totalBodyForces, s.updUDotCache());
}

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

bool ConstraintSet::clampQ(State& s) const {
  const MultibodyTree& tree = system_->getTree();
  Workspace& ws = workspace(s);
  ws.qWork = s.getQ();
  tree.normalizeQ(ws.qWork);
  const ConstraintContext ctx(tree, s);
  for (const auto& c : constraints_)
    if (c->isEnabled(s)) c->clampQ(ctx, ws.qWork);
  if (ws.qWork == s.getQ()) return false;
  s.updQ() = ws.qWork;
  return true;
}

bool ConstraintSet::clampU(State& s) const {
  const MultibodyTree& tree = system_->getTree();
  Workspace& ws = workspace(s);
  ws.uWork = s.getU();
  bool any = false;
  const ConstraintContext ctx(tree, s);
  for (const auto& c : constraints_)
    if (c->isEnabled(s)) any |= c->clampU(ctx, ws.uWork);
  if (!any || ws.uWork == s.getU()) return false;
  s.updU() = ws.uWork;
  return true;
}

ProjectionResult ConstraintSet::projectQ(State& s, double tolerance,
                                         Vector* qErrorEstimate) const {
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
  if (mp > 0 && error > tolerance) {
    ws.qSaved = s.getQ();
    const double original = error;
    double previous = error;
    for (int iteration = 1; iteration <= kMaxProjectionIterations; ++iteration) {
      factorNormalMatrix(s, mp);
      minimumNormSolve(s, mp, ws.perr, ws.du);
      tree.calcQDot(s, ws.du, ws.dq);
      Vector& q = s.updQ();
      q -= ws.dq;
      tree.normalizeQ(q);
      system.realize(s, Stage::Position);
      error = positionErrorNorm(s);
      result.iterations = iteration;
      if (error <= 0.1 * tolerance) break;
      if (iteration >= 2 && error > previous) break;  // diverging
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
  if (qErrorEstimate && qErrorEstimate->size() > 0 && mp > 0 && result.converged) {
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

ProjectionResult ConstraintSet::projectU(State& s, double tolerance,
                                         Vector* uErrorEstimate) const {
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
  if (m > 0 && error > tolerance) {
    ws.uSaved = s.getU();
    const double original = error;
    factorNormalMatrix(s, m);  // G depends on q only: factored once
    for (int iteration = 1; iteration <= 2; ++iteration) {
      minimumNormSolve(s, m, ws.verr, ws.du);
      s.updU() -= ws.du;
      system.realize(s, Stage::Velocity);
      error = velocityErrorNorm(s);
      result.iterations = iteration;
      if (error <= 0.1 * tolerance) break;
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
  if (uErrorEstimate && uErrorEstimate->size() > 0 && m > 0 && result.converged) {
    const Matrix& G = jacobian(s).G;
    ws.rhs.head(m).noalias() = G.topRows(m) * (*uErrorEstimate);
    factorNormalMatrix(s, m);
    minimumNormSolve(s, m, ws.rhs, ws.du);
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
  const ProjectionResult velocities = projectU(s, tolerance, nullptr);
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
