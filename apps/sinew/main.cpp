// sinew: inspect, simulate, analyse muscles of and convert OpenSim .osim models (apps/sinew/CommandLine.h).
// Exit codes: 0 success, 1 a failed command (bad file, bad model, failed
// simulation), 2 a usage error. Every error is one line on stderr.
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "apps/sinew/CommandLine.h"
#include "apps/sinew/Commands.h"

namespace {

constexpr const char* kVersion = "sinew 0.1.0";

int run(const sinew::cli::CommandLine& line) {
  using sinew::cli::Verb;
  switch (line.verb) {
    case Verb::kHelp: std::fputs(sinew::cli::usageText().c_str(), stdout); return 0;
    case Verb::kVersion: std::printf("%s\n", kVersion); return 0;
    case Verb::kInfo: sinew::cli::runInfo(line, stdout, stderr); return 0;
    case Verb::kSimulate: sinew::cli::runSimulate(line, stdout, stderr); return 0;
    case Verb::kMuscles: sinew::cli::runMuscles(line, stdout, stderr); return 0;
    case Verb::kConvert: sinew::cli::runConvert(line, stdout, stderr); return 0;
  }
  return 0;
}

/// Error messages may span lines (a list of names); the command prints one.
std::string oneLine(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  std::string flat;
  for (char c : message) {
    if (c == '\n')
      flat += "; ";
    else if (c != '\r')
      flat += c;
  }
  return flat;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  sinew::cli::CommandLine line;
  try {
    line = sinew::cli::parseCommandLine(args);
  } catch (const sinew::cli::UsageError& e) {
    std::fprintf(stderr, "sinew: %s\n", oneLine(e.what()).c_str());
    return 2;
  }
  try {
    return run(line);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinew: error: %s\n", oneLine(e.what()).c_str());
    return 1;
  }
}
