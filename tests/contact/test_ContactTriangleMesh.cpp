// ContactTriangleMesh: face data, the signed distance against brute force and
// an analytic box distance, and the checks that reject malformed meshes.
#include <doctest/doctest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "contact/ContactTriangleMesh.h"
#include "tests/contact/ContactTestModels.h"

namespace sinew {
namespace {

std::string messageOf(const io::Mesh& mesh) {
  try {
    ContactTriangleMesh checked(mesh, "test.obj");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Signed distance to an axis-aligned cube of half side h (negative inside).
double boxSignedDistance(const Vec3& p, double h) {
  const Vec3 q = p.cwiseAbs() - Vec3::Constant(h);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST_CASE("ContactTriangleMesh: the tug-of-war block mesh is a closed 0.1 m cube") {
  const auto block =
      ContactTriangleMesh::fromFile(std::string(SINEW_TEST_DATA_DIR) + "/meshes/blockMesh.obj");
  CHECK(block->getNumFaces() == 192);
  CHECK(block->getVolume() == doctest::Approx(1e-3).epsilon(1e-12));
  CHECK(block->getSurfaceArea() == doctest::Approx(0.06).epsilon(1e-12));
  for (int f = 0; f < block->getNumFaces(); ++f) {
    // Outward: the normal points away from the centre on a cube centred at 0.
    CHECK(block->getFaceNormal(f).dot(block->getFaceCentroid(f)) > 0);
    for (int e = 0; e < 3; ++e) CHECK(block->getFaceNeighbor(f, e) >= 0);
  }
}

TEST_CASE("ContactTriangleMesh: signed distance equals brute force and the box distance") {
  for (int n : {4, 16}) {
    const ContactTriangleMesh cube(testing::gridCube(n, 0.1), "grid cube");
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-0.08, 0.08);
    int inside = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec3 p(coordinate(random), coordinate(random), coordinate(random));
      const auto fast = cube.findNearestPoint(p);
      const auto brute = cube.findNearestPointBruteForce(p);
      CHECK(std::abs(fast.signedDistance - brute.signedDistance) < 1e-14);
      CHECK(std::abs(fast.signedDistance - boxSignedDistance(p, 0.05)) < 1e-14);
      CHECK(std::abs((fast.p_MQ - p).norm() - std::abs(fast.signedDistance)) < 1e-14);
      inside += fast.signedDistance < 0;
    }
    CHECK(inside > 300);  // both signs exercised
  }
}

TEST_CASE("ContactTriangleMesh: a mesh with a hole is rejected naming the open edge") {
  io::Mesh mesh = testing::gridCube(2, 0.1);
  mesh.triangles.pop_back();
  const std::string message = messageOf(mesh);
  CHECK(message.find("test.obj") != std::string::npos);
  CHECK(message.find("not closed") != std::string::npos);
  CHECK(message.find("edge") != std::string::npos);
}

TEST_CASE("ContactTriangleMesh: a flipped face is rejected naming the faces") {
  io::Mesh mesh = testing::gridCube(2, 0.1);
  std::swap(mesh.triangles[5][1], mesh.triangles[5][2]);
  const std::string message = messageOf(mesh);
  CHECK(message.find("test.obj") != std::string::npos);
  CHECK(message.find("not consistently oriented") != std::string::npos);
  CHECK(message.find(" 5 ") != std::string::npos);
}

TEST_CASE("ContactTriangleMesh: inward normals and degenerate faces are rejected") {
  io::Mesh inward = testing::gridCube(2, 0.1);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  CHECK(messageOf(inward).find("oriented inward") != std::string::npos);
  io::Mesh degenerate = testing::gridCube(2, 0.1);
  degenerate.triangles[3][2] = degenerate.triangles[3][1];
  CHECK(messageOf(degenerate).find("face 3") != std::string::npos);
}

}  // namespace
}  // namespace sinew
