#include "apps/sinew/CommandLine.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace sinew::cli {
namespace {

using Args = std::span<const std::string_view>;

double parseNumber(std::string_view option, std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    throw UsageError(std::string(option) + " expects a number, got '" + std::string(text) + "'");
  return value;
}

double parsePositiveNumber(std::string_view option, std::string_view text, bool allowZero) {
  const double value = parseNumber(option, text);
  if (value < 0 || (!allowZero && value == 0))
    throw UsageError(std::string(option) + " must be " + (allowZero ? ">= 0" : "> 0") +
                     ", got " + std::string(text));
  return value;
}

double parseFraction(std::string_view option, std::string_view text) {
  const double value = parseNumber(option, text);
  if (value < 0 || value > 1)
    throw UsageError(std::string(option) + " must be in [0, 1], got " + std::string(text));
  return value;
}

/// "--set r_elbow_flex=1.2" -> {"r_elbow_flex", 1.2}.
std::pair<std::string, double> parseCoordinateValue(std::string_view text) {
  const auto equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0)
    throw UsageError("--set expects COORDINATE=VALUE, got '" + std::string(text) + "'");
  const std::string name(text.substr(0, equals));
  return {name, parseNumber("--set " + name, text.substr(equals + 1))};
}

IntegratorKind parseIntegrator(std::string_view text) {
  if (text == "rkmerson") return IntegratorKind::kRungeKuttaMerson;
  if (text == "dopri5") return IntegratorKind::kDormandPrince5;
  if (text == "rk4") return IntegratorKind::kRungeKutta4;
  throw UsageError("--integrator must be rkmerson, dopri5 or rk4, got '" + std::string(text) + "'");
}

/// Splits "--name=value" and "--name value"; returns the value, advancing i.
std::string_view optionValue(Args args, std::size_t& i, std::string_view name) {
  const std::string_view arg = args[i];
  if (arg.size() > name.size() && arg[name.size()] == '=') return arg.substr(name.size() + 1);
  if (i + 1 >= args.size()) throw UsageError(std::string(name) + " needs a value");
  return args[++i];
}

bool matches(std::string_view arg, std::string_view name) {
  return arg == name || (arg.size() > name.size() && arg.substr(0, name.size()) == name &&
                         arg[name.size()] == '=');
}

void parseSimulateOption(Args args, std::size_t& i, CommandLine& line) {
  SimulateOptions& o = line.simulate;
  const std::string_view arg = args[i];
  if (matches(arg, "--final-time"))
    o.finalTime = parsePositiveNumber("--final-time", optionValue(args, i, "--final-time"), true);
  else if (matches(arg, "--accuracy"))
    o.accuracy = parsePositiveNumber("--accuracy", optionValue(args, i, "--accuracy"), false);
  else if (matches(arg, "--integrator"))
    o.integrator = parseIntegrator(optionValue(args, i, "--integrator"));
  else if (matches(arg, "--report-interval"))
    o.reportInterval =
        parsePositiveNumber("--report-interval", optionValue(args, i, "--report-interval"), true);
  else if (matches(arg, "--step"))
    o.stepSize = parsePositiveNumber("--step", optionValue(args, i, "--step"), false);
  else if (matches(arg, "--states"))
    o.statesPath = std::string(optionValue(args, i, "--states"));
  else if (matches(arg, "--controls"))
    o.controlsPath = std::string(optionValue(args, i, "--controls"));
  else if (matches(arg, "--excitation"))
    o.excitation = parseFraction("--excitation", optionValue(args, i, "--excitation"));
  else if (arg == "--quiet")
    o.quiet = true;
  else if (arg == "--overwrite")
    line.overwrite = true;
  else
    throw UsageError("simulate: unknown option '" + std::string(arg) + "' (see sinew --help)");
}

void parseMusclesOption(Args args, std::size_t& i, MusclesOptions& o) {
  const std::string_view arg = args[i];
  if (matches(arg, "--set")) {
    auto setting = parseCoordinateValue(optionValue(args, i, "--set"));
    for (const auto& [name, value] : o.coordinateValues)
      if (name == setting.first) throw UsageError("--set gives coordinate '" + name + "' twice");
    o.coordinateValues.push_back(std::move(setting));
  } else if (matches(arg, "--activation")) {
    o.activation = parseFraction("--activation", optionValue(args, i, "--activation"));
  } else if (arg == "--csv") {
    o.csv = true;
  } else {
    throw UsageError("muscles: unknown option '" + std::string(arg) + "' (see sinew --help)");
  }
}

/// Collects the positional arguments of a verb; options go to `onOption`.
template <class OnOption>
std::vector<std::string_view> positionals(Args args, OnOption onOption) {
  std::vector<std::string_view> found;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i].size() > 1 && args[i][0] == '-')
      onOption(i);
    else
      found.push_back(args[i]);
  }
  return found;
}

void requireCount(std::string_view verb, const std::vector<std::string_view>& found,
                  std::size_t expected, std::string_view what) {
  if (found.size() != expected)
    throw UsageError(std::string(verb) + " expects " + std::string(what) + " (got " +
                     std::to_string(found.size()) + " file arguments; see sinew --help)");
}

}  // namespace

CommandLine parseCommandLine(Args args) {
  CommandLine line;
  if (args.empty()) throw UsageError("no command given (try sinew --help)");
  const std::string_view verb = args[0];
  if (verb == "--help" || verb == "-h" || verb == "help") return line;
  if (verb == "--version") {
    line.verb = Verb::kVersion;
    return line;
  }
  if (verb == "info") {
    line.verb = Verb::kInfo;
    const auto found = positionals(args, [&](std::size_t& i) {
      throw UsageError("info: unknown option '" + std::string(args[i]) + "'");
    });
    requireCount("info", found, 1, "one model file: sinew info MODEL.osim");
    line.modelPath = found[0];
    return line;
  }
  if (verb == "simulate") {
    line.verb = Verb::kSimulate;
    bool finalTimeGiven = false;
    const auto found = positionals(args, [&](std::size_t& i) {
      finalTimeGiven = finalTimeGiven || matches(args[i], "--final-time");
      parseSimulateOption(args, i, line);
    });
    requireCount("simulate", found, 1, "one model file: sinew simulate MODEL.osim --final-time T");
    if (!finalTimeGiven) throw UsageError("simulate: --final-time T is required");
    if (line.simulate.controlsPath && line.simulate.excitation)
      throw UsageError("simulate: --controls and --excitation exclude each other; give one "
                       "(a controls file can hold constant excitations)");
    line.modelPath = found[0];
    return line;
  }
  if (verb == "muscles") {
    line.verb = Verb::kMuscles;
    const auto found = positionals(args, [&](std::size_t& i) { parseMusclesOption(args, i, line.muscles); });
    requireCount("muscles", found, 1, "one model file: sinew muscles MODEL.osim");
    line.modelPath = found[0];
    return line;
  }
  if (verb == "convert") {
    line.verb = Verb::kConvert;
    const auto found = positionals(args, [&](std::size_t& i) {
      if (args[i] != "--overwrite")
        throw UsageError("convert: unknown option '" + std::string(args[i]) + "'");
      line.overwrite = true;
    });
    requireCount("convert", found, 2, "two files: sinew convert IN.osim OUT.osim");
    line.modelPath = found[0];
    line.outputPath = found[1];
    return line;
  }
  throw UsageError("unknown command '" + std::string(verb) +
                   "': expected info, simulate, muscles or convert (see sinew --help)");
}

std::string usageText() {
  return "Usage:\n"
         "  sinew info MODEL.osim\n"
         "      bodies, joints, coordinates (ranges, defaults), forces, constraints,\n"
         "      contact geometry, degrees of freedom and total mass\n"
         "  sinew simulate MODEL.osim --final-time T [--accuracy A]\n"
         "                 [--integrator rkmerson|dopri5|rk4] [--report-interval DT]\n"
         "                 [--step H] [--controls FILE.xml|FILE.sto | --excitation X]\n"
         "                 [--states OUT.sto] [--overwrite] [--quiet]\n"
         "      forward simulation from the model's default state (projected onto its\n"
         "      constraints; muscles in equilibrium at their default activation);\n"
         "      --accuracy defaults to 1e-5; --report-interval 0 (default) writes every\n"
         "      step; --step is rk4's fixed step (default 1e-3) or the largest step of the\n"
         "      others; --controls plays back an OpenSim ControlSet (.xml) or a controls\n"
         "      table (.sto, a column per actuator) on the actuators it names;\n"
         "      --excitation holds every muscle's excitation at X in [0, 1] (not with\n"
         "      --controls); OUT.sto is never replaced unless --overwrite is given\n"
         "  sinew muscles MODEL.osim [--set COORDINATE=VALUE ...] [--activation A] [--csv]\n"
         "      each muscle's path, fiber and tendon length, pennation angle, force and its\n"
         "      moment arms about the coordinates it spans (a nonzero moment arm), with the\n"
         "      muscles in static equilibrium at activation A (default 1), at the default\n"
         "      coordinates or those --set gives, in each coordinate's units (radians or\n"
         "      meters); --csv: a row per muscle and coordinate, SI units and radians\n"
         "  sinew convert IN.osim OUT.osim [--overwrite]\n"
         "      writes the model in the current .osim format; never overwrites IN\n"
         "  sinew --help | --version\n";
}

const char* integratorName(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kRungeKuttaMerson: return "rkmerson";
    case IntegratorKind::kDormandPrince5: return "dopri5";
    case IntegratorKind::kRungeKutta4: return "rk4";
  }
  return "?";
}

}  // namespace sinew::cli
