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

TEST_CASE("CommandLine: help and version") {
  CHECK(parse({"--help"}).verb == Verb::kHelp);
  CHECK(parse({"--version"}).verb == Verb::kVersion);
  CHECK(usageText().find("sinew simulate MODEL.osim --final-time T") != std::string::npos);
}

}  // namespace
}  // namespace sinew::cli
