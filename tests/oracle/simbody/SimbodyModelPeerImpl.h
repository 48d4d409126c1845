#pragma once
// SimbodyModel::Impl: the Simbody system built from a PeerModel and the q/u maps
// (see SimbodyModelPeer.h). Includes Simbody, so only for C++17 translation units
// compiled without NDEBUG: tests/oracle/simbody/SimbodyModelPeer.cpp (which defines
// SimbodyModel's members on top of it) and bench/simbody/ (which times Simbody's
// own calls on Impl's system and state). Everything here is inline.
#include <Simbody.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/oracle/simbody/SimbodyModelPeer.h"

namespace sinew::oracle {
namespace detail {

inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

inline SimTK::Mat33 toSimTK(const Eigen::Matrix3d& m) {
  SimTK::Mat33 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}

/// The frames are orthonormal to working precision on Sinew's side: taken as they are.
inline SimTK::Transform toSimTK(const PeerFrame& X) {
  return SimTK::Transform(SimTK::Rotation(toSimTK(X.R), true), toSimTK(X.p));
}

/// Simbody wants the inertia about the body origin Bo: shift the central one by
/// p_BcBo = -p_BBc with Simbody's own parallel-axis code.
inline SimTK::MassProperties toSimTKMassProperties(const PeerBody& b) {
  const Eigen::Matrix3d& I = b.I_Bc_B;
  const SimTK::Inertia central(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                               SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)));
  const SimTK::Vec3 com = toSimTK(b.p_BBc);
  return SimTK::MassProperties(b.mass, com, central.shiftFromMassCenter(-com, b.mass));
}

/// A SimTK::Function that evaluates a PeerFunction (a sinew::Function underneath).
class PeerFunctionAdapter final : public SimTK::Function {
 public:
  explicit PeerFunctionAdapter(std::shared_ptr<const PeerFunction> f) : f_(std::move(f)) {}
  using SimTK::Function::calcDerivative;

  SimTK::Real calcValue(const SimTK::Vector& x) const override {
    const std::array<double, 6> args = gather(x);
    return f_->value(args.data());
  }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& components,
                             const SimTK::Vector& x) const override {
    const std::array<double, 6> args = gather(x);
    const std::vector<int> c(components.begin(), components.end());
    return f_->derivative(c.data(), static_cast<int>(c.size()), args.data());
  }
  int getArgumentSize() const override { return f_->argumentSize(); }
  int getMaxDerivativeOrder() const override { return f_->maxDerivativeOrder(); }
  SimTK::Function* clone() const override { return new PeerFunctionAdapter(f_); }

 private:
  std::array<double, 6> gather(const SimTK::Vector& x) const {
    if (x.size() != f_->argumentSize() || x.size() > 6)
      throw std::invalid_argument("PeerFunctionAdapter: got " + std::to_string(x.size()) +
                                  " arguments, expected " + std::to_string(f_->argumentSize()));
    std::array<double, 6> args{};
    for (int i = 0; i < x.size(); ++i) args[i] = x[i];
    return args;
  }
  std::shared_ptr<const PeerFunction> f_;
};

inline bool hasOrientationQ(PeerKind k) {
  return k == PeerKind::Ball || k == PeerKind::BallEuler || k == PeerKind::Free ||
         k == PeerKind::FreeEuler || k == PeerKind::Ellipsoid;
}
/// Sinew's orientation q of that family: a quaternion (4) or XYZ angles (3).
inline bool sinewUsesQuaternion(PeerKind k) { return k == PeerKind::Ball || k == PeerKind::Free; }
inline bool hasTranslationQ(PeerKind k) { return k == PeerKind::Free || k == PeerKind::FreeEuler; }

}  // namespace detail

struct SimbodyModel::Impl {
  struct BodyMap {
    PeerKind kind;
    SimTK::MobilizedBodyIndex index;
    int sinewQ, sinewNq, sinewU, nu;  // Sinew's slots
    int simbodyQ, simbodyNq, simbodyU;
  };

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::State state;
  std::vector<BodyMap> bodies;
  std::vector<int> simbodyUOfSinewU;  // permutation: Sinew u index -> Simbody u index
  int sinewNq = 0, sinewNu = 0;
  bool useEulerAngles = false;

  explicit Impl(const PeerModel& model);
  SimTK::MobilizedBodyIndex addBody(const PeerBody& b);
  /// Simbody q and u for Sinew's (q, u), written into `s`.
  void writeState(const Eigen::VectorXd& q, const Eigen::VectorXd& u, SimTK::State& s) const;
  SimTK::Vector toSimbodyU(const Eigen::VectorXd& v) const;
  Eigen::VectorXd toSinewU(const SimTK::Vector& v) const;
};

inline SimbodyModel::Impl::Impl(const PeerModel& model)
    : sinewNq(model.nq), sinewNu(model.nu), useEulerAngles(model.useEulerAngles) {
  for (const PeerBody& b : model.bodies) {
    if (b.parent < 0 || b.parent > static_cast<int>(bodies.size()))
      throw std::invalid_argument("SimbodyModel: body '" + b.name + "' has parent " +
                                  std::to_string(b.parent) + "; expected 0 to " +
                                  std::to_string(bodies.size()) + " (parents come first)");
    bodies.push_back({b.kind, addBody(b), b.qStart, b.nq, b.uStart, b.nu, 0, 0, 0});
  }
  if (model.gravity.norm() > 0) SimTK::Force::Gravity(forces, matter, detail::toSimTK(model.gravity));

  system.realizeTopology();
  state = system.getDefaultState();
  matter.setUseEulerAngles(state, useEulerAngles);
  system.realizeModel(state);

  simbodyUOfSinewU.assign(sinewNu, -1);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyMap& m = bodies[i];
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(m.index);
    m.simbodyQ = mobod.getFirstQIndex(state);
    m.simbodyNq = mobod.getNumQ(state);
    m.simbodyU = mobod.getFirstUIndex(state);
    if (mobod.getNumU(state) != m.nu)
      throw std::logic_error("SimbodyModel: body '" + model.bodies[i].name + "' has " +
                             std::to_string(mobod.getNumU(state)) + " u in Simbody, " +
                             std::to_string(m.nu) + " in Sinew");
    for (int k = 0; k < m.nu; ++k) simbodyUOfSinewU.at(m.sinewU + k) = m.simbodyU + k;
  }
  if (state.getNU() != sinewNu || std::count(simbodyUOfSinewU.begin(), simbodyUOfSinewU.end(), -1))
    throw std::logic_error("SimbodyModel: u layouts do not cover each other");
}

inline SimTK::MobilizedBodyIndex SimbodyModel::Impl::addBody(const PeerBody& b) {
  using namespace SimTK;
  MobilizedBody& parent =
      b.parent == 0 ? matter.updGround()
                    : matter.updMobilizedBody(bodies[b.parent - 1].index);
  const Body::Rigid body(detail::toSimTKMassProperties(b));
  const Transform X_PF = detail::toSimTK(b.X_PF), X_BM = detail::toSimTK(b.X_BM);
  switch (b.kind) {
    case PeerKind::Weld: return MobilizedBody::Weld(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Pin: return MobilizedBody::Pin(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Slider: return MobilizedBody::Slider(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Screw:
      return MobilizedBody::Screw(parent, X_PF, body, X_BM, b.pitch).getMobilizedBodyIndex();
    case PeerKind::Universal:
      return MobilizedBody::Universal(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Planar: return MobilizedBody::Planar(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Translation:
      return MobilizedBody::Translation(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Gimbal: return MobilizedBody::Gimbal(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Ball:
    case PeerKind::BallEuler:
      return MobilizedBody::Ball(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Free:
    case PeerKind::FreeEuler:
      return MobilizedBody::Free(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
    case PeerKind::Ellipsoid:
      return MobilizedBody::Ellipsoid(parent, X_PF, body, X_BM, detail::toSimTK(b.radii))
          .getMobilizedBodyIndex();
    case PeerKind::FunctionBased: {
      // Simbody owns (and deletes) the functions; axes without one get Constant(0)
      // of no argument, as OpenSim's CustomJoint does.
      std::vector<const SimTK::Function*> functions;
      std::vector<std::vector<int>> coordinates;
      std::vector<Vec3> axes;
      for (const PeerAxis& a : b.axes) {
        if (a.function)
          functions.push_back(new detail::PeerFunctionAdapter(a.function));
        else
          functions.push_back(new SimTK::Function::Constant(0.0, 0));
        coordinates.push_back(a.coordinates);
        axes.push_back(detail::toSimTK(a.direction));
      }
      return MobilizedBody::FunctionBased(parent, X_PF, body, X_BM, b.numCoordinates, functions,
                                          coordinates, axes)
          .getMobilizedBodyIndex();
    }
  }
  throw std::invalid_argument("SimbodyModel: unknown kind for body '" + b.name + "'");
}

inline void SimbodyModel::Impl::writeState(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                           SimTK::State& s) const {
  if (q.size() != sinewNq || u.size() != sinewNu)
    throw std::invalid_argument("SimbodyModel::setState: got nq " + std::to_string(q.size()) +
                                ", nu " + std::to_string(u.size()) + "; expected " +
                                std::to_string(sinewNq) + ", " + std::to_string(sinewNu));
  SimTK::Vector& qs = s.updQ();
  SimTK::Vector& us = s.updU();
  for (const BodyMap& m : bodies) {
    for (int k = 0; k < m.nu; ++k) us[m.simbodyU + k] = u[m.sinewU + k];
    if (!detail::hasOrientationQ(m.kind)) {
      for (int k = 0; k < m.sinewNq; ++k) qs[m.simbodyQ + k] = q[m.sinewQ + k];
      continue;
    }
    // Orientation: copied when both sides use the same parameterization, else
    // converted through Simbody's rotation matrix.
    const bool sinewQuat = detail::sinewUsesQuaternion(m.kind);
    const int sinewOrientationNq = sinewQuat ? 4 : 3;
    if (sinewQuat != useEulerAngles) {
      for (int k = 0; k < sinewOrientationNq; ++k) qs[m.simbodyQ + k] = q[m.sinewQ + k];
    } else {
      const SimTK::Rotation R =
          sinewQuat ? SimTK::Rotation(SimTK::Quaternion(SimTK::Vec4(
                          q[m.sinewQ], q[m.sinewQ + 1], q[m.sinewQ + 2], q[m.sinewQ + 3])))
                    : SimTK::Rotation(SimTK::BodyRotationSequence, q[m.sinewQ], SimTK::XAxis,
                                      q[m.sinewQ + 1], SimTK::YAxis, q[m.sinewQ + 2], SimTK::ZAxis);
      if (useEulerAngles) {
        const SimTK::Vec3 angles = R.convertRotationToBodyFixedXYZ();
        for (int k = 0; k < 3; ++k) qs[m.simbodyQ + k] = angles[k];
      } else {
        const SimTK::Vec4 quat = R.convertRotationToQuaternion().asVec4();
        for (int k = 0; k < 4; ++k) qs[m.simbodyQ + k] = quat[k];
      }
    }
    if (detail::hasTranslationQ(m.kind)) {
      const int simbodyOrientationNq = useEulerAngles ? 3 : 4;
      for (int k = 0; k < 3; ++k)
        qs[m.simbodyQ + simbodyOrientationNq + k] = q[m.sinewQ + sinewOrientationNq + k];
    }
  }
}

inline SimTK::Vector SimbodyModel::Impl::toSimbodyU(const Eigen::VectorXd& v) const {
  if (v.size() != sinewNu)
    throw std::invalid_argument("SimbodyModel: got a u-space vector of size " +
                                std::to_string(v.size()) + "; expected " + std::to_string(sinewNu));
  SimTK::Vector r(sinewNu);
  for (int i = 0; i < sinewNu; ++i) r[simbodyUOfSinewU[i]] = v[i];
  return r;
}

inline Eigen::VectorXd SimbodyModel::Impl::toSinewU(const SimTK::Vector& v) const {
  Eigen::VectorXd r(sinewNu);
  for (int i = 0; i < sinewNu; ++i) r[i] = v[simbodyUOfSinewU[i]];
  return r;
}

}  // namespace sinew::oracle
