#pragma once
// Shared by the contact tests and bench/bench_contact.cpp: grid-meshed cubes and
// free bodies carrying them.
#include <array>
#include <cmath>
#include <map>

#include "engine/system/System.h"
#include "engine/tree/mobilizers/FreeMobilizer.h"
#include "io/mesh/Mesh.h"

namespace sinew::testing {

/// A cube of side `side` centred on the origin, each face an n x n grid of
/// squares split into two triangles (12 n^2 triangles), oriented outward.
inline io::Mesh gridCube(int n, double side) {
  io::Mesh mesh;
  std::map<std::array<long long, 3>, int> index;
  auto vertex = [&](const Vec3& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9),
                                       std::llround(p.z() * 1e9)};
    const auto [it, inserted] = index.emplace(key, mesh.vertexCount());
    if (inserted) mesh.vertices.push_back(p);
    return it->second;
  };
  const double h = side / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      auto point = [&](int i, int j) {
        Vec3 p;
        p[axis] = sign * h;
        p[a1] = -h + side * i / n;
        p[a2] = -h + side * j / n;
        return p;
      };
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const Vec3 p00 = point(i, j), p10 = point(i + 1, j), p11 = point(i + 1, j + 1),
                     p01 = point(i, j + 1);
          const bool outward = (p10 - p00).cross(p11 - p00)[axis] * sign > 0;
          const int v00 = vertex(p00), v10 = vertex(p10), v11 = vertex(p11), v01 = vertex(p01);
          if (outward) {
            mesh.triangles.push_back({v00, v10, v11});
            mesh.triangles.push_back({v00, v11, v01});
          } else {
            mesh.triangles.push_back({v00, v11, v10});
            mesh.triangles.push_back({v00, v01, v11});
          }
        }
      }
    }
  }
  return mesh;
}

/// A free body (quaternion) of mass m with a solid-box inertia, child of ground.
inline BodyIndex addFreeBox(System& system, const std::string& name, double mass, double side) {
  return system.updTree().addBody(
      name, kGround, Transform(), FreeMobilizer{}, Transform(),
      MassProperties(mass, Vec3::Zero(), Inertia::solidBox(mass, Vec3::Constant(side / 2))));
}

/// Sets a free body's pose and velocity (q = [quaternion, p], u = [w, v], in G).
inline void setFreePose(const System& system, State& s, BodyIndex b, const Rotation& R_GB,
                        const Vec3& p_GB, const Vec3& w = Vec3::Zero(),
                        const Vec3& v = Vec3::Zero()) {
  const Body& body = system.getTree().getBody(b);
  const Quaternion quat = R_GB.toQuaternion();
  Vector& q = s.updQ();  // in place: nothing allocates (the benchmarks call this)
  q.segment<4>(body.qStart) = quat;
  q.segment<3>(body.qStart + 4) = p_GB;
  Vector& u = s.updU();
  u.segment<3>(body.uStart) = w;
  u.segment<3>(body.uStart + 3) = v;
}

/// The floor as OpenSim's examples place it: a half-space on ground rotated
/// -90 degrees about z, so that its inside (x_H > 0) is y < 0.
inline Transform floorFrame() {
  return Transform(Rotation::aboutAxis(Axis::Z, -kPi / 2), Vec3::Zero());
}

}  // namespace sinew::testing
