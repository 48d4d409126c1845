#include "apps/sinew/ModelFile.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/osim/OsimReader.h"
#include "io/osim/OsimWriter.h"

namespace sinew::cli {

LoadedModel loadModel(const std::string& path) {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  io::ModelReadResult read = io::readOsim(path, registry);
  LoadedModel loaded{std::move(*read.model), {}, {}};
  for (const io::OsimWarning& w : read.warnings) loaded.warnings.push_back(w.toString());
  for (const io::PendingComponent& p : read.pending)
    loaded.pending.push_back({p.type, p.name, p.line});
  return loaded;
}

std::vector<std::string> summarizePending(const std::vector<PendingItem>& pending) {
  std::vector<std::string> types;
  std::vector<const PendingItem*> first;
  std::vector<int> counts;
  for (const PendingItem& item : pending) {
    const auto it = std::find(types.begin(), types.end(), item.type);
    if (it != types.end()) {
      ++counts[static_cast<std::size_t>(it - types.begin())];
      continue;
    }
    types.push_back(item.type);
    first.push_back(&item);
    counts.push_back(1);
  }
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < types.size(); ++i)
    lines.push_back(types[i] + " x " + std::to_string(counts[i]) + " (first '" + first[i]->name +
                    "', line " + std::to_string(first[i]->line) + ")");
  return lines;
}

State initModel(LoadedModel& loaded, const std::string& path) {
  try {
    return loaded.model.initSystem();
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::vector<const model::Muscle*> musclesOf(const model::Model& m) {
  std::vector<const model::Muscle*> muscles;
  for (int i = 0; i < m.getNumForces(); ++i) {
    const model::Force& f = m.getForce(i);
    if (f.isA("Muscle") && f.getAppliesForce()) muscles.push_back(&static_cast<const model::Muscle&>(f));
  }
  return muscles;
}

void writeModel(const model::Model& m, const std::string& path, bool overwrite) {
  io::writeOsim(m, path, overwrite ? WriteMode::Overwrite : WriteMode::RefuseExisting);
}

}  // namespace sinew::cli
