#pragma once
// The Simbody peer of bench_integrators.cpp: Simbody 3.7's RungeKuttaMersonIntegrator
// driven by a TimeStepper over the same model, constraints and initial state as
// Sinew's run (tests/oracle/simbody/SimbodyIntegrationPeer.h; its members are
// compiled for sinew_bench by bench/simbody/bench_simbody_integrators.cpp).
#include "tests/oracle/simbody/SimbodyIntegrationPeer.h"

namespace sinew::bench {

using oracle::PeerIntegrationResult;
using oracle::PeerIntegrationSettings;
using oracle::SimbodyIntegrationPeer;

}  // namespace sinew::bench
