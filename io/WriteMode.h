#pragma once
// What a writer does when its output file already exists.

namespace sinew {

/// RefuseExisting (the default everywhere) throws std::runtime_error naming the
/// path if the file exists; Overwrite replaces it.
enum class WriteMode { RefuseExisting, Overwrite };

}  // namespace sinew
