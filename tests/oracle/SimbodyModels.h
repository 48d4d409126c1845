#pragma once
// Translates a sinew::testing::ModelSpec (tests/models/TestModels.h) into the plain
// PeerModel that tests/oracle/simbody/ builds in Simbody. Sinew side (C++20): shared
// by the oracle tests and by bench/ (the Simbody peer of the benchmarks).
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "tests/models/TestModels.h"
#include "tests/oracle/simbody/SimbodyModelPeer.h"

namespace sinew::testing {

/// |a - ref| / |ref| (Frobenius norms); the absolute difference when ref is zero
/// (no mobilities). How every oracle comparison measures agreement.
template <class A, class B>
double relativeError(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& ref) {
  const double diff = (a - ref).norm();
  const double scale = ref.norm();
  return scale > 0 ? diff / scale : diff;
}

/// A sinew::Function seen through the peer's plain interface.
class SinewPeerFunction final : public oracle::PeerFunction {
 public:
  explicit SinewPeerFunction(std::shared_ptr<const Function> f) : f_(std::move(f)) {}
  int argumentSize() const override { return f_->argumentSize(); }
  int maxDerivativeOrder() const override { return f_->maxDerivativeOrder(); }
  double value(const double* x) const override { return f_->calcValue(args(x)); }
  double derivative(const int* components, int numComponents, const double* x) const override {
    return f_->calcDerivative(
        std::span<const int>(components, static_cast<std::size_t>(numComponents)), args(x));
  }

 private:
  std::span<const double> args(const double* x) const {
    return std::span<const double>(x, static_cast<std::size_t>(f_->argumentSize()));
  }
  std::shared_ptr<const Function> f_;
};

inline oracle::PeerFrame toPeerFrame(const Transform& X) {
  oracle::PeerFrame f;
  f.R = X.R().matrix();
  f.p = X.p();
  return f;
}

/// The kind and its parameters. FunctionBased needs its axes as given (the mobilizer
/// keeps its functions private): from `functionBasedAxes`, else it throws.
inline void setPeerKind(const BodySpec& spec, int bodyIndex,
                        const std::vector<FunctionBasedAxesSpec>& functionBasedAxes,
                        oracle::PeerBody& b) {
  using oracle::PeerKind;
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, WeldMobilizer>) b.kind = PeerKind::Weld;
        else if constexpr (std::is_same_v<M, PinMobilizer>) b.kind = PeerKind::Pin;
        else if constexpr (std::is_same_v<M, SliderMobilizer>) b.kind = PeerKind::Slider;
        else if constexpr (std::is_same_v<M, ScrewMobilizer>) {
          b.kind = PeerKind::Screw;
          b.pitch = m.pitch;
        } else if constexpr (std::is_same_v<M, UniversalMobilizer>) b.kind = PeerKind::Universal;
        else if constexpr (std::is_same_v<M, PlanarMobilizer>) b.kind = PeerKind::Planar;
        else if constexpr (std::is_same_v<M, TranslationMobilizer>) b.kind = PeerKind::Translation;
        else if constexpr (std::is_same_v<M, GimbalMobilizer>) b.kind = PeerKind::Gimbal;
        else if constexpr (std::is_same_v<M, BallMobilizer>) b.kind = PeerKind::Ball;
        else if constexpr (std::is_same_v<M, BallEulerMobilizer>) b.kind = PeerKind::BallEuler;
        else if constexpr (std::is_same_v<M, FreeMobilizer>) b.kind = PeerKind::Free;
        else if constexpr (std::is_same_v<M, FreeEulerMobilizer>) b.kind = PeerKind::FreeEuler;
        else if constexpr (std::is_same_v<M, EllipsoidMobilizer>) {
          if (m.placement() != EllipsoidPlacement::kScaledNormal)
            throw std::invalid_argument("toPeerModel: body '" + spec.name +
                                        "': Simbody's Ellipsoid has the scaled-normal "
                                        "placement only; got kTrueNormal");
          b.kind = PeerKind::Ellipsoid;
          b.radii = m.radii();
        } else if constexpr (std::is_same_v<M, FunctionBasedMobilizer>) {
          b.kind = PeerKind::FunctionBased;
          const FunctionBasedAxesSpec* given = nullptr;
          for (const FunctionBasedAxesSpec& a : functionBasedAxes)
            if (a.body == bodyIndex) given = &a;
          if (!given)
            throw std::invalid_argument("toPeerModel: body '" + spec.name +
                                        "' is FunctionBased but no axes were given for it; "
                                        "pass them (randomTree fills them in)");
          b.numCoordinates = given->numCoordinates;
          for (int i = 0; i < FunctionBasedMobilizer::kNumAxes; ++i) {
            const FunctionBasedAxis& a = given->axes[i];
            if (a.function) b.axes[i].function = std::make_shared<SinewPeerFunction>(a.function);
            b.axes[i].coordinates = a.coordinates;
            b.axes[i].direction = m.axisDirection(i);
          }
        } else {
          static_assert(sizeof(M) == 0, "toPeerModel: a mobilizer kind is not mapped");
        }
      },
      spec.mobilizer);
}

/// The spec as a PeerModel, with Sinew's q/u slots taken from the built system.
inline oracle::PeerModel toPeerModel(const ModelSpec& spec, const System& system,
                                     const std::vector<FunctionBasedAxesSpec>& functionBasedAxes = {},
                                     bool useEulerAngles = false) {
  const MultibodyTree& tree = system.getTree();
  oracle::PeerModel model;
  model.name = spec.name;
  model.gravity = spec.gravity;
  model.nq = tree.nq();
  model.nu = tree.nu();
  model.useEulerAngles = useEulerAngles;
  for (int i = 0; i < static_cast<int>(spec.bodies.size()); ++i) {
    const BodySpec& s = spec.bodies[i];
    const Body& body = tree.getBody(tree.findBody(s.name));
    oracle::PeerBody b;
    b.name = s.name;
    b.parent = s.parent;
    setPeerKind(s, i + 1, functionBasedAxes, b);
    b.X_PF = toPeerFrame(s.X_PF);
    b.X_BM = toPeerFrame(s.X_BM);
    b.mass = s.massProperties.mass;
    b.p_BBc = s.massProperties.p_BBc;
    b.I_Bc_B = s.massProperties.I_Bc_B.matrix();
    b.qStart = body.qStart;
    b.nq = body.nq;
    b.uStart = body.uStart;
    b.nu = body.nu;
    model.bodies.push_back(std::move(b));
  }
  return model;
}

}  // namespace sinew::testing
