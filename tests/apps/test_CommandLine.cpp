// The `sinew` command line: every verb and option, and each usage error's message.
#include <doctest/doctest.h>

#include <string>
#include <string_view>
#include <vector>

#include "apps/sinew/CommandLine.h"

namespace sinew::cli {
namespace {

CommandLine parse(std::vector<std::string_view> args) { return parseCommandLine(args); }

std::string usageError(std::vector<std::string_view> args) {
  try {
    parse(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_CASE("CommandLine: info takes one model file") {
  const CommandLine line = parse({"info", "arm26.osim"});
  CHECK(line.verb == Verb::kInfo);
  CHECK(line.modelPath == "arm26.osim");
}

TEST_CASE("CommandLine: simulate reads every option in both spellings") {
  const CommandLine line =
      parse({"simulate", "pendulum.osim", "--final-time", "10", "--accuracy=1e-8",
             "--integrator", "dopri5", "--report-interval=0.01", "--states", "out.sto",
             "--overwrite", "--quiet", "--step", "0.002"});
  CHECK(line.verb == Verb::kSimulate);
  CHECK(line.modelPath == "pendulum.osim");
  CHECK(line.simulate.finalTime == 10.0);
  CHECK(line.simulate.accuracy == 1e-8);
  CHECK(line.simulate.integrator == IntegratorKind::kDormandPrince5);
  CHECK(line.simulate.reportInterval == 0.01);
  REQUIRE(line.simulate.statesPath.has_value());
  CHECK(*line.simulate.statesPath == "out.sto");
  CHECK(line.overwrite);
  CHECK(line.simulate.quiet);
  CHECK(line.simulate.stepSize == 0.002);
}

TEST_CASE("CommandLine: simulate defaults are OpenSim's Manager's") {
  const CommandLine line = parse({"simulate", "m.osim", "--final-time=1"});
  CHECK(line.simulate.accuracy == 1e-5);
  CHECK(line.simulate.integrator == IntegratorKind::kRungeKuttaMerson);
  CHECK(line.simulate.reportInterval == 0.0);
  CHECK_FALSE(line.simulate.statesPath.has_value());
  CHECK_FALSE(line.overwrite);
}

TEST_CASE("CommandLine: convert takes two files") {
  const CommandLine line = parse({"convert", "old.osim", "new.osim"});
  CHECK(line.verb == Verb::kConvert);
  CHECK(line.modelPath == "old.osim");
  CHECK(line.outputPath == "new.osim");
}

TEST_CASE("CommandLine: usage errors name the offending argument") {
  CHECK(usageError({}) == "no command given (try sinew --help)");
  CHECK(usageError({"run"}).find("unknown command 'run'") != std::string::npos);
  CHECK(usageError({"info"}).find("info expects one model file") != std::string::npos);
  CHECK(usageError({"info", "a.osim", "b.osim"}).find("got 2 file arguments") !=
        std::string::npos);
  CHECK(usageError({"simulate", "m.osim"}) == "simulate: --final-time T is required");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "abc"}) ==
        "--final-time expects a number, got 'abc'");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "-1"}) ==
        "--final-time must be >= 0, got -1");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--accuracy", "0"}) ==
        "--accuracy must be > 0, got 0");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "inf"}) ==
        "--final-time expects a number, got 'inf'");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--integrator", "euler"}) ==
        "--integrator must be rkmerson, dopri5 or rk4, got 'euler'");
  CHECK(usageError({"simulate", "m.osim", "--final-time"}) == "--final-time needs a value");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--fast"}) ==
        "simulate: unknown option '--fast' (see sinew --help)");
  CHECK(usageError({"convert", "a.osim"}).find("convert expects two files") != std::string::npos);
  CHECK(usageError({"convert", "a.osim", "b.osim", "--force"}) ==
        "convert: unknown option '--force'");
}

TEST_CASE("CommandLine: simulate takes a controls file or a constant excitation, not both") {
  const CommandLine controls = parse({"simulate", "arm.osim", "--final-time", "1", "--controls", "c.sto"});
  REQUIRE(controls.simulate.controlsPath.has_value());
  CHECK(*controls.simulate.controlsPath == "c.sto");
  CHECK_FALSE(controls.simulate.excitation.has_value());
  const CommandLine excited = parse({"simulate", "arm.osim", "--final-time=1", "--excitation=0.5"});
  REQUIRE(excited.simulate.excitation.has_value());
  CHECK(*excited.simulate.excitation == 0.5);
  CHECK_FALSE(excited.simulate.controlsPath.has_value());
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--excitation", "1.5"}) ==
        "--excitation must be in [0, 1], got 1.5");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--excitation", "high"}) ==
        "--excitation expects a number, got 'high'");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--controls"}) == "--controls needs a value");
  CHECK(usageError({"simulate", "m.osim", "--final-time", "1", "--controls", "c.xml", "--excitation", "0.2"})
            .find("--controls and --excitation exclude each other") != std::string::npos);
}

TEST_CASE("CommandLine: muscles takes coordinate values, an activation and --csv") {
  const CommandLine line = parse({"muscles", "arm.osim", "--set", "r_elbow_flex=1.2",
                                  "--set=r_shoulder_elev=-0.5", "--activation", "0.3", "--csv"});
  CHECK(line.verb == Verb::kMuscles);
  CHECK(line.modelPath == "arm.osim");
  REQUIRE(line.muscles.coordinateValues.size() == 2);
  CHECK(line.muscles.coordinateValues[0].first == "r_elbow_flex");
  CHECK(line.muscles.coordinateValues[0].second == 1.2);
  CHECK(line.muscles.coordinateValues[1].first == "r_shoulder_elev");
  CHECK(line.muscles.coordinateValues[1].second == -0.5);
  CHECK(line.muscles.activation == 0.3);
  CHECK(line.muscles.csv);

  const CommandLine defaults = parse({"muscles", "arm.osim"});
  CHECK(defaults.muscles.coordinateValues.empty());
  CHECK(defaults.muscles.activation == 1.0);
  CHECK_FALSE(defaults.muscles.csv);
}

TEST_CASE("CommandLine: muscles usage errors name the argument") {
  CHECK(usageError({"muscles"}).find("muscles expects one model file") != std::string::npos);
  CHECK(usageError({"muscles", "a.osim", "--set", "knee"}) == "--set expects COORDINATE=VALUE, got 'knee'");
  CHECK(usageError({"muscles", "a.osim", "--set", "=1"}) == "--set expects COORDINATE=VALUE, got '=1'");
  CHECK(usageError({"muscles", "a.osim", "--set", "knee=bent"}) == "--set knee expects a number, got 'bent'");
  CHECK(usageError({"muscles", "a.osim", "--set", "knee=1", "--set", "knee=2"}) ==
        "--set gives coordinate 'knee' twice");
  CHECK(usageError({"muscles", "a.osim", "--activation", "-0.1"}) == "--activation must be in [0, 1], got -0.1");
  CHECK(usageError({"muscles", "a.osim", "--final-time", "1"}) ==
        "muscles: unknown option '--final-time' (see sinew --help)");
}

TEST_CASE("CommandLine: help and version") {
  CHECK(parse({"--help"}).verb == Verb::kHelp);
  CHECK(parse({"--version"}).verb == Verb::kVersion);
  CHECK(usageText().find("sinew simulate MODEL.osim --final-time T") != std::string::npos);
  CHECK(usageText().find("[--controls FILE.xml|FILE.sto | --excitation X]") != std::string::npos);
  CHECK(usageText().find("sinew muscles MODEL.osim [--set COORDINATE=VALUE ...]") != std::string::npos);
  CHECK(usageText().find("units (radians or") != std::string::npos);  // --set's units
}

}  // namespace
}  // namespace sinew::cli
