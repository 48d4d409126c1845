// STL, ASCII and binary (the format of 3D Systems' StereoLithography interface
// specification, 1989): binary is an 80-byte header, a little-endian uint32
// triangle count and 50 bytes per triangle (normal, three corners as float32,
// a uint16 attribute count).
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "io/mesh/MeshReadSupport.h"
#include "io/mesh/MeshReader.h"
#include "io/TextValues.h"

namespace sinew::io {
namespace {

using mesh_detail::failAtLine;
using mesh_detail::failAtOffset;

// Merges corners at identical positions into one vertex.
class VertexMerger {
 public:
  explicit VertexMerger(Mesh& mesh) : mesh_(mesh) {}
  int add(const Vec3& p) {
    const Key key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // + 0.0 turns -0 into +0
    const auto [it, inserted] = index_.try_emplace(key, mesh_.vertexCount());
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }

 private:
  using Key = std::array<double, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 0;
      for (double d : k) h = h * 1000003u ^ std::hash<std::uint64_t>()(std::bit_cast<std::uint64_t>(d));
      return h;
    }
  };
  Mesh& mesh_;
  std::unordered_map<Key, int, KeyHash> index_;
};

bool startsWithSolid(std::string_view bytes) {
  const std::size_t b = bytes.find_first_not_of(" \t\r\n");
  return b != std::string_view::npos && bytes.substr(b, 5) == "solid";
}

float readFloat(const char* p) {
  std::uint32_t bits = 0;
  for (int i = 3; i >= 0; --i) bits = bits << 8 | static_cast<unsigned char>(p[i]);
  return std::bit_cast<float>(bits);
}

std::uint32_t readUint32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(p[i]);
  return v;
}

Mesh parseBinaryStl(std::string_view bytes, const std::string& source) {
  constexpr std::size_t kHeader = 84, kTriangle = 50;
  const std::uint32_t count = readUint32(bytes.data() + 80);
  Mesh mesh;
  mesh.triangles.reserve(count);
  mesh.faceNormals.reserve(count);
  VertexMerger merger(mesh);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* p = bytes.data() + kHeader + t * kTriangle;
    auto vec = [&](int k) {
      return Vec3(readFloat(p + 12 * k), readFloat(p + 12 * k + 4), readFloat(p + 12 * k + 8));
    };
    for (int k = 0; k < 4; ++k)
      if (!vec(k).allFinite())
        failAtOffset(source, kHeader + t * kTriangle + 12 * k,
                     "triangle " + std::to_string(t) + " has a non-finite number; the file is "
                     "damaged or not a binary STL");
    mesh.faceNormals.push_back(vec(0));
    mesh.triangles.push_back({merger.add(vec(1)), merger.add(vec(2)), merger.add(vec(3))});
  }
  return mesh;
}

// ASCII STL: whitespace-separated tokens with their line numbers.
class StlTokens {
 public:
  StlTokens(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  std::string_view next() {
    while (pos_ < text_.size() && std::strchr(" \t\r\n\f\v", text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::strchr(" \t\r\n\f\v", text_[pos_])) ++pos_;
    return text_.substr(b, pos_ - b);
  }
  void expect(std::string_view word) {
    const std::string_view t = next();
    if (t != word)
      fail("got '" + std::string(t) + "', expected '" + std::string(word) + "'");
  }
  Vec3 vec3(std::string_view what) {
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const std::string_view t = next();
      const std::optional<double> d = tryParseDouble(t);
      if (!d || !std::isfinite(*d))
        fail("got '" + std::string(t) + "' in " + std::string(what) + ", expected a finite number");
      v[i] = *d;
    }
    return v;
  }
  /// The rest of the current line (a solid's name).
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  [[noreturn]] void fail(const std::string& what) const {
    failAtLine(source_, line_, what + "; check the ASCII STL layout (solid / facet normal / outer "
                                      "loop / 3 vertex lines / endloop / endfacet / endsolid)");
  }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

Mesh parseAsciiStl(std::string_view text, const std::string& source) {
  Mesh mesh;
  VertexMerger merger(mesh);
  StlTokens tokens(text, source);
  tokens.expect("solid");
  tokens.skipLine();
  for (;;) {
    const std::string_view word = tokens.next();
    if (word.empty()) break;  // tolerate a missing final endsolid
    if (word == "endsolid") {
      tokens.skipLine();
      const std::string_view again = tokens.next();
      if (again.empty()) break;
      if (again != "solid") tokens.fail("got '" + std::string(again) + "' after endsolid");
      tokens.skipLine();
      continue;
    }
    if (word != "facet") tokens.fail("got '" + std::string(word) + "', expected 'facet'");
    tokens.expect("normal");
    mesh.faceNormals.push_back(tokens.vec3("the facet normal"));
    tokens.expect("outer");
    tokens.expect("loop");
    std::array<int, 3> triangle{};
    for (int& corner : triangle) {
      tokens.expect("vertex");
      corner = merger.add(tokens.vec3("a vertex"));
    }
    tokens.expect("endloop");
    tokens.expect("endfacet");
    mesh.triangles.push_back(triangle);
  }
  return mesh;
}

}  // namespace

Mesh parseStlMesh(std::string_view bytes, const std::string& source) {
  Mesh mesh;
  const bool binarySized =
      bytes.size() >= 84 && bytes.size() == 84 + 50ull * readUint32(bytes.data() + 80);
  if (binarySized) {
    mesh = parseBinaryStl(bytes, source);  // binary even when the header starts with "solid"
  } else if (startsWithSolid(bytes)) {
    mesh = parseAsciiStl(bytes, source);
  } else if (bytes.size() >= 84) {
    failAtOffset(source, 80,
                 "binary STL header gives " + std::to_string(readUint32(bytes.data() + 80)) +
                     " triangles, which needs " +
                     std::to_string(84 + 50ull * readUint32(bytes.data() + 80)) +
                     " bytes, but the file has " + std::to_string(bytes.size()) +
                     "; the file is truncated or not an STL file");
  } else {
    failAtOffset(source, 0,
                 "the file has " + std::to_string(bytes.size()) +
                     " bytes and does not start with 'solid'; a binary STL needs at least 84 "
                     "bytes");
  }
  mesh_detail::checkMesh(mesh, source);
  return mesh;
}

}  // namespace sinew::io
