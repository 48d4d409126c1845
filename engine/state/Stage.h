#pragma once
// The realization stages of a State (guide 5.7.3), in the order they are computed.
#include <string>

namespace sinew {

enum class Stage : int {
  Empty = 0,
  Topology,
  Model,
  Instance,
  Time,
  Position,
  Velocity,
  Dynamics,
  Acceleration,
  Report,
};

inline constexpr int kStageCount = static_cast<int>(Stage::Report) + 1;

inline const char* stageName(Stage s) {
  static constexpr const char* kNames[kStageCount] = {
      "Empty", "Topology", "Model", "Instance", "Time", "Position",
      "Velocity", "Dynamics", "Acceleration", "Report"};
  return kNames[static_cast<int>(s)];
}

inline Stage previous(Stage s) { return static_cast<Stage>(static_cast<int>(s) - 1); }
inline Stage next(Stage s) { return static_cast<Stage>(static_cast<int>(s) + 1); }

}  // namespace sinew
