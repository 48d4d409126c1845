// Simbody side of the Integrate benchmarks (IntegratorPeer.h): the model from the plain
// PeerModel (tests/oracle/simbody/SimbodyModelPeerImpl.h), Simbody's RK-Merson and
// TimeStepper, Simbody's own counts.
#include <Simbody.h>

#include "bench/simbody/IntegratorPeer.h"
#include "tests/oracle/simbody/SimbodyModelPeerImpl.h"

namespace sinew::bench {

struct SimbodyIntegrationPeer::Impl {
  explicit Impl(const oracle::PeerModel& model) : model(model) {}
  oracle::SimbodyModel::Impl model;
  SimTK::State initial;
};

SimbodyIntegrationPeer::SimbodyIntegrationPeer(const oracle::PeerModel& model,
                                               const Eigen::VectorXd& q0,
                                               const Eigen::VectorXd& u0)
    : impl_(std::make_unique<Impl>(model)) {
  impl_->initial = impl_->model.state;
  impl_->model.writeState(q0, u0, impl_->initial);
}

SimbodyIntegrationPeer::~SimbodyIntegrationPeer() = default;

PeerIntegrationResult SimbodyIntegrationPeer::runRungeKuttaMerson(double accuracy,
                                                                  double finalTime,
                                                                  bool useFinalTime) {
  const SimTK::MultibodySystem& system = impl_->model.system;
  PeerIntegrationResult r;
  SimTK::State s = impl_->initial;
  system.realize(s, SimTK::Stage::Dynamics);
  r.energyInitial = system.calcEnergy(s);

  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  if (useFinalTime) integ.setFinalTime(finalTime);
  SimTK::TimeStepper stepper(system, integ);
  stepper.initialize(s);
  stepper.stepTo(finalTime);

  const SimTK::State& f = integ.getState();
  system.realize(f, SimTK::Stage::Dynamics);
  r.energyFinal = system.calcEnergy(f);
  r.finalTime = f.getTime();
  r.stepsTaken = integ.getNumStepsTaken();
  r.stepsAttempted = integ.getNumStepsAttempted();
  r.errorTestFailures = integ.getNumErrorTestFailures();
  r.realizations = integ.getNumRealizations();
  return r;
}

}  // namespace sinew::bench
