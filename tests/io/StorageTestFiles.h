#pragma once
// Helpers for the Storage tests: the copied reference files, a scratch folder,
// and an independent look at a file's text (std::istringstream, not the reader
// under test) for expected values.
#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace sinew::test {

/// The message of the E that f() throws; fails the test when it throws nothing.
template <class E, class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  FAIL("no exception");
  return {};
}

inline bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

inline std::filesystem::path storageData(const std::string& name) {
  return std::filesystem::path(SINEW_TEST_DATA_DIR) / "storage" / name;
}

/// A fresh folder under the system temp dir, removed with its contents at scope exit.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    static const unsigned processTag = std::random_device{}();  // test processes run in parallel
    path_ = std::filesystem::temp_directory_path() /
            ("sinew_io_test_" + std::to_string(processTag) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` byte for byte to <dir>/<name> and returns the path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// The file's lines (1-based: lines[0] is line 1), CR before LF removed.
inline std::vector<std::string> fileLines(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

inline std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The whitespace-separated numbers on line `lineNumber` (1-based) of the file.
inline std::vector<double> numbersOnLine(const std::filesystem::path& p, int lineNumber) {
  const std::vector<std::string> lines = fileLines(p);
  std::istringstream in(lines.at(static_cast<std::size_t>(lineNumber - 1)));
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

/// Non-blank lines after the label line (the first non-blank line after "endheader").
inline int countDataLines(const std::filesystem::path& p) {
  const std::vector<std::string> lines = fileLines(p);
  auto blank = [](const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; };
  std::size_t i = 0;
  while (i < lines.size() && lines[i].substr(0, 9) != "endheader") ++i;
  ++i;
  while (i < lines.size() && blank(lines[i])) ++i;
  int n = 0;
  for (++i; i < lines.size(); ++i) n += blank(lines[i]) ? 0 : 1;
  return n;
}

}  // namespace sinew::test
