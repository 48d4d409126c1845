// SimbodyConstrainedModel (SimbodyConstrainedPeer.h): the SimbodyModel of the
// PeerModel with its Simbody constraints added afterwards (SimbodyConstraintsImpl.h).
#include "tests/oracle/simbody/SimbodyConstrainedPeer.h"

#include "tests/oracle/simbody/SimbodyConstraintsImpl.h"

namespace sinew::oracle {

SimbodyConstrainedModel::SimbodyConstrainedModel(const PeerModel& model,
                                                 const std::vector<PeerConstraint>& constraints)
    : model_(std::make_unique<SimbodyModel>(model)) {
  addPeerConstraints(model_->impl(), constraints);
}

SimbodyConstrainedModel::~SimbodyConstrainedModel() = default;

Eigen::VectorXd SimbodyConstrainedModel::calcUDot(double t, const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& u) {
  SimbodyModel::Impl& m = model_->impl();
  m.writeState(q, u, m.state);
  m.state.setTime(t);
  m.system.realize(m.state, SimTK::Stage::Acceleration);
  return m.toSinewU(m.state.getUDot());
}

}  // namespace sinew::oracle
