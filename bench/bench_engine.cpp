// Sinew's engine kernels (forward dynamics, inverse dynamics, mass matrix, position
// kinematics) on rodChain(N) for N = 1..200, humanoid() and freeBlock(), each next
// to its Simbody peer (bench/simbody/) when Simbody is installed. Names:
// <Measure>/<model>/<engine>, e.g. ForwardDynamics/chain10/sinew and
// ForwardDynamics/chain10/simbody. Where the processor runs wider kernels than
// the build's flags target (engine/tree/KernelSet.h), `sinew` is those and
// `sinew_baseline` the baseline ones, measured in the same run. Every call
// starts from a new state: the kernel writes the next of four random states
// (fixed seeds) with updQ/updU, which backs the State up below Position, then
// realizes and computes.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bench/BenchKernel.h"
#include "tests/models/TestModels.h"

#if SINEW_HAVE_SIMBODY
#include "bench/simbody/SimbodyPeer.h"
#include "tests/oracle/SimbodyModels.h"
#endif

namespace sinew::bench {
namespace {

using testing::ModelSpec;

constexpr int kNumStates = 4;

/// A model built once, with the states every kernel of it cycles through.
struct Fixture {
  ModelSpec spec;
  std::unique_ptr<System> system;
  std::vector<Vector> q, u, udot;
};

const Fixture& fixture(const std::string& model, KernelSet kernels) {
  static std::map<std::pair<std::string, KernelSet>, std::unique_ptr<Fixture>> fixtures;
  std::unique_ptr<Fixture>& f = fixtures[{model, kernels}];
  if (f) return *f;
  f = std::make_unique<Fixture>();
  if (model == "humanoid")
    f->spec = testing::humanoid();
  else if (model == "block")
    f->spec = testing::freeBlock();
  else
    f->spec = testing::rodChain(std::stoi(model.substr(5)));  // "chain<N>"
  f->system = testing::buildSystem(f->spec, kernels);
  State s = f->system->makeState();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  for (int k = 0; k < kNumStates; ++k) {
    testing::randomizeState(*f->system, s, 100u + k);
    f->q.push_back(s.getQ());
    f->u.push_back(s.getU());
    Vector udot(s.nu());
    for (int i = 0; i < udot.size(); ++i) udot[i] = dist(rng);
    f->udot.push_back(udot);
  }
  return *f;
}

class SinewKernel : public Kernel {
 public:
  explicit SinewKernel(const Fixture& f)
      : f_(f), system_(*f.system), tree_(f.system->getTree()), state_(system_.makeState()) {
    state_.updQ() = f.q[0];
    state_.updU() = f.u[0];
    system_.realize(state_, Stage::Acceleration);
  }

 protected:
  int next() {
    next_ = (next_ + 1) % kNumStates;
    return next_;
  }
  const Fixture& f_;
  const System& system_;
  const MultibodyTree& tree_;
  State state_;
  int next_ = 0;
};

class ForwardDynamics final : public SinewKernel {
 public:
  using SinewKernel::SinewKernel;
  void runOnce() override {
    const int i = next();
    state_.updQ() = f_.q[i];
    state_.updU() = f_.u[i];
    system_.realize(state_, Stage::Acceleration);
    benchmark::DoNotOptimize(state_.getUDot().data());
  }
};

class InverseDynamics final : public SinewKernel {
 public:
  explicit InverseDynamics(const Fixture& f) : SinewKernel(f), residual_(tree_.nu()) {}
  void runOnce() override {
    const int i = next();
    state_.updQ() = f_.q[i];
    state_.updU() = f_.u[i];
    system_.realize(state_, Stage::Dynamics);
    const AppliedForcesCache& applied = system_.getAppliedForces(state_);
    tree_.calcResidualForce(state_, f_.udot[i], applied.mobilityForces, applied.bodyForces_G,
                            residual_);
    benchmark::DoNotOptimize(residual_.data());
  }

 private:
  Vector residual_;
};

class MassMatrix final : public SinewKernel {
 public:
  explicit MassMatrix(const Fixture& f) : SinewKernel(f), M_(tree_.nu(), tree_.nu()) {}
  void runOnce() override {
    state_.updQ() = f_.q[next()];
    system_.realize(state_, Stage::Position);
    tree_.calcM(state_, M_);
    benchmark::DoNotOptimize(M_.data());
  }

 private:
  Matrix M_;
};

class PositionKinematics final : public SinewKernel {
 public:
  using SinewKernel::SinewKernel;
  void runOnce() override {
    state_.updQ() = f_.q[next()];
    system_.realize(state_, Stage::Position);
    benchmark::ClobberMemory();
  }
};

std::unique_ptr<Kernel> makeSinewKernel(Measure measure, const Fixture& f) {
  switch (measure) {
    case Measure::ForwardDynamics: return std::make_unique<ForwardDynamics>(f);
    case Measure::InverseDynamics: return std::make_unique<InverseDynamics>(f);
    case Measure::MassMatrix: return std::make_unique<MassMatrix>(f);
    case Measure::PositionKinematics: return std::make_unique<PositionKinematics>(f);
  }
  return nullptr;
}

#if SINEW_HAVE_SIMBODY
std::unique_ptr<Kernel> makePeerKernel(Measure measure, const Fixture& f) {
  PeerStates states;
  states.q.assign(f.q.begin(), f.q.end());
  states.u.assign(f.u.begin(), f.u.end());
  states.udot.assign(f.udot.begin(), f.udot.end());
  return makeSimbodyKernel(measure, testing::toPeerModel(f.spec, *f.system), states);
}
#endif

}  // namespace

void registerEngineKernels() {
  const std::vector<std::string> models = {"chain1",  "chain2",   "chain5",   "chain10",
                                           "chain20", "chain50",  "chain100", "chain200",
                                           "humanoid", "block"};
  KernelRegistry& registry = kernelRegistry();
  for (const Measure measure : kAllMeasures) {
    for (const std::string& model : models) {
      const std::string prefix = std::string(measureName(measure)) + "/" + model + "/";
      const KernelSet best = bestKernelSet();
      registry.add(prefix + "sinew",
                   [=] { return makeSinewKernel(measure, fixture(model, best)); });
      if (best != KernelSet::Baseline)  // the same kernels compiled for the build's flags only
        registry.add(prefix + "sinew_baseline", [=] {
          return makeSinewKernel(measure, fixture(model, KernelSet::Baseline));
        });
#if SINEW_HAVE_SIMBODY
      registry.add(prefix + "simbody",
                   [=] { return makePeerKernel(measure, fixture(model, best)); });
#endif
    }
  }
}

}  // namespace sinew::bench
