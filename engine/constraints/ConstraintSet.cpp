#include "engine/constraints/ConstraintSet.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/constraints/ConstraintKinematics.h"
#include "engine/constraints/ConstraintSetCache.h"
#include "engine/system/System.h"

namespace sinew {

using namespace constraintset;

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
  hasRedundantCoordinates_ = false;
  for (int b = 0; b < nb; ++b) {
    const Body& body = tree.getBody(BodyIndex(b));
    hasRedundantCoordinates_ |= body.nq != body.nu;
  }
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
  equations.enabled.reserve(n);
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
                    &ws.uSaved, &ws.uWork, &ws.uScale})
    v->setZero(nu);
  for (Vector* v : {&ws.dq, &ws.qSaved, &ws.qWork}) v->setZero(nq);
  for (Vector* v : {&ws.perr, &ws.verr, &ws.rhs, &ws.y}) v->setZero(m);
  ws.normal = Matrix::Zero(m, m);
  ws.scaledG = Matrix::Zero(m, nu);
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

bool ConstraintSet::isProjectionIdentity(const State& s) const {
  requireBuilt("ConstraintSet::isProjectionIdentity");
  system_->realize(s, Stage::Instance);
  return !hasRedundantCoordinates_ && equations(s).enabled.empty();
}

const ConstraintSet::Equations& ConstraintSet::equations(const State& s) const {
  s.requireStage(Stage::Instance, "ConstraintSet (active equations)");
  Equations& e = s.updCacheEntry(equationsIndex_);
  if (s.isCacheEntryValid(equationsIndex_)) return e;
  e.active.clear();
  e.enabled.clear();
  int mp = 0, mv = 0;
  for (int i = 0; i < size(); ++i) {
    const Constraint& c = *constraints_[i];
    const bool enabled = c.isEnabled(s);
    if (enabled) e.enabled.push_back(i);
    const bool on = c.getNumEquations() > 0 && enabled;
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
  if (e.m == 0) return 0;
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

void ConstraintSet::multiplyByG(const State& s, const Vector& v, Vector& Gv) const {
  requireBuilt("ConstraintSet::multiplyByG");
  s.requireStage(Stage::Position, "ConstraintSet::multiplyByG");
  const MultibodyTree& tree = system_->getTree();
  if (v.size() != tree.nu()) {
    std::ostringstream out;
    out << "ConstraintSet::multiplyByG: v has the wrong size; got " << v.size() << ", expected "
        << tree.nu();
    throw std::invalid_argument(out.str());
  }
  const Equations& e = equations(s);
  Workspace& ws = workspace(s);
  Gv.resize(e.m);
  // verr is affine in (V, u): G v = verr(J v, v) - verr(0, 0).
  calcBodyVelocitiesFromU(tree, s, span(v), ws.bodyMotion);
  ws.column.setZero();
  const ConstraintContext ctx(tree, s);
  double local[Constraint::kMaxEquations], offset[Constraint::kMaxEquations];
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const int k = c.getNumEquations();
    c.calcVelocityErrors(ctx, ws.bodyMotion, span(v), std::span<double>(local, k));
    // ws.bodyForces is all zeros between uses: the body velocities of u = 0.
    c.calcVelocityErrors(ctx, ws.bodyForces, span(ws.column), std::span<double>(offset, k));
    for (int j = 0; j < k; ++j)
      Gv[rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], j)] = local[j] - offset[j];
  }
}

void ConstraintSet::multiplyByGTranspose(const State& s, const Vector& lambda,
                                         Vector& f) const {
  requireBuilt("ConstraintSet::multiplyByGTranspose");
  s.requireStage(Stage::Position, "ConstraintSet::multiplyByGTranspose");
  const Equations& e = equations(s);
  if (lambda.size() != e.m) {
    std::ostringstream out;
    out << "ConstraintSet::multiplyByGTranspose: lambda has the wrong size; got "
        << lambda.size() << ", expected " << e.m << " (the active equations)";
    throw std::invalid_argument(out.str());
  }
  const MultibodyTree& tree = system_->getTree();
  Workspace& ws = workspace(s);
  ws.totalMobilityForces.setZero();
  for (SpatialVec& F : ws.totalBodyForces) F.setZero();
  const ConstraintContext ctx(tree, s);
  double local[Constraint::kMaxEquations];
  for (int i : e.active) {
    const Constraint& c = *constraints_[i];
    const int k = c.getNumEquations();
    for (int j = 0; j < k; ++j) local[j] = lambda[rowOf(c, e.holonomicRow[i], e.nonholonomicRow[i], j)];
    const auto& bodies = c.getConstrainedBodies();
    const auto& mobilities = c.getConstrainedMobilities();
    const std::span<SpatialVec> F(ws.localForces.data(), bodies.size());
    const std::span<double> fm(ws.localMobility.data(), mobilities.size());
    c.calcGTransposeLambda(ctx, std::span<const double>(local, k), F, fm);
    for (size_t j = 0; j < bodies.size(); ++j) ws.totalBodyForces[bodies[j]] += F[j];
    for (size_t j = 0; j < mobilities.size(); ++j) ws.totalMobilityForces[mobilities[j]] += fm[j];
  }
  tree.multiplyBySystemJacobianTranspose(s, ws.totalBodyForces, f);
  f += ws.totalMobilityForces;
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
  if (e.m == 0 && results.forcesZero) return;
  for (ConstraintForces& f : results.forces) {
    f.multipliers.setZero();
    for (SpatialVec& F : f.bodyForces_G) F.setZero();
    f.mobilityForces.setZero();
  }
  results.forcesZero = e.m == 0;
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

}  // namespace sinew
