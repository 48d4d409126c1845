#pragma once
// What a writer does when its output file already exists, and the one routine
// that writes a file that way.
#include <filesystem>
#include <string_view>

namespace sinew {

/// RefuseExisting (the default everywhere) throws std::runtime_error naming the
/// path if the file exists; Overwrite replaces it.
enum class WriteMode { RefuseExisting, Overwrite };

/// Writes `bytes` to `path` as they are. RefuseExisting opens with "x" (C11,
/// glibc), so the refusal has no race. Throws std::runtime_error naming the path
/// when the file exists (RefuseExisting), cannot be opened, or is left incomplete.
void writeFile(const std::filesystem::path& path, std::string_view bytes, WriteMode mode);

}  // namespace sinew
