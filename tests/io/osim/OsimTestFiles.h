#pragma once
// Helpers for the .osim tests: the copied models (tests/data/models/<source path>)
// and an independent look at a file's text for expected values.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/osim/XmlTree.h"
#include "io/osim/XmlValues.h"

namespace sinew::test {

inline std::filesystem::path modelsDir() {
  return std::filesystem::path(SINEW_TEST_DATA_DIR) / "models";
}
inline std::filesystem::path modelFile(const std::string& relative) { return modelsDir() / relative; }

inline std::vector<std::filesystem::path> allModelFiles() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(modelsDir()))
    if (e.path().extension() == ".osim") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string osimText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// 1-based line of the first occurrence of `needle` in `text`, 0 if absent.
inline int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

/// Occurrences of `needle` in `text`.
inline int countOf(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

/// The objects of <SetTag> under the model, or nullptr.
inline const std::vector<io::XmlElement>* setObjects(const io::XmlElement& model,
                                                     const std::string& setTag) {
  const io::XmlElement* set = model.child(setTag);
  const io::XmlElement* objects = set ? set->child("objects") : nullptr;
  return objects ? &objects->children : nullptr;
}

inline const io::XmlElement* named(const std::vector<io::XmlElement>& items, std::string_view name) {
  for (const io::XmlElement& e : items)
    if (e.name() == name) return &e;
  return nullptr;
}

inline std::vector<double> numbers(std::string_view text) {
  std::vector<double> v;
  io::tryParseDoubleList(text, v);
  return v;
}

}  // namespace sinew::test
