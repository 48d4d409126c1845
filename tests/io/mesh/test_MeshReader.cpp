#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numbers>

#include "io/mesh/MeshReader.h"
#include "tests/io/StorageTestFiles.h"

using namespace sinew;
using namespace sinew::io;

namespace {

std::filesystem::path meshData(const std::string& name) {
  return std::filesystem::path(SINEW_TEST_DATA_DIR) / "meshes" / name;
}

// Volume by the divergence theorem (Zhang & Chen 2001): sum of signed tetrahedra.
double signedVolume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

// Every edge is shared by exactly two triangles, in opposite directions.
bool isClosedAndOriented(const Mesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) return false;
  }
  return true;
}

// The unit right tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), outward faces.
const Vec3 kTet[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
const int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string asciiTetrahedron() {
  std::string s = "solid tet\n";
  for (const auto& f : kTetFaces) {
    const Vec3 n = (kTet[f[1]] - kTet[f[0]]).cross(kTet[f[2]] - kTet[f[0]]).normalized();
    s += "  facet normal " + std::to_string(n.x()) + " " + std::to_string(n.y()) + " " +
         std::to_string(n.z()) + "\n    outer loop\n";
    for (int i : f)
      s += "      vertex " + std::to_string(kTet[i].x()) + " " + std::to_string(kTet[i].y()) + " " +
           std::to_string(kTet[i].z()) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid tet\n";
}

std::string binaryTetrahedron(const std::string& header) {
  std::string s = header;
  s.resize(80, ' ');
  auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  auto putFloat = [&](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put32(bits);
  };
  put32(4);
  for (const auto& f : kTetFaces) {
    for (int k = 0; k < 3; ++k) putFloat(0.0f);  // normal (not checked by readers)
    for (int i : f)
      for (int k = 0; k < 3; ++k) putFloat(static_cast<float>(kTet[i][k]));
    s += std::string(2, '\0');
  }
  return s;
}

std::string errorOf(auto&& parse) {
  try {
    parse();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

void checkTetrahedron(const Mesh& m) {
  CHECK(m.vertexCount() == 4);  // corners merged
  CHECK(m.triangleCount() == 4);
  CHECK(isClosedAndOriented(m));
  CHECK(signedVolume(m) == doctest::Approx(1.0 / 6.0));
}

}  // namespace

TEST_CASE("STL: ASCII tetrahedron, corners merged, closed, volume 1/6, facet normals kept") {
  const Mesh m = parseStlMesh(asciiTetrahedron(), "tet.stl");
  checkTetrahedron(m);
  REQUIRE(m.faceNormals.size() == 4);
  CHECK(m.faceNormals[3].norm() == doctest::Approx(1.0));
}

TEST_CASE("STL: binary tetrahedron, even when its header starts with 'solid'") {
  checkTetrahedron(parseStlMesh(binaryTetrahedron("binary"), "tet.stl"));
  checkTetrahedron(parseStlMesh(binaryTetrahedron("solid but binary"), "tet.stl"));
  const test::TempDir dir;
  checkTetrahedron(readMesh(dir.write("tet.STL", binaryTetrahedron("x"))));
}

TEST_CASE("STL: malformed files name the line or the byte offset") {
  std::string truncated = binaryTetrahedron("x");
  truncated.resize(truncated.size() - 10);
  std::string m = errorOf([&] { parseStlMesh(truncated, "cut.stl"); });
  CHECK(m.find("cut.stl, byte offset 80") == 0);
  CHECK(m.find("gives 4 triangles") != std::string::npos);
  std::string bad = asciiTetrahedron();
  const std::size_t at = bad.find("vertex 1.000000");
  bad.replace(at, 15, "vertex one");
  const long line = 1 + std::count(bad.begin(), bad.begin() + static_cast<long>(at), '\n');
  m = errorOf([&] { parseStlMesh(bad, "bad.stl"); });
  CHECK(m.find("bad.stl, line " + std::to_string(line)) == 0);
  CHECK(m.find("'one'") != std::string::npos);
  m = errorOf([&] { parseStlMesh("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n", "short.stl"); });
  CHECK(m.find("short.stl, line 5") == 0);
  CHECK(m.find("expected 'vertex'") != std::string::npos);
  CHECK(errorOf([&] { parseStlMesh("solid x\nendsolid x\n", "empty.stl"); }).find("no triangles") !=
        std::string::npos);
}

TEST_CASE("OBJ: quads split into triangles, negative indices, per-vertex normals") {
  const std::string obj =
      "# a unit square in z = 0 and one triangle above it\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
      "f 1//1 2//1 3//1 4//1\n"
      "v 0 0 1\n"
      "f -1//1 -5//1 -4//1\n";
  const Mesh m = parseObjMesh(obj, "q.obj");
  CHECK(m.vertexCount() == 5);
  REQUIRE(m.triangleCount() == 3);
  CHECK(m.triangles[2] == std::array<int, 3>{4, 0, 1});
  REQUIRE(m.vertexNormals.size() == 5);
  CHECK(m.vertexNormals[2].z() == 1.0);
}

TEST_CASE("OBJ: malformed lines are named by number") {
  std::string m = errorOf([] { parseObjMesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "f.obj"); });
  CHECK(m.find("f.obj, line 4") == 0);
  CHECK(m.find("vertex index '4'; expected 1 to 3") != std::string::npos);
  m = errorOf([] { parseObjMesh("v 0 0\n", "v.obj"); });
  CHECK(m.find("v.obj, line 1: 'v' line has 2 values, expected 3 to 7") == 0);
  m = errorOf([] { parseObjMesh("v 0 0 0\nvx 1\n", "k.obj"); });
  CHECK(m.find("k.obj, line 2: unknown OBJ keyword 'vx'") == 0);
  m = errorOf([] { parseObjMesh("v 0 0 nan\n", "n.obj"); });
  CHECK(m.find("n.obj, line 1") == 0);
}

TEST_CASE("VTP: polygons as fans and strips, point normals, several pieces") {
  const std::string vtp = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="4" NumberOfPolys="1">
      <PointData Normals="N">
        <DataArray type="Float32" Name="N" NumberOfComponents="3" format="ascii">0 0 1 0 0 1 0 0 1 0 0 1</DataArray>
      </PointData>
      <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">
        0 0 0  1 0 0  1 1 0  0 1 0
      </DataArray></Points>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
      </Polys>
    </Piece>
    <Piece NumberOfPoints="4" NumberOfStrips="1">
      <PointData Normals="N">
        <DataArray type="Float32" Name="N" NumberOfComponents="3" format="ascii">0 0 1 0 0 1 0 0 1 0 0 1</DataArray>
      </PointData>
      <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 1 1 0 1 0 1 1 1 1 1</DataArray></Points>
      <Strips>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
      </Strips>
    </Piece>
  </PolyData>
</VTKFile>
)";
  const Mesh m = parseVtpMesh(vtp, "s.vtp");
  CHECK(m.vertexCount() == 8);
  REQUIRE(m.triangleCount() == 4);
  CHECK(m.triangles[0] == std::array<int, 3>{0, 1, 2});
  CHECK(m.triangles[1] == std::array<int, 3>{0, 2, 3});
  CHECK(m.triangles[2] == std::array<int, 3>{4, 5, 6});
  CHECK(m.triangles[3] == std::array<int, 3>{6, 5, 7});  // strip: every second one flipped
  CHECK(m.vertexNormals.size() == 8);
  // Both squares face +z: their signed areas agree.
  for (const auto& t : m.triangles)
    CHECK((m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).z() > 0);
}

TEST_CASE("VTP: binary or appended data and bad counts are clear errors") {
  const std::string appended =
      "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"1\" NumberOfPolys=\"0\">\n"
      "<Points><DataArray NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points>"
      "</Piece></PolyData></VTKFile>";
  std::string m = errorOf([&] { parseVtpMesh(appended, "a.vtp"); });
  CHECK(m.find("a.vtp, line 2") == 0);
  CHECK(m.find("format=\"appended\", which is not supported") != std::string::npos);
  CHECK(m.find("ASCII") != std::string::npos);
  m = errorOf([] { parseVtpMesh("<VTKFile type=\"UnstructuredGrid\"/>", "u.vtp"); });
  CHECK(m.find("only VTK XML PolyData") != std::string::npos);
  const std::string badPoint =
      "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
      "<Points><DataArray NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points>\n"
      "<Polys><DataArray Name=\"connectivity\" format=\"ascii\">0 1 7</DataArray>"
      "<DataArray Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>"
      "</Piece></PolyData></VTKFile>";
  m = errorOf([&] { parseVtpMesh(badPoint, "p.vtp"); });
  CHECK(m.find("p.vtp, line 3") == 0);
  CHECK(m.find("refers to point 7; expected an index 0 to 2") != std::string::npos);
  m = errorOf([] { parseVtpMesh("<VTKFile type=\"PolyData\"><PolyData>", "x.vtp"); });
  CHECK(m.find("malformed XML") != std::string::npos);
}

TEST_CASE("Meshes from OpenSim: cube.obj and sphere.obj are closed, with the right volumes") {
  const Mesh cube = readMesh(meshData("cube.obj"));
  CHECK(cube.vertexCount() == 8);
  CHECK(cube.triangleCount() == 12);
  CHECK(isClosedAndOriented(cube));
  double side = 0;
  for (const Vec3& v : cube.vertices) side = std::max(side, 2 * v.cwiseAbs().maxCoeff());
  CHECK(std::abs(signedVolume(cube)) == doctest::Approx(side * side * side));

  const Mesh sphere = readMesh(meshData("sphere.obj"));
  CHECK(isClosedAndOriented(sphere));
  CHECK(sphere.vertexCount() - 3 * sphere.triangleCount() / 2 + sphere.triangleCount() == 2);  // V-E+F
  double r = 0;
  for (const Vec3& v : sphere.vertices) r += v.norm() / sphere.vertexCount();
  // An inscribed polyhedron has a little less volume than its sphere.
  const double ball = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(std::abs(signedVolume(sphere)) < ball);
  CHECK(std::abs(signedVolume(sphere)) > 0.95 * ball);
  REQUIRE(sphere.vertexNormals.size() == sphere.vertices.size());
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i)  // a sphere's normal is radial
    CHECK(sphere.vertexNormals[i].normalized().dot(sphere.vertices[i].normalized()) ==
          doctest::Approx(1.0).epsilon(0.05));
}

TEST_CASE("Meshes from OpenSim: block.vtp is a closed box with unit normals; ground.vtp reads") {
  const Mesh block = readMesh(meshData("block.vtp"));
  CHECK(block.vertexCount() == 24);
  CHECK(block.triangleCount() == 12);
  REQUIRE(block.vertexNormals.size() == 24);
  for (const Vec3& n : block.vertexNormals) CHECK(n.norm() == doctest::Approx(1.0));
  CHECK(std::abs(signedVolume(block)) == doctest::Approx(0.1 * 0.1 * 0.1).epsilon(1e-6));
  const Mesh ground = readMesh(meshData("ground.vtp"));
  CHECK(ground.triangleCount() > 0);
  CHECK_THROWS_WITH_AS(readMesh(meshData("block.ply")), doctest::Contains("expected .obj, .stl or .vtp"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(readMesh(meshData("missing.obj")), doctest::Contains("cannot open"),
                       std::runtime_error);
}
