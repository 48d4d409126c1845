#pragma once
// A triangle mesh read from a geometry file (.obj, .stl, .vtp): the value type
// that contact geometry and display code take from io/.
//
//   vertices       positions in the file's units (OpenSim meshes are in m)
//   triangles      vertex indices, counter-clockwise seen from outside as
//                  written by the file; polygons are split into fans
//   vertexNormals  one per vertex when the file gives them per vertex, else empty
//   faceNormals    one per triangle when the file gives them per face (STL), else empty
#include <array>
#include <vector>

#include "engine/spatial/Spatial.h"

namespace sinew::io {

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec3> vertexNormals;
  std::vector<Vec3> faceNormals;

  int vertexCount() const { return static_cast<int>(vertices.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }
};

}  // namespace sinew::io
