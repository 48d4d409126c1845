// Simbody kernels of sinew_bench (see SimbodyPeer.h): Simbody 3.7 as Debian ships it
// (its debug checks on), the same model and states as Sinew's kernels, and the
// same steps: write the next (q, u) with updQ/updU, then realize and compute.
#include <benchmark/benchmark.h>

#include <memory>
#include <utility>
#include <vector>

#include "bench/simbody/SimbodyPeer.h"
#include "tests/oracle/simbody/SimbodyModelPeerImpl.h"

namespace sinew::bench {
namespace {

class SimbodyKernel : public Kernel {
 public:
  SimbodyKernel(const oracle::PeerModel& model, const PeerStates& states)
      : impl_(std::make_unique<oracle::SimbodyModel::Impl>(model)) {
    SimTK::State scratch = impl_->state;
    for (std::size_t i = 0; i < states.q.size(); ++i) {
      impl_->writeState(states.q[i], states.u[i], scratch);
      q_.push_back(scratch.getQ());
      u_.push_back(scratch.getU());
      udot_.push_back(impl_->toSimbodyU(states.udot[i]));
    }
    impl_->system.realize(impl_->state, SimTK::Stage::Acceleration);
  }

 protected:
  /// Index of the next state.
  std::size_t next() {
    next_ = (next_ + 1) % q_.size();
    return next_;
  }
  const SimTK::MultibodySystem& system() const { return impl_->system; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return impl_->matter; }
  SimTK::State& state() { return impl_->state; }

  std::unique_ptr<oracle::SimbodyModel::Impl> impl_;
  std::vector<SimTK::Vector> q_, u_, udot_;
  std::size_t next_ = 0;
};

class ForwardDynamics final : public SimbodyKernel {
 public:
  using SimbodyKernel::SimbodyKernel;
  void runOnce() override {
    const std::size_t i = next();
    state().updQ() = q_[i];
    state().updU() = u_[i];
    system().realize(state(), SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(&state().getUDot()[0]);
  }
};

class InverseDynamics final : public SimbodyKernel {
 public:
  using SimbodyKernel::SimbodyKernel;
  void runOnce() override {
    const std::size_t i = next();
    state().updQ() = q_[i];
    state().updU() = u_[i];
    system().realize(state(), SimTK::Stage::Dynamics);
    matter().calcResidualForceIgnoringConstraints(
        state(), system().getMobilityForces(state(), SimTK::Stage::Dynamics),
        system().getRigidBodyForces(state(), SimTK::Stage::Dynamics), udot_[i], residual_);
    benchmark::DoNotOptimize(&residual_[0]);
  }

 private:
  SimTK::Vector residual_;
};

class MassMatrix final : public SimbodyKernel {
 public:
  using SimbodyKernel::SimbodyKernel;
  void runOnce() override {
    const std::size_t i = next();
    state().updQ() = q_[i];
    system().realize(state(), SimTK::Stage::Position);
    matter().calcM(state(), M_);
    benchmark::DoNotOptimize(&M_(0, 0));
  }

 private:
  SimTK::Matrix M_;
};

class PositionKinematics final : public SimbodyKernel {
 public:
  using SimbodyKernel::SimbodyKernel;
  void runOnce() override {
    const std::size_t i = next();
    state().updQ() = q_[i];
    system().realize(state(), SimTK::Stage::Position);
    benchmark::ClobberMemory();
  }
};

}  // namespace

std::unique_ptr<Kernel> makeSimbodyKernel(Measure measure, const oracle::PeerModel& model,
                                          const PeerStates& states) {
  switch (measure) {
    case Measure::ForwardDynamics: return std::make_unique<ForwardDynamics>(model, states);
    case Measure::InverseDynamics: return std::make_unique<InverseDynamics>(model, states);
    case Measure::MassMatrix: return std::make_unique<MassMatrix>(model, states);
    case Measure::PositionKinematics: return std::make_unique<PositionKinematics>(model, states);
  }
  return nullptr;
}

}  // namespace sinew::bench
