#pragma once
// Reading meshes: Wavefront .obj (tinyobjloader), STL (ASCII and binary) and VTK
// XML PolyData .vtp (ASCII data arrays).
//
// Errors are std::runtime_error naming the file and the line (text formats) or
// the byte offset (binary STL), what is wrong and what to do. Not supported,
// with a message saying so: .vtp data arrays in binary or appended encoding
// (re-save with ASCII data arrays), legacy .vtk files, .obj materials (ignored).
// STL triangles repeat their corners; identical positions are merged into one
// vertex so that the mesh is connected.
#include <filesystem>
#include <string>
#include <string_view>

#include "io/mesh/Mesh.h"

namespace sinew::io {

/// By extension (.obj, .stl, .vtp; any case); throws for other extensions.
Mesh readMesh(const std::filesystem::path& path);

Mesh readObjMesh(const std::filesystem::path& path);
Mesh readStlMesh(const std::filesystem::path& path);
Mesh readVtpMesh(const std::filesystem::path& path);

/// The same from contents in memory; `source` names them in messages.
Mesh parseObjMesh(std::string_view text, const std::string& source);
Mesh parseStlMesh(std::string_view bytes, const std::string& source);
Mesh parseVtpMesh(std::string_view text, const std::string& source);

}  // namespace sinew::io
