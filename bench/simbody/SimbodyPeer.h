#pragma once
// The benchmark peer: Simbody kernels for sinew_bench, made from the same plain model
// description the oracle uses (tests/oracle/simbody/SimbodyModelPeer.h) and the same
// states, given in Sinew's q/u layout. C++17 and free of Simbody types: bench/*.cpp
// calls it under #if SINEW_HAVE_SIMBODY; bench/simbody/bench_simbody.cpp implements it.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "bench/BenchKernel.h"
#include "tests/oracle/simbody/SimbodyModelPeer.h"

namespace sinew::bench {

/// States the kernels cycle through, one entry per state, in Sinew's layout.
struct PeerStates {
  std::vector<Eigen::VectorXd> q, u, udot;
};

/// The Simbody kernel for `measure`: writes the next state into its own
/// SimTK::State (updQ/updU), then calls what the measure names (realize,
/// calcResidualForceIgnoringConstraints, calcM).
std::unique_ptr<Kernel> makeSimbodyKernel(Measure measure, const oracle::PeerModel& model,
                                          const PeerStates& states);

}  // namespace sinew::bench
