#pragma once
// The `sinew` command's verbs. Each writes its report to `out` (stdout) and its
// diagnostics (warnings, progress) to `err` (stderr); errors are thrown as
// exceptions whose what() is the one-line message main() prints.
#include <cstdio>

#include "apps/sinew/CommandLine.h"

namespace sinew::cli {

void runInfo(const CommandLine& line, std::FILE* out, std::FILE* err);
void runSimulate(const CommandLine& line, std::FILE* out, std::FILE* err);
void runMuscles(const CommandLine& line, std::FILE* out, std::FILE* err);
void runConvert(const CommandLine& line, std::FILE* out, std::FILE* err);

}  // namespace sinew::cli
