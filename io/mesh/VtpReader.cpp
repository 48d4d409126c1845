// VTK XML PolyData (.vtp, "VTK File Formats", Kitware, VTK User's Guide ch. 19):
// <VTKFile type="PolyData"><PolyData><Piece NumberOfPoints= NumberOfPolys=>
// with <Points><DataArray NumberOfComponents="3">, <Polys> (and <Strips>)
// holding "connectivity" and "offsets" arrays, and optional point normals in
// <PointData>. Only format="ascii" data arrays are read.
#include <tinyxml2.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "io/mesh/MeshReadSupport.h"
#include "io/mesh/MeshReader.h"
#include "io/TextValues.h"

namespace sinew::io {
namespace {

using mesh_detail::failAtLine;
using tinyxml2::XMLElement;

const XMLElement* findArray(const XMLElement* parent, std::string_view name) {
  if (!parent) return nullptr;
  for (const XMLElement* a = parent->FirstChildElement("DataArray"); a;
       a = a->NextSiblingElement("DataArray")) {
    const char* n = a->Attribute("Name");
    if (n && name == n) return a;
  }
  return nullptr;
}

// The numbers of an ASCII DataArray; a bad token is reported at its own line.
std::vector<double> readArray(const XMLElement& array, const std::string& source) {
  const char* format = array.Attribute("format");
  if (format && std::strcmp(format, "ascii") != 0)
    failAtLine(source, array.GetLineNum(),
               std::string("DataArray '") + (array.Attribute("Name") ? array.Attribute("Name") : "") +
                   "' uses format=\"" + format +
                   "\", which is not supported (only ASCII data arrays are read); re-save the "
                   "file with ASCII data, e.g. ParaView's Save Data with Data Mode 'Ascii'");
  std::vector<double> values;
  const char* text = array.GetText();
  if (!text) return values;
  const std::string_view s(text);
  int line = array.GetLineNum();
  std::size_t pos = 0;
  while (pos < s.size()) {
    if (std::strchr(" \t\r\n\f\v", s[pos])) {
      if (s[pos] == '\n') ++line;
      ++pos;
      continue;
    }
    const std::size_t b = pos;
    while (pos < s.size() && !std::strchr(" \t\r\n\f\v", s[pos])) ++pos;
    const std::optional<double> v = tryParseDouble(s.substr(b, pos - b));
    if (!v || !std::isfinite(*v))
      failAtLine(source, line,
                 "got '" + std::string(s.substr(b, pos - b)) +
                     "' in a DataArray, expected a finite number");
    values.push_back(*v);
  }
  return values;
}

int countAttribute(const XMLElement& piece, const char* name, const std::string& source) {
  const int n = piece.IntAttribute(name, 0);
  if (n < 0)
    failAtLine(source, piece.GetLineNum(),
               std::string("Piece ") + name + " is " + std::to_string(n) + ", expected >= 0");
  return n;
}

struct Cells {
  std::vector<double> connectivity, offsets;
  int line = 0;
};

std::optional<Cells> readCells(const XMLElement* cellsElement, int expectedCount,
                               const char* what, const std::string& source) {
  if (!cellsElement || expectedCount == 0) return std::nullopt;
  const XMLElement* connectivity = findArray(cellsElement, "connectivity");
  const XMLElement* offsets = findArray(cellsElement, "offsets");
  if (!connectivity || !offsets)
    failAtLine(source, cellsElement->GetLineNum(),
               std::string("<") + what + "> lacks its 'connectivity' or 'offsets' DataArray");
  Cells cells{readArray(*connectivity, source), readArray(*offsets, source),
              cellsElement->GetLineNum()};
  if (static_cast<int>(cells.offsets.size()) != expectedCount)
    failAtLine(source, offsets->GetLineNum(),
               "got " + std::to_string(cells.offsets.size()) + " offsets, expected " +
                   std::to_string(expectedCount) + " (the Piece's NumberOf" + what + ")");
  double previous = 0;
  for (double o : cells.offsets) {
    if (o < previous || o != std::floor(o) || o > static_cast<double>(cells.connectivity.size()))
      failAtLine(source, offsets->GetLineNum(),
                 "offset " + formatDouble(o) + " is not an increasing index within the " +
                     std::to_string(cells.connectivity.size()) + " connectivity values");
    previous = o;
  }
  return cells;
}

// Appends the triangles of one piece's polygons (fans) or strips.
void addTriangles(const Cells& cells, bool strips, int firstVertex, int pointCount, Mesh& mesh,
                  const std::string& source) {
  std::size_t begin = 0;
  for (std::size_t c = 0; c < cells.offsets.size(); ++c) {
    const std::size_t end = static_cast<std::size_t>(cells.offsets[c]);
    std::vector<int> v;
    for (std::size_t k = begin; k < end; ++k) {
      const double i = cells.connectivity[k];
      if (i < 0 || i >= pointCount || i != std::floor(i))
        failAtLine(source, cells.line,
                   "cell " + std::to_string(c) + " refers to point " + formatDouble(i) +
                       "; expected an index 0 to " + std::to_string(pointCount - 1));
      v.push_back(firstVertex + static_cast<int>(i));
    }
    begin = end;
    if (v.size() < 3)
      failAtLine(source, cells.line,
                 "cell " + std::to_string(c) + " has " + std::to_string(v.size()) +
                     " points, expected at least 3");
    for (std::size_t k = 2; k < v.size(); ++k) {
      if (!strips) mesh.triangles.push_back({v[0], v[k - 1], v[k]});
      else if (k % 2 == 0) mesh.triangles.push_back({v[k - 2], v[k - 1], v[k]});
      else mesh.triangles.push_back({v[k - 1], v[k - 2], v[k]});
    }
  }
}

const XMLElement* pointNormals(const XMLElement& piece) {
  const XMLElement* pointData = piece.FirstChildElement("PointData");
  if (!pointData) return nullptr;
  const char* name = pointData->Attribute("Normals");
  return findArray(pointData, name ? name : "Normals");
}

void readPiece(const XMLElement& piece, Mesh& mesh, bool& allHaveNormals,
               const std::string& source) {
  const int pointCount = countAttribute(piece, "NumberOfPoints", source);
  const XMLElement* pointsElement = piece.FirstChildElement("Points");
  const XMLElement* pointsArray =
      pointsElement ? pointsElement->FirstChildElement("DataArray") : nullptr;
  if (!pointsArray)
    failAtLine(source, piece.GetLineNum(), "the Piece has no <Points><DataArray>");
  const std::vector<double> points = readArray(*pointsArray, source);
  if (pointsArray->IntAttribute("NumberOfComponents", 1) != 3 ||
      static_cast<int>(points.size()) != 3 * pointCount)
    failAtLine(source, pointsArray->GetLineNum(),
               "the Points DataArray has " + std::to_string(points.size()) +
                   " values, expected 3 components x " + std::to_string(pointCount) + " points");
  const int firstVertex = mesh.vertexCount();
  for (int p = 0; p < pointCount; ++p)
    mesh.vertices.emplace_back(points[3 * p], points[3 * p + 1], points[3 * p + 2]);

  const XMLElement* normalsArray = pointNormals(piece);
  if (normalsArray) {
    const std::vector<double> n = readArray(*normalsArray, source);
    if (static_cast<int>(n.size()) != 3 * pointCount)
      failAtLine(source, normalsArray->GetLineNum(),
                 "the point Normals have " + std::to_string(n.size()) + " values, expected " +
                     std::to_string(3 * pointCount));
    for (int p = 0; p < pointCount; ++p)
      mesh.vertexNormals.emplace_back(n[3 * p], n[3 * p + 1], n[3 * p + 2]);
  } else {
    allHaveNormals = false;
  }
  if (auto polys = readCells(piece.FirstChildElement("Polys"),
                             countAttribute(piece, "NumberOfPolys", source), "Polys", source))
    addTriangles(*polys, false, firstVertex, pointCount, mesh, source);
  if (auto strips = readCells(piece.FirstChildElement("Strips"),
                              countAttribute(piece, "NumberOfStrips", source), "Strips", source))
    addTriangles(*strips, true, firstVertex, pointCount, mesh, source);
}

}  // namespace

Mesh parseVtpMesh(std::string_view text, const std::string& source) {
  tinyxml2::XMLDocument dom;
  if (dom.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    failAtLine(source, dom.ErrorLineNum(), std::string("malformed XML: ") + dom.ErrorStr());
  const XMLElement* root = dom.RootElement();
  const char* type = root ? root->Attribute("type") : nullptr;
  if (!root || std::strcmp(root->Name(), "VTKFile") != 0 || !type ||
      std::strcmp(type, "PolyData") != 0)
    failAtLine(source, root ? root->GetLineNum() : 1,
               std::string("expected <VTKFile type=\"PolyData\">, got <") +
                   (root ? root->Name() : "") + (type ? std::string(" type=\"") + type + "\"" : "") +
                   ">; only VTK XML PolyData (.vtp) is read");
  const XMLElement* polyData = root->FirstChildElement("PolyData");
  if (!polyData || !polyData->FirstChildElement("Piece"))
    failAtLine(source, root->GetLineNum(), "the file has no <PolyData><Piece>");
  Mesh mesh;
  bool allHaveNormals = true;
  for (const XMLElement* piece = polyData->FirstChildElement("Piece"); piece;
       piece = piece->NextSiblingElement("Piece"))
    readPiece(*piece, mesh, allHaveNormals, source);
  if (!allHaveNormals) mesh.vertexNormals.clear();
  mesh_detail::checkMesh(mesh, source);
  return mesh;
}

}  // namespace sinew::io
