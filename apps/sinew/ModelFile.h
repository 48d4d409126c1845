#pragma once
// Loading a model file for the command: the model, and what the reader reported
// (warnings about the file; components that await a later issue).
#include <string>
#include <vector>

#include "model/Model.h"

namespace sinew::cli {

struct LoadedModel {
  model::Model model;
  std::vector<std::string> warnings;  ///< "file:line: message"
  std::vector<std::string> pending;   ///< "Type 'name' (line N)": not simulated yet
};

/// Reads an .osim file; throws std::runtime_error naming the file and line.
LoadedModel loadModel(const std::string& path);

}  // namespace sinew::cli
