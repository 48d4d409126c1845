#pragma once
// State: everything variable about a System (guide 5.7): time, generalized
// coordinates q, speeds u, auxiliary variables z, discrete variables, instance
// parameters, and the realization cache. A State is made by its System, which
// sizes everything once; afterwards nothing in it allocates. Copying a State
// copies its variables and its cache; two States never share anything. Assigning
// a State of the same System copies in place, allocating nothing.
//
// Setters back the stage up (guide 5.7.3): an instance parameter to Model,
// time to Instance, q to Time, u to Position, z to Velocity, a discrete
// variable to the stage before the one it declared it invalidates.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/spatial/Spatial.h"
#include "engine/state/CacheEntry.h"
#include "engine/state/Stage.h"

namespace sinew {

struct DiscreteVariableInfo {
  std::string name;
  Stage invalidates = Stage::Dynamics;  ///< writing it backs the state up to before this
  Vector defaultValue;
};

struct CacheEntryInfo {
  std::string name;
  Stage dependsOn = Stage::Position;  ///< invalid whenever the state is below this stage
  std::shared_ptr<const CacheEntryBase> prototype;
};

/// What a System's subsystems allocate in every State (realized at Topology).
struct StateLayout {
  int nq = 0;
  int nu = 0;
  std::vector<std::string> zNames;
  Vector zDefaults;
  std::vector<std::string> instanceNames;
  std::vector<double> instanceDefaults;
  std::vector<DiscreteVariableInfo> discrete;
  std::vector<CacheEntryInfo> cache;

  int addZ(const std::string& name, double defaultValue);
  int addInstanceParameter(const std::string& name, double defaultValue);
  int addDiscreteVariable(DiscreteVariableInfo info);
  template <class T>
  CacheIndex<T> addCacheEntry(const std::string& name, Stage dependsOn, T prototype) {
    cache.push_back({name, dependsOn, std::make_shared<CacheValue<T>>(std::move(prototype))});
    return CacheIndex<T>{static_cast<int>(cache.size()) - 1};
  }
};

class State {
 public:
  State() = default;
  State(const State& other);
  State& operator=(const State& other);
  State(State&&) noexcept = default;
  State& operator=(State&&) noexcept = default;

  /// Made by System::makeState(); `systemId` ties the State to its System.
  State(std::shared_ptr<const StateLayout> layout, std::uint64_t systemId);

  std::uint64_t systemId() const { return systemId_; }
  Stage getStage() const { return stage_; }

  // Continuous variables ----------------------------------------------------
  double getTime() const { return time_; }
  void setTime(double t);
  const Vector& getQ() const { return q_; }
  const Vector& getU() const { return u_; }
  const Vector& getZ() const { return z_; }
  int nq() const { return static_cast<int>(q_.size()); }
  int nu() const { return static_cast<int>(u_.size()); }
  int nz() const { return static_cast<int>(z_.size()); }
  void setQ(const Vector& q);
  void setU(const Vector& u);
  void setZ(const Vector& z);
  /// Writable access; backs the stage up as the matching setter does.
  Vector& updQ() { backUpTo(Stage::Time); return q_; }
  Vector& updU() { backUpTo(Stage::Position); return u_; }
  Vector& updZ() { backUpTo(Stage::Velocity); return z_; }
  const std::string& getZName(int i) const { return layout_->zNames[i]; }

  // Derivatives (valid from Velocity for qdot, Acceleration for udot, zdot) ---
  const Vector& getQDot() const;
  const Vector& getUDot() const;
  const Vector& getZDot() const;
  /// For the System's realize(): storage it fills in.
  Vector& updQDotCache() const { return qdot_; }
  Vector& updUDotCache() const { return udot_; }
  Vector& updZDotCache() const { return zdot_; }

  // Instance parameters and discrete variables --------------------------------
  int getNumInstanceParameters() const { return static_cast<int>(instance_.size()); }
  double getInstanceParameter(int i) const;
  void setInstanceParameter(int i, double value);
  int getNumDiscreteVariables() const { return static_cast<int>(discrete_.size()); }
  const Vector& getDiscreteVariable(int i) const {
    if (static_cast<size_t>(i) >= discrete_.size()) throwBadIndex("State::getDiscreteVariable", i);
    return discrete_[i];
  }
  Vector& updDiscreteVariable(int i);
  const DiscreteVariableInfo& getDiscreteVariableInfo(int i) const;

  // Cache ----------------------------------------------------------------------
  template <class T>
  T& updCacheEntry(CacheIndex<T> i) const {
    return static_cast<CacheValue<T>&>(*cache_[checkedCacheIndex(i.index)]).value;
  }
  template <class T>
  const T& getCacheEntry(CacheIndex<T> i) const { return updCacheEntry(i); }
  /// A lazily evaluated entry is valid once marked, until the state backs up
  /// below its dependsOn stage.
  bool isCacheEntryValid(int i) const {
    return cacheValid_[checkedCacheIndex(i)] != 0 && stage_ >= layout_->cache[i].dependsOn;
  }
  void markCacheEntryValid(int i) const {
    const CacheEntryInfo& info = layout_->cache[checkedCacheIndex(i)];
    if (stage_ < info.dependsOn) throwMarkedTooEarly(info);
    if (cacheValid_[i]) return;
    cacheValid_[i] = 1;
    validEntries_[numValidEntries_++] = i;
  }
  template <class T>
  bool isCacheEntryValid(CacheIndex<T> i) const { return isCacheEntryValid(i.index); }
  template <class T>
  void markCacheEntryValid(CacheIndex<T> i) const { markCacheEntryValid(i.index); }

  /// Throws std::logic_error "<caller> requires stage S; the state is at T; ..."
  void requireStage(Stage required, const char* caller) const {
    if (stage_ < required) throwStageError(required, caller);
  }
  /// Lowers the stage to at most `s`, invalidating the cache above it.
  void backUpTo(Stage s) const;
  /// For the System's realize(): the state now holds stage `s`.
  void advanceTo(Stage s) const { stage_ = s; }

 private:
  int checkedCacheIndex(int i) const {
    if (static_cast<size_t>(i) >= cache_.size()) throwBadCacheIndex(i);
    return i;
  }
  [[noreturn]] void throwBadCacheIndex(int i) const;
  [[noreturn]] void throwBadIndex(const char* caller, int i) const;
  [[noreturn]] void throwStageError(Stage required, const char* caller) const;
  [[noreturn]] void throwMarkedTooEarly(const CacheEntryInfo& info) const;

  std::shared_ptr<const StateLayout> layout_;
  std::uint64_t systemId_ = 0;
  double time_ = 0;
  Vector q_, u_, z_;
  std::vector<double> instance_;
  std::vector<Vector> discrete_;
  mutable Vector qdot_, udot_, zdot_;
  mutable std::vector<std::unique_ptr<CacheEntryBase>> cache_;
  mutable std::vector<char> cacheValid_;
  /// The entries marked valid, first numValidEntries_ (so backing up visits only them).
  mutable std::vector<int> validEntries_;
  mutable int numValidEntries_ = 0;
  mutable Stage stage_ = Stage::Empty;
};

}  // namespace sinew
