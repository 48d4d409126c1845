#pragma once
// What sinew_bench times: a Kernel is one operation from a new state (the state is
// rewritten first, so every cached stage is invalidated), registered under
// <Measure>/<model>/<engine>. The same kernel runs under Google Benchmark (timing)
// and in the fixed-count mode of bench_main.cpp (instruction counts with callgrind).
// C++17 and free of engine/ and Simbody headers: both sides of the bench include it.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sinew::bench {

enum class Measure {
  ForwardDynamics,     ///< new (q, u) -> udot (realize Acceleration)
  InverseDynamics,     ///< new (q, u, udot) -> residual (realize Dynamics, RNEA)
  MassMatrix,          ///< new q -> M (realize Position, M into preallocated storage)
  PositionKinematics,  ///< new q -> realize Position
};

inline const char* measureName(Measure m) {
  switch (m) {
    case Measure::ForwardDynamics: return "ForwardDynamics";
    case Measure::InverseDynamics: return "InverseDynamics";
    case Measure::MassMatrix: return "MassMatrix";
    case Measure::PositionKinematics: return "PositionKinematics";
  }
  return "?";
}

inline constexpr Measure kAllMeasures[] = {Measure::ForwardDynamics, Measure::InverseDynamics,
                                           Measure::MassMatrix, Measure::PositionKinematics};

class Kernel {
 public:
  virtual ~Kernel() = default;
  /// One timed operation: write the next precomputed state, then compute.
  virtual void runOnce() = 0;
};

using KernelFactory = std::function<std::unique_ptr<Kernel>()>;

/// Name -> factory, in registration order of the names' first appearance.
struct KernelRegistry {
  std::map<std::string, KernelFactory> factories;
  std::vector<std::string> order;
  void add(const std::string& name, KernelFactory make) {
    if (factories.emplace(name, std::move(make)).second) order.push_back(name);
  }
};

inline KernelRegistry& kernelRegistry() {
  static KernelRegistry registry;
  return registry;
}

/// Defined in bench_engine.cpp: adds every <Measure>/<model>/<engine> kernel.
void registerEngineKernels();

}  // namespace sinew::bench
