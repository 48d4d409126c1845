#include "io/WriteMode.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace sinew {

void writeFile(const std::filesystem::path& path, std::string_view bytes, WriteMode mode) {
  const char* fopenMode = mode == WriteMode::Overwrite ? "wb" : "wbx";
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), fopenMode));
  if (!file) {
    const int err = errno;
    if (mode == WriteMode::RefuseExisting && (err == EEXIST || std::filesystem::exists(path)))
      throw std::runtime_error(path.string() +
                               ": the file already exists and was not overwritten; choose "
                               "another path or pass WriteMode::Overwrite to replace it");
    throw std::runtime_error(path.string() + ": cannot open the file for writing (" +
                             std::strerror(err) + ")");
  }
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), file.get()) == bytes.size();
  const bool closed = std::fclose(file.release()) == 0;
  if (!wrote || !closed)
    throw std::runtime_error(path.string() + ": error while writing the file (" +
                             std::strerror(errno) + "); its contents are incomplete");
}

}  // namespace sinew
