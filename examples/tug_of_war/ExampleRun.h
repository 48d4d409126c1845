#pragma once
// What every tug-of-war program shares: its command line, the files it writes
// (the guide's names, into --out DIR, never replacing one unless --overwrite),
// the simulation (guide 2.11-2.13) and the exit status.
//
//   tug_of_war_exN [--out DIR] [--overwrite] [--help]
//   tug_of_war     [--out DIR] [--overwrite] [--guide] [--help]
//
// --guide (the complete program only) builds the guide's variant (TugOfWarModel.h).
// Every output is checked before any work: with one of them present (and no
// --overwrite) the program writes nothing. Errors: one line on stderr, exit 1.
// Success: one summary line on stdout, exit 0.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/Storage.h"
#include "io/osim/OsimWriter.h"
#include "model/Manager.h"
#include "model/Model.h"
#include "TugOfWarModel.h"

namespace sinew::examples::tug_of_war {

namespace fs = std::filesystem;

// The guide's file names (2.4, 2.13, 2.19).
inline const char* const kModelFile = "tugOfWar_model.osim";
inline const char* const kStatesFile = "tugOfWar_states.sto";
inline const char* const kStatesDegreesFile = "tugOfWar_states_degrees.mot";
inline const char* const kForcesFile = "tugOfWar_forces.mot";

/// The folder a program writes into, checked once for the files it will write.
class OutputFolder {
 public:
  /// Creates `dir` if needed. Throws std::runtime_error naming the first of `files`
  /// that exists, unless overwrite.
  OutputFolder(fs::path dir, bool overwrite, const std::vector<std::string>& files)
      : dir_(std::move(dir)), mode_(overwrite ? WriteMode::Overwrite : WriteMode::RefuseExisting) {
    for (const std::string& file : files)
      if (!overwrite && fs::exists(dir_ / file))
        throw std::runtime_error((dir_ / file).string() + " exists; pass --overwrite to replace it");
    if (!files.empty()) fs::create_directories(dir_);
  }
  fs::path path(const std::string& file) const { return dir_ / file; }
  WriteMode mode() const { return mode_; }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  WriteMode mode_;
};

/// One forward simulation from `initial` to `finalTime` (guide 2.11-2.12).
struct Simulation {
  State final;
  Storage states;            ///< OpenSim 4.x labels, radians
  long steps = 0;
  double wallMilliseconds = 0;  ///< model::Manager::integrate only
  double cpuMilliseconds = 0;   ///< the same in processor time (what the guide prints)
};

inline Simulation simulate(const model::Model& m, const State& initial, double finalTime, double accuracy) {
  model::Manager manager(m);
  manager.setIntegratorAccuracy(accuracy);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  State final = manager.integrate(initial, finalTime);
  const std::clock_t cpuStop = std::clock();
  const auto stop = std::chrono::steady_clock::now();
  return {std::move(final), manager.getStateStorage(), manager.getStatistics().stepsTaken,
          std::chrono::duration<double, std::milli>(stop - start).count(),
          1e3 * static_cast<double>(cpuStop - cpuStart) / CLOCKS_PER_SEC};
}

/// The model file (guide 2.4).
inline void writeModel(const model::Model& m, const OutputFolder& out) {
  io::writeOsim(m, out.path(kModelFile), out.mode());
}

/// The states in radians (.sto) and with the rotational coordinates in degrees (.mot),
/// guide 2.13. `m` must be built (it names the rotational coordinates).
inline void writeStates(const model::Model& m, const Storage& states, const OutputFolder& out) {
  states.write(out.path(kStatesFile), out.mode());
  std::vector<std::string> rotations;
  for (int i = 0; i < m.getNumCoordinates(); ++i)
    if (m.getCoordinate(i).getMotionType() == model::MotionType::Rotational)
      rotations.push_back(m.getCoordinate(i).getName());
  Storage degrees = states;
  degrees.convertToDegrees(rotations);
  degrees.write(out.path(kStatesDegreesFile), out.mode());
}

/// The block's contact mesh beside the model file, under the name the model gives it
/// (the model file then opens in OpenSim and in `sinew simulate`).
inline void writeContactMesh(const std::string& name, const OutputFolder& out) {
  writeFile(out.path(name), kBlockMeshObj, out.mode());
}

/// "x, y, z" of the block's translations at s (for the summary line).
inline std::string blockPosition(const model::Model& m, const State& s) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g) m", m.getCoordinate(3).getValue(s),
                m.getCoordinate(4).getValue(s), m.getCoordinate(5).getValue(s));
  return text;
}

inline std::string describeRun(const Simulation& run) {
  char text[96];
  std::snprintf(text, sizeof text, "0-%g s in %ld steps (%.1f ms wall, %.1f ms CPU)", run.final.getTime(),
                run.steps, run.wallMilliseconds, run.cpuMilliseconds);
  return text;
}

/// The program: parses the command line, checks the outputs, calls `body` (which
/// returns the summary), prints it. Returns the exit status. With `acceptsGuide`,
/// --guide selects Variant::Guide; `outputs` lists the files of a variant.
inline int runExample(int argc, char** argv, const char* program, const char* purpose,
                      const std::function<std::vector<std::string>(Variant)>& outputs,
                      const std::function<std::string(const OutputFolder&, Variant)>& body,
                      bool acceptsGuide) {
  try {
    fs::path dir = ".";
    bool overwrite = false;
    Variant variant = Variant::OpenSim45;
    const std::string options = acceptsGuide ? "--out DIR, --overwrite, --guide or --help"
                                             : "--out DIR, --overwrite or --help";
    for (int i = 1; i < argc; ++i) {
      const std::string_view arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        std::printf("usage: %s [--out DIR] [--overwrite]%s\n%s\n", program, acceptsGuide ? " [--guide]" : "",
                    purpose);
        return 0;
      }
      if (arg == "--overwrite") overwrite = true;
      else if (arg == "--guide" && acceptsGuide) variant = Variant::Guide;
      else if (arg == "--out" && i + 1 < argc) dir = argv[++i];
      else if (arg == "--out") throw std::invalid_argument("--out needs a folder; usage: --out DIR");
      else throw std::invalid_argument("unknown argument '" + std::string(arg) + "'; expected " + options);
    }
    const OutputFolder out(dir, overwrite, outputs(variant));
    const std::string summary = body(out, variant);
    std::printf("%s: %s\n", program, summary.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
}

/// The same for an exercise program (no --guide).
inline int runExample(int argc, char** argv, const char* program, const char* purpose,
                      const std::vector<std::string>& outputs,
                      const std::function<std::string(const OutputFolder&)>& body) {
  return runExample(
      argc, argv, program, purpose, [&](Variant) { return outputs; },
      [&](const OutputFolder& out, Variant) { return body(out); }, false);
}

}  // namespace sinew::examples::tug_of_war
