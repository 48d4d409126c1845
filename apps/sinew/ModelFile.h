#pragma once
// Loading a model file for the command: the model, and what the reader reported
// (warnings about the file; components that await a later issue).
#include <string>
#include <vector>

#include "model/Model.h"
#include "model/Muscles.h"

namespace sinew::cli {

/// A component the model was loaded without: its type awaits a later issue.
struct PendingItem {
  std::string type, name;
  int line = 0;
};

struct LoadedModel {
  model::Model model;
  std::vector<std::string> warnings;  ///< "file, line N, component: message"
  std::vector<PendingItem> pending;
};

/// "Thelen2003Muscle x 2 (first 'biceps', line 120)", one line per type, in
/// order of first appearance.
std::vector<std::string> summarizePending(const std::vector<PendingItem>& pending);

/// Reads an .osim file; throws std::runtime_error naming the file and line.
LoadedModel loadModel(const std::string& path);

/// Model::initSystem(), with the file named in any error it throws (the model
/// layer knows components, not files).
State initModel(LoadedModel& loaded, const std::string& path);

/// The model's muscles that apply force (those a built System simulates).
std::vector<const model::Muscle*> musclesOf(const model::Model& m);

/// Writes the model in the current .osim format; refuses an existing file
/// unless `overwrite`.
void writeModel(const model::Model& m, const std::string& path, bool overwrite);

}  // namespace sinew::cli
