// Wavefront .obj through tinyobjloader (Debian's libtinyobjloader, double
// precision build). tinyobjloader skips what it cannot read, so a first pass
// checks every line and reports the first bad one by number.
#include <tiny_obj_loader.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "io/mesh/MeshReadSupport.h"
#include "io/mesh/MeshReader.h"
#include "io/TextValues.h"

namespace sinew::io {
namespace {

using mesh_detail::failAtLine;

// Keywords tinyobjloader reads or that describe what a triangle mesh ignores.
bool isIgnoredKeyword(std::string_view k) {
  static constexpr std::string_view kIgnored[] = {
      "o",    "g",    "s",    "usemtl", "mtllib", "l",        "p",        "vp",   "cstype",
      "deg",  "bmat", "step", "curv",   "curv2",  "surf",     "parm",     "trim", "hole",
      "scrv", "sp",   "end",  "con",    "mg",     "maplib",   "usemap",   "lod",  "bevel",
      "c_interp", "d_interp", "shadow_obj", "trace_obj", "ctech", "stech", "t"};
  for (std::string_view i : kIgnored)
    if (k == i) return true;
  return false;
}

struct ObjCounts {
  long long vertices = 0, normals = 0, texcoords = 0;
};

// "v", "v/t", "v//n", "v/t/n": 1-based indices, negative ones count back.
void checkFaceReference(std::string_view ref, const ObjCounts& counts, const std::string& source,
                        int line) {
  const long long limits[3] = {counts.vertices, counts.texcoords, counts.normals};
  const char* names[3] = {"vertex", "texture coordinate", "normal"};
  std::size_t b = 0;
  for (int part = 0; part < 3 && b <= ref.size(); ++part) {
    std::size_t e = ref.find('/', b);
    if (e == std::string_view::npos) e = ref.size();
    const std::string_view field = ref.substr(b, e - b);
    b = e + 1;
    if (field.empty() && part > 0) continue;
    const std::optional<long long> i = tryParseInteger(field);
    if (!i || *i == 0 || *i > limits[part] || -*i > limits[part])
      failAtLine(source, line,
                 "face reference '" + std::string(ref) + "' has " + names[part] + " index '" +
                     std::string(field) + "'; expected 1 to " + std::to_string(limits[part]) +
                     " (or -1 to -" + std::to_string(limits[part]) + ") at this point of the file");
    if (e == ref.size()) break;
  }
}

void checkObjLines(std::string_view text, const std::string& source) {
  ObjCounts counts;
  std::vector<std::string_view> tokens;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (const std::size_t hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    tokens.clear();
    forEachToken(l, [&](std::string_view t) { tokens.push_back(t); });
    if (tokens.empty()) continue;
    const std::string_view key = tokens[0];
    const std::size_t n = tokens.size() - 1;
    auto numbers = [&](std::size_t minCount, std::size_t maxCount, const char* what) {
      if (n < minCount || n > maxCount) {
        std::string message = "'";
        message.append(key);
        message += "' line has " + std::to_string(n);
        message += " values, expected " + std::to_string(minCount);
        if (maxCount > minCount) message += " to " + std::to_string(maxCount);
        message += std::string(" (") + what + ")";
        failAtLine(source, line, message);
      }
      for (std::size_t i = 1; i <= n; ++i) {
        const std::optional<double> d = tryParseDouble(tokens[i]);
        if (!d || !std::isfinite(*d))
          failAtLine(source, line,
                     "got '" + std::string(tokens[i]) + "' in a '" + std::string(key) +
                         "' line, expected a finite number");
      }
    };
    if (key == "v") {
      numbers(3, 7, "x y z, optionally w or r g b");
      ++counts.vertices;
    } else if (key == "vn") {
      numbers(3, 3, "nx ny nz");
      ++counts.normals;
    } else if (key == "vt") {
      numbers(1, 3, "u, v, w");
      ++counts.texcoords;
    } else if (key == "f") {
      if (n < 3)
        failAtLine(source, line,
                   "face has " + std::to_string(n) + " corners, expected at least 3");
      for (std::size_t i = 1; i <= n; ++i) checkFaceReference(tokens[i], counts, source, line);
    } else if (!isIgnoredKeyword(key)) {
      failAtLine(source, line,
                 "unknown OBJ keyword '" + std::string(key) +
                     "'; expected v, vn, vt, f, o, g, s, usemtl, mtllib or a # comment");
    }
  }
}

// Per-vertex normals when every corner of a vertex names the same normal.
std::vector<Vec3> vertexNormals(const tinyobj::attrib_t& attrib,
                                const std::vector<tinyobj::index_t>& corners, int vertexCount) {
  std::vector<int> normalOf(static_cast<std::size_t>(vertexCount), -1);
  for (const tinyobj::index_t& c : corners) {
    if (c.normal_index < 0) return {};
    int& n = normalOf[static_cast<std::size_t>(c.vertex_index)];
    if (n >= 0 && n != c.normal_index) return {};
    n = c.normal_index;
  }
  std::vector<Vec3> out(static_cast<std::size_t>(vertexCount), Vec3::Zero());
  for (int v = 0; v < vertexCount; ++v) {
    const int n = normalOf[static_cast<std::size_t>(v)];
    if (n < 0) return {};  // a vertex no face uses: no normal to give it
    const double* p = attrib.normals.data() + 3 * n;
    out[static_cast<std::size_t>(v)] = Vec3(p[0], p[1], p[2]);
  }
  return out;
}

}  // namespace

Mesh parseObjMesh(std::string_view text, const std::string& source) {
  checkObjLines(text, source);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(std::string(text), std::string(), config))
    failAtLine(source, 0, "tinyobjloader could not read the file: " + reader.Error());

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  Mesh mesh;
  const int vertexCount = static_cast<int>(attrib.vertices.size() / 3);
  mesh.vertices.reserve(static_cast<std::size_t>(vertexCount));
  for (int v = 0; v < vertexCount; ++v) {
    const double* p = attrib.vertices.data() + 3 * v;
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<tinyobj::index_t> corners;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
      mesh.triangles.push_back({idx[i].vertex_index, idx[i + 1].vertex_index, idx[i + 2].vertex_index});
    corners.insert(corners.end(), idx.begin(), idx.end());
  }
  mesh.vertexNormals = vertexNormals(attrib, corners, vertexCount);
  mesh_detail::checkMesh(mesh, source);
  return mesh;
}

}  // namespace sinew::io
