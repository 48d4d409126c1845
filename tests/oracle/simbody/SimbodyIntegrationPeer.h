#pragma once
// Simbody 3.7's RungeKuttaMersonIntegrator driven by a TimeStepper over a
// PeerModel with optional PeerConstraints, from a given (q, u) in Sinew's layout:
// Simbody's own statistics, the final state in Sinew's layout, and (when asked)
// the step ends, the energy and the largest constraint error seen after every
// step. C++17 and free of Simbody types, like SimbodyModelPeer.h; the members
// are defined in SimbodyIntegrationPeerImpl.h, compiled once by
// tests/oracle/simbody/SimbodyIntegrationPeer.cpp (the oracle tests) and once by
// bench/simbody/bench_simbody_integrators.cpp (the benchmarks).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tests/oracle/simbody/SimbodyConstrainedPeer.h"
#include "tests/oracle/simbody/SimbodyModelPeer.h"

namespace sinew::oracle {

struct PeerIntegrationSettings {
  double accuracy = 1e-3;
  double finalTime = 1;
  /// Simbody's default (accuracy / 10) when <= 0.
  double constraintTolerance = -1;
  /// Tell the integrator the final time (its last step ends there, as Sinew's
  /// does); without it the last step passes finalTime and the state there is
  /// interpolated.
  bool useFinalTime = true;
  /// Return after every internal step to record stepEnds, the energy drift and
  /// the constraint errors (the step sequence is the same).
  bool monitorSteps = false;
};

/// Simbody's statistics and what was measured.
struct PeerIntegrationResult {
  long stepsTaken = 0;
  long stepsAttempted = 0;
  long errorTestFailures = 0;        ///< Simbody counts projection failures here too
  long convergenceTestFailures = 0;  ///< failed projections
  long qProjectionFailures = 0, uProjectionFailures = 0;
  long qProjections = 0, uProjections = 0;
  long realizations = 0;  ///< Integrator::getNumRealizations()
  double finalTime = 0;
  double energyInitial = 0, energyFinal = 0;  ///< MultibodySystem::calcEnergy
  Eigen::VectorXd q, u;                       ///< final, Sinew's layout
  // With monitorSteps:
  std::vector<double> stepEnds;               ///< time at the end of every step
  double maxEnergyDrift = 0;                  ///< max |E - E0| / |E0| at step ends
  double maxPositionError = 0;                ///< max |perr_i| at step ends (holonomic)
  double maxVelocityError = 0;                ///< max |verr_i| at step ends
};

class SimbodyIntegrationPeer {
 public:
  /// q0, u0 in Sinew's layout (PeerModel::nq, nu). The initial state is used as
  /// given (Simbody's initialize() projects it if it is off the constraints).
  SimbodyIntegrationPeer(const PeerModel& model, const std::vector<PeerConstraint>& constraints,
                         const Eigen::VectorXd& q0, const Eigen::VectorXd& u0);
  ~SimbodyIntegrationPeer();
  SimbodyIntegrationPeer(const SimbodyIntegrationPeer&) = delete;
  SimbodyIntegrationPeer& operator=(const SimbodyIntegrationPeer&) = delete;

  /// A fresh RungeKuttaMersonIntegrator (settings as given, others Simbody's
  /// defaults) and TimeStepper from the initial state to finalTime.
  PeerIntegrationResult runRungeKuttaMerson(const PeerIntegrationSettings& settings);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::oracle
