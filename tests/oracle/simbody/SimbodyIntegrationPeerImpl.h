#pragma once
// SimbodyIntegrationPeer's members (SimbodyIntegrationPeer.h), defined here, not
// inline: include it from exactly one C++17 translation unit per executable.
#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/oracle/simbody/SimbodyConstraintsImpl.h"
#include "tests/oracle/simbody/SimbodyIntegrationPeer.h"
#include "tests/oracle/simbody/SimbodyModelPeerImpl.h"

namespace sinew::oracle {

struct SimbodyIntegrationPeer::Impl {
  Impl(const PeerModel& model, const std::vector<PeerConstraint>& constraints) : model(model) {
    addPeerConstraints(this->model, constraints);
    for (const PeerBody& b : model.bodies)
      if (detail::hasOrientationQ(b.kind) &&
          detail::sinewUsesQuaternion(b.kind) == model.useEulerAngles)
        throw std::invalid_argument("SimbodyIntegrationPeer: body '" + b.name +
                                    "' has an orientation parameterized differently in "
                                    "Simbody; the final q could not be compared");
  }
  SimbodyModel::Impl model;
  SimTK::State initial;

  /// Sinew's q from Simbody's (same parameterization for every body).
  Eigen::VectorXd toSinewQ(const SimTK::Vector& qs) const {
    Eigen::VectorXd q(model.sinewNq);
    for (const SimbodyModel::Impl::BodyMap& m : model.bodies)
      for (int k = 0; k < m.sinewNq; ++k) q[m.sinewQ + k] = qs[m.simbodyQ + k];
    return q;
  }
  /// max |perr_i| over the holonomic equations (not the quaternion norms) and
  /// max |verr_i|; s realized to Velocity.
  void constraintErrors(const SimTK::State& s, double& position, double& velocity) const {
    const SimTK::Vector& qErr = s.getQErr();
    const int holonomic = qErr.size() - model.matter.getNumQuaternionsInUse(s);
    position = 0;
    for (int i = 0; i < holonomic; ++i) position = std::max(position, std::abs(qErr[i]));
    velocity = 0;
    const SimTK::Vector& uErr = s.getUErr();
    for (int i = 0; i < uErr.size(); ++i) velocity = std::max(velocity, std::abs(uErr[i]));
  }
};

SimbodyIntegrationPeer::SimbodyIntegrationPeer(const PeerModel& model,
                                                      const std::vector<PeerConstraint>& constraints,
                                                      const Eigen::VectorXd& q0,
                                                      const Eigen::VectorXd& u0)
    : impl_(std::make_unique<Impl>(model, constraints)) {
  impl_->initial = impl_->model.state;
  impl_->model.writeState(q0, u0, impl_->initial);
}

SimbodyIntegrationPeer::~SimbodyIntegrationPeer() = default;

PeerIntegrationResult SimbodyIntegrationPeer::runRungeKuttaMerson(
    const PeerIntegrationSettings& settings) {
  const SimTK::MultibodySystem& system = impl_->model.system;
  PeerIntegrationResult r;
  SimTK::State s = impl_->initial;
  system.realize(s, SimTK::Stage::Dynamics);
  r.energyInitial = system.calcEnergy(s);

  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(settings.accuracy);
  if (settings.constraintTolerance > 0) integ.setConstraintTolerance(settings.constraintTolerance);
  if (settings.useFinalTime) integ.setFinalTime(settings.finalTime);
  integ.setReturnEveryInternalStep(settings.monitorSteps);
  SimTK::TimeStepper stepper(system, integ);
  stepper.initialize(s);
  if (!settings.monitorSteps) {
    stepper.stepTo(settings.finalTime);
  } else {
    // The TimeStepper would keep stepping to its report time; the integrator
    // itself returns after every internal step.
    while (integ.getTime() < settings.finalTime) {
      integ.stepTo(settings.finalTime);
      const SimTK::State& x = integ.getState();
      if (x.getTime() == s.getTime()) continue;  // the start of the interval, returned first
      system.realize(x, SimTK::Stage::Dynamics);
      r.stepEnds.push_back(x.getTime());
      r.maxEnergyDrift = std::max(r.maxEnergyDrift, std::abs(system.calcEnergy(x) - r.energyInitial) /
                                                        std::abs(r.energyInitial));
      double position = 0, velocity = 0;
      impl_->constraintErrors(x, position, velocity);
      r.maxPositionError = std::max(r.maxPositionError, position);
      r.maxVelocityError = std::max(r.maxVelocityError, velocity);
    }
  }

  const SimTK::State& f = integ.getState();
  system.realize(f, SimTK::Stage::Dynamics);
  r.energyFinal = system.calcEnergy(f);
  r.finalTime = f.getTime();
  r.q = impl_->toSinewQ(f.getQ());
  r.u = impl_->model.toSinewU(f.getU());
  r.stepsTaken = integ.getNumStepsTaken();
  r.stepsAttempted = integ.getNumStepsAttempted();
  r.errorTestFailures = integ.getNumErrorTestFailures();
  r.convergenceTestFailures = integ.getNumConvergenceTestFailures();
  r.qProjectionFailures = integ.getNumQProjectionFailures();
  r.uProjectionFailures = integ.getNumUProjectionFailures();
  r.qProjections = integ.getNumQProjections();
  r.uProjections = integ.getNumUProjections();
  r.realizations = integ.getNumRealizations();
  return r;
}

}  // namespace sinew::oracle
