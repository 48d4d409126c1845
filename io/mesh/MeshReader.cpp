#include "io/mesh/MeshReader.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "io/mesh/MeshReadSupport.h"

namespace sinew::io {
namespace mesh_detail {

void failAtLine(const std::string& source, int line, const std::string& what) {
  if (line > 0) throw std::runtime_error(source + ", line " + std::to_string(line) + ": " + what);
  throw std::runtime_error(source + ": " + what);
}

void failAtOffset(const std::string& source, std::size_t offset, const std::string& what) {
  throw std::runtime_error(source + ", byte offset " + std::to_string(offset) + ": " + what);
}

std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path.string() +
                             ": cannot open the mesh file; check that the path exists and is "
                             "readable (OpenSim looks for meshes next to the model and in its "
                             "Geometry folder)");
  in.seekg(0, std::ios::end);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

void checkMesh(const Mesh& mesh, const std::string& source) {
  if (mesh.triangles.empty())
    failAtLine(source, 0, "the mesh has no triangles; expected at least one face");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      failAtLine(source, 0, "vertex " + std::to_string(v) + " has a non-finite coordinate");
  const int n = mesh.vertexCount();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int i : mesh.triangles[t])
      if (i < 0 || i >= n)
        failAtLine(source, 0,
                   "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(i) +
                       "; expected 0 to " + std::to_string(n - 1));
  if (!mesh.vertexNormals.empty() && mesh.vertexNormals.size() != mesh.vertices.size())
    failAtLine(source, 0,
               "got " + std::to_string(mesh.vertexNormals.size()) + " vertex normals, expected " +
                   std::to_string(mesh.vertices.size()) + " (one per vertex)");
  if (!mesh.faceNormals.empty() && mesh.faceNormals.size() != mesh.triangles.size())
    failAtLine(source, 0,
               "got " + std::to_string(mesh.faceNormals.size()) + " face normals, expected " +
                   std::to_string(mesh.triangles.size()) + " (one per triangle)");
}

}  // namespace mesh_detail

Mesh readMesh(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return readObjMesh(path);
  if (ext == ".stl") return readStlMesh(path);
  if (ext == ".vtp") return readVtpMesh(path);
  throw std::runtime_error(path.string() + ": unsupported mesh extension '" + ext +
                           "'; expected .obj, .stl or .vtp");
}

Mesh readObjMesh(const std::filesystem::path& path) {
  return parseObjMesh(mesh_detail::readWholeFile(path), path.string());
}
Mesh readStlMesh(const std::filesystem::path& path) {
  return parseStlMesh(mesh_detail::readWholeFile(path), path.string());
}
Mesh readVtpMesh(const std::filesystem::path& path) {
  return parseVtpMesh(mesh_detail::readWholeFile(path), path.string());
}

}  // namespace sinew::io
