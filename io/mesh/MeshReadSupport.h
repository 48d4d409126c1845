#pragma once
// Internal to io/mesh: shared pieces of the mesh readers.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/mesh/Mesh.h"

namespace sinew::io::mesh_detail {

/// "<source>, line <n>: <what>" (line 0: no line part).
[[noreturn]] void failAtLine(const std::string& source, int line, const std::string& what);
/// "<source>, byte offset <n>: <what>".
[[noreturn]] void failAtOffset(const std::string& source, std::size_t offset,
                               const std::string& what);

/// The whole file as bytes; throws naming the path when it cannot be read.
std::string readWholeFile(const std::filesystem::path& path);

/// Checks what every reader promises: at least one triangle, indices in range,
/// finite positions and normals, normal counts matching. Throws naming `source`.
void checkMesh(const Mesh& mesh, const std::string& source);

}  // namespace sinew::io::mesh_detail
