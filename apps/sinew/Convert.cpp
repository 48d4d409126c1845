// sinew convert: reads a model in any supported .osim version and writes it in the
// current format. The input is never replaced, not even with --overwrite.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "apps/sinew/Commands.h"
#include "apps/sinew/ModelFile.h"

namespace sinew::cli {

void runConvert(const CommandLine& line, std::FILE* out, std::FILE* err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(line.outputPath) && fs::equivalent(line.modelPath, line.outputPath, ec))
    throw std::runtime_error("convert: the output '" + line.outputPath +
                             "' is the input file; choose another output name");
  if (!line.overwrite && fs::exists(line.outputPath))
    throw std::runtime_error("convert: '" + line.outputPath +
                             "' exists; pass --overwrite to replace it, or choose another name");
  const LoadedModel loaded = loadModel(line.modelPath);
  for (const std::string& w : loaded.warnings) std::fprintf(err, "sinew: warning: %s\n", w.c_str());
  writeModel(loaded.model, line.outputPath, line.overwrite);
  std::fprintf(out, "Wrote %s (model '%s')%s\n", line.outputPath.c_str(),
               loaded.model.getName().c_str(),
               loaded.pending.empty() ? "" : "; components awaiting later issues kept as written");
}

}  // namespace sinew::cli
