#pragma once
// The closed set of mobilizer kinds. A per-body kernel is written once as a
// template over the kind and dispatched with std::visit, so each kind gets
// fixed-size arithmetic and the drivers never branch on the number of dofs.
#include <type_traits>
#include <variant>

#include "engine/tree/mobilizers/BallMobilizer.h"
#include "engine/tree/mobilizers/EllipsoidMobilizer.h"
#include "engine/tree/mobilizers/FreeMobilizer.h"
#include "engine/tree/mobilizers/FunctionBasedMobilizer.h"
#include "engine/tree/mobilizers/GimbalMobilizer.h"
#include "engine/tree/mobilizers/PinMobilizer.h"
#include "engine/tree/mobilizers/PlanarMobilizer.h"
#include "engine/tree/mobilizers/ScrewMobilizer.h"
#include "engine/tree/mobilizers/SliderMobilizer.h"
#include "engine/tree/mobilizers/TranslationMobilizer.h"
#include "engine/tree/mobilizers/UniversalMobilizer.h"
#include "engine/tree/mobilizers/WeldMobilizer.h"

namespace sinew {

using Mobilizer =
    std::variant<WeldMobilizer, PinMobilizer, SliderMobilizer, ScrewMobilizer,
                 UniversalMobilizer, PlanarMobilizer, TranslationMobilizer, GimbalMobilizer,
                 BallMobilizer, BallEulerMobilizer, FreeMobilizer, FreeEulerMobilizer,
                 EllipsoidMobilizer, FunctionBasedMobilizer>;

inline int mobilizerNq(const Mobilizer& m) {
  return std::visit([](const auto& k) { return k.nq(); }, m);
}
inline int mobilizerNu(const Mobilizer& m) {
  return std::visit([](const auto& k) { return k.nu(); }, m);
}
/// Calls f(std::integral_constant<int, kNu>) for the kind of `m`, so that a
/// per-body kernel templated on the number of mobilities gets fixed sizes.
template <class F>
void visitNu(const Mobilizer& m, F&& f) {
  std::visit([&](const auto& mob) {
    f(std::integral_constant<int, std::decay_t<decltype(mob)>::kNu>{});
  }, m);
}

inline const char* mobilizerKindName(const Mobilizer& m) {
  return std::visit([](const auto& k) { return k.kindName(); }, m);
}

}  // namespace sinew
