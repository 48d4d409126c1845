#include "engine/state/State.h"

#include "engine/state/SizeCheck.h"

#include <sstream>
#include <stdexcept>

namespace sinew {
namespace {

constexpr const char* kSizeFromState = "size it from the State (nq(), nu(), nz())";

void requireIndex(const char* caller, int i, size_t size) {
  if (i >= 0 && static_cast<size_t>(i) < size) return;
  std::ostringstream out;
  out << caller << ": index " << i << " is out of range; expected 0 <= index < " << size;
  throw std::out_of_range(out.str());
}

}  // namespace

void throwWrongSize(const char* caller, const char* what, Eigen::Index got, Eigen::Index expected,
                    const char* hint) {
  std::ostringstream out;
  out << caller << ": " << what << " has the wrong size; got " << got << ", expected "
      << expected << "; " << hint;
  throw std::invalid_argument(out.str());
}

int StateLayout::addZ(const std::string& name, double defaultValue) {
  zNames.push_back(name);
  zDefaults.conservativeResize(zDefaults.size() + 1);
  zDefaults(zDefaults.size() - 1) = defaultValue;
  return static_cast<int>(zNames.size()) - 1;
}

int StateLayout::addInstanceParameter(const std::string& name, double defaultValue) {
  instanceNames.push_back(name);
  instanceDefaults.push_back(defaultValue);
  return static_cast<int>(instanceNames.size()) - 1;
}

int StateLayout::addDiscreteVariable(DiscreteVariableInfo info) {
  if (info.invalidates <= Stage::Model)
    throw std::invalid_argument("StateLayout::addDiscreteVariable: discrete variable '" +
                                info.name + "' must invalidate Instance or a later stage");
  discrete.push_back(std::move(info));
  return static_cast<int>(discrete.size()) - 1;
}

State::State(std::shared_ptr<const StateLayout> layout, std::uint64_t systemId)
    : layout_(std::move(layout)), systemId_(systemId) {
  const StateLayout& l = *layout_;
  q_ = Vector::Zero(l.nq);
  u_ = Vector::Zero(l.nu);
  z_ = l.zDefaults;
  qdot_ = Vector::Zero(l.nq);
  udot_ = Vector::Zero(l.nu);
  zdot_ = Vector::Zero(z_.size());
  instance_ = l.instanceDefaults;
  for (const DiscreteVariableInfo& d : l.discrete) discrete_.push_back(d.defaultValue);
  for (const CacheEntryInfo& c : l.cache) cache_.push_back(c.prototype->clone());
  cacheValid_.assign(cache_.size(), 0);
  validEntries_.assign(cache_.size(), -1);
  stage_ = Stage::Model;
}

State::State(const State& other)
    : layout_(other.layout_),
      systemId_(other.systemId_),
      time_(other.time_),
      q_(other.q_),
      u_(other.u_),
      z_(other.z_),
      instance_(other.instance_),
      discrete_(other.discrete_),
      qdot_(other.qdot_),
      udot_(other.udot_),
      zdot_(other.zdot_),
      cacheValid_(other.cacheValid_),
      validEntries_(other.validEntries_),
      numValidEntries_(other.numValidEntries_),
      stage_(other.stage_) {
  cache_.reserve(other.cache_.size());
  for (const auto& entry : other.cache_) cache_.push_back(entry->clone());
}

State& State::operator=(const State& other) {
  if (this == &other) return *this;
  if (!layout_ || layout_ != other.layout_) {  // another System's layout: a new copy
    State copy(other);
    return *this = std::move(copy);
  }
  // The same layout, so the same sizes and cache entry types: copied in place.
  systemId_ = other.systemId_;
  time_ = other.time_;
  q_ = other.q_;
  u_ = other.u_;
  z_ = other.z_;
  instance_ = other.instance_;
  discrete_ = other.discrete_;
  qdot_ = other.qdot_;
  udot_ = other.udot_;
  zdot_ = other.zdot_;
  for (size_t i = 0; i < cache_.size(); ++i) cache_[i]->assign(*other.cache_[i]);
  cacheValid_ = other.cacheValid_;
  validEntries_ = other.validEntries_;
  numValidEntries_ = other.numValidEntries_;
  stage_ = other.stage_;
  return *this;
}

void State::setTime(double t) {
  time_ = t;
  backUpTo(Stage::Instance);
}

void State::setQ(const Vector& q) {
  requireSize("State::setQ", "q", q.size(), q_.size(), kSizeFromState);
  q_ = q;
  backUpTo(Stage::Time);
}

void State::setU(const Vector& u) {
  requireSize("State::setU", "u", u.size(), u_.size(), kSizeFromState);
  u_ = u;
  backUpTo(Stage::Position);
}

void State::setZ(const Vector& z) {
  requireSize("State::setZ", "z", z.size(), z_.size(), kSizeFromState);
  z_ = z;
  backUpTo(Stage::Velocity);
}

const Vector& State::getQDot() const {
  requireStage(Stage::Velocity, "State::getQDot");
  return qdot_;
}

const Vector& State::getUDot() const {
  requireStage(Stage::Acceleration, "State::getUDot");
  return udot_;
}

const Vector& State::getZDot() const {
  requireStage(Stage::Acceleration, "State::getZDot");
  return zdot_;
}

double State::getInstanceParameter(int i) const {
  requireIndex("State::getInstanceParameter", i, instance_.size());
  return instance_[i];
}

void State::setInstanceParameter(int i, double value) {
  requireIndex("State::setInstanceParameter", i, instance_.size());
  instance_[i] = value;
  backUpTo(Stage::Model);
}

Vector& State::updDiscreteVariable(int i) {
  requireIndex("State::updDiscreteVariable", i, discrete_.size());
  backUpTo(previous(layout_->discrete[i].invalidates));
  return discrete_[i];
}

const DiscreteVariableInfo& State::getDiscreteVariableInfo(int i) const {
  requireIndex("State::getDiscreteVariableInfo", i, discrete_.size());
  return layout_->discrete[i];
}

void State::throwMarkedTooEarly(const CacheEntryInfo& info) const {
  std::ostringstream out;
  out << "State::markCacheEntryValid: cache entry '" << info.name << "' depends on stage "
      << stageName(info.dependsOn) << " but the state is at " << stageName(stage_)
      << "; realize to " << stageName(info.dependsOn) << " before computing it";
  throw std::logic_error(out.str());
}

void State::backUpTo(Stage s) const {
  if (stage_ <= s) return;
  stage_ = s;
  if (!layout_) return;
  const auto& infos = layout_->cache;
  int kept = 0;
  for (int k = 0; k < numValidEntries_; ++k) {
    const int i = validEntries_[k];
    if (infos[i].dependsOn > s)
      cacheValid_[i] = 0;
    else
      validEntries_[kept++] = i;
  }
  numValidEntries_ = kept;
}

void State::throwBadCacheIndex(int i) const {
  requireIndex("State cache access", i, cache_.size());
  throw std::logic_error("State cache access: invalid index");  // not reached
}

void State::throwBadIndex(const char* caller, int i) const {
  requireIndex(caller, i, discrete_.size());
  throw std::logic_error("State: invalid index");  // not reached
}

void State::throwStageError(Stage required, const char* caller) const {
  std::ostringstream out;
  out << caller << " requires the state realized to stage " << stageName(required)
      << "; it is at stage " << stageName(stage_) << "; call system.realize(state, Stage::"
      << stageName(required) << ") first";
  throw std::logic_error(out.str());
}

}  // namespace sinew
