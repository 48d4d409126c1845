#pragma once
// The Simbody peer of bench_integrators.cpp: Simbody 3.7's RungeKuttaMersonIntegrator
// driven by a TimeStepper over the same model and initial state as Sinew's run. C++17
// and free of Simbody types (bench/simbody/CMakeLists.txt); implemented in
// bench/simbody/bench_simbody_integrators.cpp.
#include <memory>

#include <Eigen/Core>

#include "tests/oracle/simbody/SimbodyModelPeer.h"

namespace sinew::bench {

/// Simbody's own statistics and the energies at both ends of a run.
struct PeerIntegrationResult {
  long stepsTaken = 0;
  long stepsAttempted = 0;
  long errorTestFailures = 0;
  long realizations = 0;  ///< Integrator::getNumRealizations()
  double finalTime = 0;
  double energyInitial = 0, energyFinal = 0;  ///< MultibodySystem::calcEnergy
};

class SimbodyIntegrationPeer {
 public:
  /// q0, u0 in Sinew's layout (PeerModel::nq, nu).
  SimbodyIntegrationPeer(const oracle::PeerModel& model, const Eigen::VectorXd& q0,
                         const Eigen::VectorXd& u0);
  ~SimbodyIntegrationPeer();
  SimbodyIntegrationPeer(const SimbodyIntegrationPeer&) = delete;
  SimbodyIntegrationPeer& operator=(const SimbodyIntegrationPeer&) = delete;

  /// A fresh RungeKuttaMersonIntegrator at `accuracy` (other settings default) and a
  /// TimeStepper from the initial state to finalTime. With useFinalTime the integrator
  /// is told the final time (its last step ends there, as Sinew's does); without, its
  /// last step passes finalTime and the state there is interpolated.
  PeerIntegrationResult runRungeKuttaMerson(double accuracy, double finalTime,
                                            bool useFinalTime = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::bench
