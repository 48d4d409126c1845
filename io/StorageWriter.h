#pragma once
// Writing a Storage in OpenSim's version-1 format, which OpenSim 4.5 reads
// (its Storage class takes version <= 1 files through the legacy reader; its
// STOFileAdapter accepts them too):
//
//   <name>                 (getName(), or "Storage" if empty)
//   version=1
//   nRows=<rows>
//   nColumns=<columns + 1> (the time column counts)
//   inDegrees=yes|no
//   endheader
//   time<TAB><label 1><TAB>...
//   <time><TAB><value><TAB>...   (printf %.17g: every double round-trips exactly)
//
// Lines end in LF. Labels must be non-empty and free of whitespace (OpenSim's
// version-1 reader splits labels on whitespace), and the name must be one line
// without '='; otherwise std::invalid_argument, before any file is touched.
#include <filesystem>
#include <string>

#include "io/Storage.h"
#include "io/WriteMode.h"

namespace sinew {

/// Writes `storage` to `path`. With WriteMode::RefuseExisting (the default) an
/// existing file is never touched: std::runtime_error names the path. I/O
/// failures throw std::runtime_error naming the path.
void writeStorage(const Storage& storage, const std::filesystem::path& path,
                  WriteMode mode = WriteMode::RefuseExisting);

/// The file contents writeStorage() writes.
std::string formatStorage(const Storage& storage);

}  // namespace sinew
