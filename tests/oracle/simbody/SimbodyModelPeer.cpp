// SimbodyModel's members (SimbodyModelPeer.h) over SimbodyModel::Impl.
#include "tests/oracle/simbody/SimbodyModelPeerImpl.h"

namespace sinew::oracle {

SimbodyModel::SimbodyModel(const PeerModel& model) : impl_(std::make_unique<Impl>(model)) {}
SimbodyModel::~SimbodyModel() = default;

int SimbodyModel::simbodyNq() const { return impl_->state.getNQ(); }
int SimbodyModel::simbodyNu() const { return impl_->state.getNU(); }

void SimbodyModel::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  impl_->writeState(q, u, impl_->state);
}

Eigen::VectorXd SimbodyModel::calcUDot() const {
  impl_->system.realize(impl_->state, SimTK::Stage::Acceleration);
  return impl_->toSinewU(impl_->state.getUDot());
}

Eigen::VectorXd SimbodyModel::calcResidualForce(const Eigen::VectorXd& udot) const {
  Impl& m = *impl_;
  m.system.realize(m.state, SimTK::Stage::Dynamics);
  SimTK::Vector residual;
  m.matter.calcResidualForceIgnoringConstraints(
      m.state, m.system.getMobilityForces(m.state, SimTK::Stage::Dynamics),
      m.system.getRigidBodyForces(m.state, SimTK::Stage::Dynamics), m.toSimbodyU(udot), residual);
  return m.toSinewU(residual);
}

Eigen::MatrixXd SimbodyModel::calcM() const {
  Impl& m = *impl_;
  m.system.realize(m.state, SimTK::Stage::Position);
  SimTK::Matrix M;
  m.matter.calcM(m.state, M);
  Eigen::MatrixXd r(m.sinewNu, m.sinewNu);
  for (int i = 0; i < m.sinewNu; ++i)
    for (int j = 0; j < m.sinewNu; ++j) r(i, j) = M(m.simbodyUOfSinewU[i], m.simbodyUOfSinewU[j]);
  return r;
}

PeerFrame SimbodyModel::getBodyTransform(int b) const {
  Impl& m = *impl_;
  m.system.realize(m.state, SimTK::Stage::Position);
  const SimTK::Transform& X = m.matter.getMobilizedBody(m.bodies.at(b - 1).index).getBodyTransform(m.state);
  PeerFrame r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.R(i, j) = X.R().asMat33()(i, j);
  r.p = detail::toEigen(X.p());
  return r;
}

Eigen::Matrix<double, 6, 1> SimbodyModel::getBodyVelocity(int b) const {
  Impl& m = *impl_;
  m.system.realize(m.state, SimTK::Stage::Velocity);
  const SimTK::SpatialVec& V =
      m.matter.getMobilizedBody(m.bodies.at(b - 1).index).getBodyVelocity(m.state);
  Eigen::Matrix<double, 6, 1> r;
  r << detail::toEigen(V[0]), detail::toEigen(V[1]);
  return r;
}

Eigen::Matrix<double, 6, 1> SimbodyModel::getBodyAcceleration(int b) const {
  Impl& m = *impl_;
  m.system.realize(m.state, SimTK::Stage::Acceleration);
  const SimTK::SpatialVec& A =
      m.matter.getMobilizedBody(m.bodies.at(b - 1).index).getBodyAcceleration(m.state);
  Eigen::Matrix<double, 6, 1> r;
  r << detail::toEigen(A[0]), detail::toEigen(A[1]);
  return r;
}

}  // namespace sinew::oracle
