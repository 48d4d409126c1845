#include "engine/tree/MultibodyTree.h"

#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace sinew {
namespace {

bool isIdentity(const Transform& X) {
  return X.p().isZero(0.0) && X.R().matrix().isIdentity(0.0);
}

// Kinds whose qdot = u (they derive from QDotEqualsU and do not override it).
template <class Mob>
constexpr bool qDotEqualsU() {
  if constexpr (Mob::kNq == Eigen::Dynamic)
    return false;
  else
    return std::is_base_of_v<QDotEqualsU<Mob::kNq>, Mob>;
}

}  // namespace

MultibodyTree::MultibodyTree() {
  Body ground;
  ground.name = "ground";
  ground.parent = BodyIndex(-1);
  ground.mobilizer = WeldMobilizer{};
  bodies_.push_back(std::move(ground));
}

BodyIndex MultibodyTree::addBody(const std::string& name, BodyIndex parent,
                                 const Transform& X_PF, const Mobilizer& mobilizer,
                                 const Transform& X_BM, const MassProperties& massProperties) {
  if (finalized_)
    throw std::logic_error("MultibodyTree::addBody: cannot add body '" + name +
                           "'; the tree is finalized (its System is built)");
  if (parent.value < 0 || parent.value >= getNumBodies()) {
    std::ostringstream out;
    out << "MultibodyTree::addBody: body '" << name << "' has unknown parent index "
        << parent.value << "; expected 0 (ground) to " << getNumBodies() - 1;
    throw std::invalid_argument(out.str());
  }
  for (const Body& b : bodies_)
    if (b.name == name)
      throw std::invalid_argument("MultibodyTree::addBody: a body named '" + name +
                                  "' already exists; body names must be unique");
  Body body;
  body.name = name;
  body.parent = parent;
  body.mobilizer = mobilizer;
  body.X_PF = X_PF;
  body.X_BM = X_BM;
  body.X_MB = X_BM.inverse();
  body.X_PFIsIdentity = isIdentity(X_PF);
  body.X_BMIsIdentity = isIdentity(X_BM);
  body.MoIsBo = X_BM.p().isZero(0.0);
  body.massProperties = massProperties;
  body.I_Bo_B = massProperties.inertiaAboutOrigin();
  body.I_Bo_BIsDiagonal = body.I_Bo_B.products().isZero(0.0);
  body.nq = mobilizerNq(mobilizer);
  body.nu = mobilizerNu(mobilizer);
  const BodyIndex index(getNumBodies());
  bodies_[parent].children.push_back(index);
  bodies_.push_back(std::move(body));
  return index;
}

void MultibodyTree::setKernelSet(KernelSet set) {
  if (finalized_)
    throw std::logic_error(
        "MultibodyTree::setKernelSet: the tree is finalized (its System is built)");
  if (!isKernelSetAvailable(set))
    throw std::invalid_argument(
        "MultibodyTree::setKernelSet: this build or this processor has no AVX2 and FMA kernels");
  kernelSet_ = set;
}

void MultibodyTree::finalize(StateLayout& layout) {
  if (finalized_) throw std::logic_error("MultibodyTree::finalize: already finalized");
  nq_ = nu_ = 0;
  qDotIsU_ = true;
  X_PFIsTranslation_.clear();
  for (Body& b : bodies_) {
    X_PFIsTranslation_.push_back(b.X_PF.R().matrix().isIdentity(0.0));
    qDotIsU_ = qDotIsU_ && std::visit([](const auto& m) {
      return qDotEqualsU<std::decay_t<decltype(m)>>();
    }, b.mobilizer);
    b.qStart = nq_;
    b.uStart = nu_;
    nq_ += b.nq;
    nu_ += b.nu;
  }
  bodies_[0].fixedToGround = true;
  for (int b = 1; b < getNumBodies(); ++b) {  // parents come before their children
    Body& body = bodies_[b];
    body.parentFixedToGround = bodies_[body.parent].fixedToGround;
    body.fixedToGround = body.parentFixedToGround && body.nu == 0;
  }
  movingKindRuns_.clear();
  for (int b = 1; b < getNumBodies(); ++b) {
    const bool sameKind = bodies_[b].mobilizer.index() == bodies_[b - 1].mobilizer.index();
    if (bodies_[b].fixedToGround) continue;
    if (movingKindRuns_.empty() || movingKindRuns_.back().end != b || !sameKind)
      movingKindRuns_.push_back({b, b});
    movingKindRuns_.back().end = b + 1;
  }
  layout.nq += nq_;
  layout.nu += nu_;
  const size_t n = bodies_.size();
  TreeCache cache;
  cache.position.resize(n);
  cache.velocity.resize(n);
  cache.acceleration.resize(n);
  cache.scratchForces.resize(n);
  cache.scratchMotions.resize(n);
  cache.scratchPaddedForces.resize(n);
  cache.scratchPaddedMotions.resize(n);
  cache.scratchInertias.resize(n);
  cache.epsilon = Vector::Zero(nu_);
  cache.qSinCos.resize(nq_);
  placeFixedBodies(cache.position);  // every State starts from these poses
  findPinsOnFixedParents(cache.position);
  cacheIndex_ = layout.addCacheEntry("tree", Stage::Position, std::move(cache));
  ArticulatedInertiaCache articulated;
  articulated.bodies.resize(n);
  articulatedIndex_ = layout.addCacheEntry("articulated inertias", Stage::Position,
                                           std::move(articulated));
  MassMatrixCache massMatrix;
  massMatrix.M = Matrix::Zero(nu_, nu_);
  massMatrixIndex_ = layout.addCacheEntry("mass matrix", Stage::Position, std::move(massMatrix));
  finalized_ = true;
}

// The Pins about their origins on bodies welded to Ground (whose poses
// placeFixedBodies has put in `position`).
void MultibodyTree::findPinsOnFixedParents(const std::vector<BodyPositionCache>& position) {
  pinOnFixedParentOf_.assign(bodies_.size(), -1);
  pinsOnFixedParent_.clear();
  pinAngles_.clear();
  numPinAngles_ = 0;
  for (int b = 1; b < getNumBodies(); ++b) {
    const Body& body = bodies_[b];
    if (!body.fixedToGround && std::holds_alternative<PinMobilizer>(body.mobilizer)) {
      pinAngles_.push_back(body.qStart);
      ++numPinAngles_;
    }
    if (!body.parentFixedToGround || !body.MoIsBo ||
        !std::holds_alternative<PinMobilizer>(body.mobilizer))
      continue;
    const Transform X_GF = position[body.parent].X_GB * body.X_PF;
    pinOnFixedParentOf_[b] = static_cast<int>(pinsOnFixedParent_.size());
    pinsOnFixedParent_.push_back(
        {RotationAboutZTerms(X_GF.R(), body.X_MB.R()), X_GF.p(), X_GF.R().z()});
  }
  while (pinAngles_.size() % 4 != 0) pinAngles_.push_back(pinAngles_.back());  // sets of four
}

void MultibodyTree::requireFinalized(const char* caller) const {
  if (!finalized_)
    throw std::logic_error(std::string(caller) +
                           ": the tree is not finalized; build its System first");
}

BodyIndex MultibodyTree::findBody(const std::string& name) const {
  for (int i = 0; i < getNumBodies(); ++i)
    if (bodies_[i].name == name) return BodyIndex(i);
  std::string known;
  for (const Body& b : bodies_) known += (known.empty() ? "" : ", ") + b.name;
  throw std::invalid_argument("MultibodyTree::findBody: no body named '" + name +
                              "'; known bodies: " + known);
}

void MultibodyTree::setDefaultQ(Vector& q) const {
  for (const Body& b : bodies_)
    std::visit([&](const auto& m) { m.setDefaultQ(q.data() + b.qStart); }, b.mobilizer);
}

bool MultibodyTree::normalizeQ(Vector& q) const {
  bool any = false;
  for (const Body& b : bodies_)
    any |= std::visit([&](const auto& m) { return m.normalizeQ(q.data() + b.qStart); },
                      b.mobilizer);
  return any;
}

const Transform& MultibodyTree::getBodyTransform(const State& s, BodyIndex b) const {
  s.requireStage(Stage::Position, "MultibodyTree::getBodyTransform");
  return getCache(s).position.at(b).X_GB;
}

const SpatialVec& MultibodyTree::getBodyVelocity(const State& s, BodyIndex b) const {
  s.requireStage(Stage::Velocity, "MultibodyTree::getBodyVelocity");
  return getCache(s).velocity.at(b).V_GB;
}

const SpatialVec& MultibodyTree::getBodyAcceleration(const State& s, BodyIndex b) const {
  s.requireStage(Stage::Acceleration, "MultibodyTree::getBodyAcceleration");
  return getCache(s).acceleration.at(b).A_GB;
}

}  // namespace sinew
