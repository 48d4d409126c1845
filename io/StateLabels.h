#pragma once
// Matching OpenSim column labels in both generations:
//   4.x state paths  /jointset/<joint>/<coord>/value, .../<coord>/speed,
//                    /forceset/<muscle>/activation, .../fiber_length
//   3.x names        <coord>, <coord>_u, <muscle>.activation, <muscle>.fiber_length
#include <string>
#include <string_view>

namespace sinew::stateLabels {

/// True if `label` names coordinate `coord`'s value: exactly `coord`, or a path
/// whose last two segments are `<coord>/value`.
bool isCoordinateValue(std::string_view label, std::string_view coord);
/// True if `label` names coordinate `coord`'s speed: exactly `<coord>_u`, or a
/// path whose last two segments are `<coord>/speed`.
bool isCoordinateSpeed(std::string_view label, std::string_view coord);
/// The 3.x name of a 4.x state path: `.../<c>/value` -> `<c>`, `.../<c>/speed`
/// -> `<c>_u`, `.../<x>/<state>` -> `<x>.<state>`; "" if `path` has fewer than
/// two segments.
std::string legacyName(std::string_view path);

}  // namespace sinew::stateLabels
