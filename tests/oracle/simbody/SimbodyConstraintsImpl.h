#pragma once
// Simbody constraints from plain PeerConstraints (SimbodyConstrainedPeer.h), added
// to a SimbodyModel::Impl. Includes Simbody: only for the C++17 Simbody-side
// translation units (tests/oracle/simbody/, bench/simbody/). Everything is inline.
// After adding, the caller realizes the topology again (addPeerConstraints does).
#include <array>
#include <memory>
#include <vector>

#include "tests/oracle/simbody/SimbodyConstrainedPeer.h"
#include "tests/oracle/simbody/SimbodyModelPeerImpl.h"

namespace sinew::oracle {
namespace detail {

// f(x_1..x_k, q_d) = q_d - g(x_1..x_k): Simbody's CoordinateCoupler wants f = 0.
class CouplerFunction final : public SimTK::Function {
 public:
  explicit CouplerFunction(std::shared_ptr<const PeerFunction> g) : g_(std::move(g)) {}
  using SimTK::Function::calcDerivative;
  SimTK::Real calcValue(const SimTK::Vector& x) const override {
    const int k = g_->argumentSize();
    return x[k] - g_->value(gather(x).data());
  }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& components,
                             const SimTK::Vector& x) const override {
    const int k = g_->argumentSize();
    for (int c : components)
      if (c == k) return components.size() == 1 ? 1.0 : 0.0;
    const std::vector<int> c(components.begin(), components.end());
    return -g_->derivative(c.data(), static_cast<int>(c.size()), gather(x).data());
  }
  int getArgumentSize() const override { return g_->argumentSize() + 1; }
  int getMaxDerivativeOrder() const override { return g_->maxDerivativeOrder(); }
  SimTK::Function* clone() const override { return new CouplerFunction(g_); }

 private:
  std::array<double, 6> gather(const SimTK::Vector& x) const {
    std::array<double, 6> args{};
    for (int i = 0; i < g_->argumentSize(); ++i) args[i] = x[i];
    return args;
  }
  std::shared_ptr<const PeerFunction> g_;
};

inline SimTK::UnitVec3 toUnitVec3(const Eigen::Vector3d& v) { return SimTK::UnitVec3(detail::toSimTK(v)); }

}  // namespace detail

/// Adds the constraints to m's matter subsystem, realizes Topology and Model again
/// and refreshes m.state (the mobilized bodies and their q/u maps are unchanged).
inline void addPeerConstraints(SimbodyModel::Impl& m, const std::vector<PeerConstraint>& constraints) {
  using namespace SimTK;
  using detail::CouplerFunction;
  using detail::toUnitVec3;
  auto body = [&](int b) -> MobilizedBody& {
    return b == 0 ? m.matter.updGround() : m.matter.updMobilizedBody(m.bodies.at(b - 1).index);
  };
  for (const PeerConstraint& c : constraints) {
    const Vec3 p1 = detail::toSimTK(c.point1), p2 = detail::toSimTK(c.point2);
    switch (c.kind) {
      case PeerConstraintKind::Ball:
        Constraint::Ball(body(c.body1), p1, body(c.body2), p2);
        break;
      case PeerConstraintKind::Weld:
        Constraint::Weld(body(c.body1), detail::toSimTK(c.frame1), body(c.body2),
                         detail::toSimTK(c.frame2));
        break;
      case PeerConstraintKind::PointInPlane:
        Constraint::PointInPlane(body(c.body1), toUnitVec3(c.direction), c.value, body(c.body2), p2);
        break;
      case PeerConstraintKind::PointOnLine:
        Constraint::PointOnLine(body(c.body1), toUnitVec3(c.direction), p1, body(c.body2), p2);
        break;
      case PeerConstraintKind::Rod:
        Constraint::Rod(body(c.body1), p1, body(c.body2), p2, c.value);
        break;
      case PeerConstraintKind::NoSlip1D:
        Constraint::NoSlip1D(body(c.body1), p1, toUnitVec3(c.direction), body(c.body2), body(c.body3));
        break;
      case PeerConstraintKind::ConstantSpeed:
        Constraint::ConstantSpeed(body(c.body1), MobilizerUIndex(c.which), c.value);
        break;
      case PeerConstraintKind::CoordinateCoupler: {
        Array_<MobilizedBodyIndex> bodies;
        Array_<MobilizerQIndex> qs;
        for (std::size_t i = 0; i < c.coordinateBodies.size(); ++i) {
          bodies.push_back(body(c.coordinateBodies[i]).getMobilizedBodyIndex());
          qs.push_back(MobilizerQIndex(c.coordinateQs[i]));
        }
        Constraint::CoordinateCoupler(m.matter, new CouplerFunction(c.function), bodies, qs);
        break;
      }
      case PeerConstraintKind::PrescribedMotion:
        Constraint::PrescribedMotion(m.matter, new detail::PeerFunctionAdapter(c.function),
                                     body(c.body1).getMobilizedBodyIndex(),
                                     MobilizerQIndex(c.which));
        break;
    }
  }
  m.system.realizeTopology();
  m.state = m.system.getDefaultState();
  m.matter.setUseEulerAngles(m.state, m.useEulerAngles);
  m.system.realizeModel(m.state);
}

}  // namespace sinew::oracle
