#pragma once
// The `sinew` command line, parsed into a value. No I/O here: parseCommandLine
// throws UsageError with a one-line message that main() prints on stderr.
//
//   sinew info MODEL.osim
//   sinew simulate MODEL.osim --final-time T [--accuracy A]
//                  [--integrator rkmerson|dopri5|rk4] [--report-interval DT]
//                  [--step H] [--controls FILE.xml|FILE.sto | --excitation X]
//                  [--states OUT.sto] [--overwrite] [--quiet]
//   sinew muscles MODEL.osim [--set COORDINATE=VALUE ...] [--activation A] [--csv]
//   sinew convert IN.osim OUT.osim [--overwrite]
//   sinew --help | --version
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sinew::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Verb { kHelp, kVersion, kInfo, kSimulate, kMuscles, kConvert };
enum class IntegratorKind { kRungeKuttaMerson, kDormandPrince5, kRungeKutta4 };

struct SimulateOptions {
  double finalTime = 0;
  double accuracy = 1e-5;  ///< OpenSim's Manager default
  IntegratorKind integrator = IntegratorKind::kRungeKuttaMerson;
  /// 0: one row per integrator step (OpenSim's Manager); > 0: fixed interval.
  double reportInterval = 0;
  std::optional<std::string> statesPath;
  /// rk4: its fixed step (default 1e-3 s); rkmerson, dopri5: the maximum step (0: none).
  double stepSize = 0;
  bool quiet = false;  ///< no progress indicator
  /// A ControlSet (.xml) or controls table (.sto, .mot) played back by a
  /// ControlSetController on the actuators it names.
  std::optional<std::string> controlsPath;
  /// Every muscle's own control (excitation; the model's controllers add to it),
  /// in [0, 1]; exclusive with controlsPath.
  std::optional<double> excitation;
};

struct MusclesOptions {
  /// --set COORDINATE=VALUE in the coordinate's own units (rad or m), in order given.
  std::vector<std::pair<std::string, double>> coordinateValues;
  double activation = 1;  ///< in [0, 1]
  bool csv = false;       ///< one CSV row per muscle and spanned coordinate
};

struct CommandLine {
  Verb verb = Verb::kHelp;
  std::string modelPath;   ///< info, simulate, muscles; convert's input
  std::string outputPath;  ///< convert's output
  bool overwrite = false;  ///< replace an existing output file
  SimulateOptions simulate;
  MusclesOptions muscles;
};

/// Parses argv[1..]; throws UsageError naming the offending argument.
CommandLine parseCommandLine(std::span<const std::string_view> args);

/// The --help text.
std::string usageText();

const char* integratorName(IntegratorKind kind);

}  // namespace sinew::cli
