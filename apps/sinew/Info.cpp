// sinew info: what a model contains, as a plain-text report on stdout.
#include <cstdio>
#include <string>

#include "apps/sinew/Commands.h"
#include "apps/sinew/ModelFile.h"

namespace sinew::cli {
namespace {

void printBodies(const model::Model& m, std::FILE* out) {
  std::fprintf(out, "Bodies (%d):\n", m.getNumBodies());
  for (int i = 0; i < m.getNumBodies(); ++i) {
    const model::Body& b = m.getBody(i);
    const Vec3& c = b.getMassCenter();
    std::fprintf(out, "  %-24s mass %-10.6g mass center (%.6g, %.6g, %.6g)\n", b.getName().c_str(),
                 b.getMass(), c.x(), c.y(), c.z());
  }
}

void printJoints(const model::Model& m, std::FILE* out) {
  std::fprintf(out, "Joints (%d):\n", m.getNumJoints());
  for (int i = 0; i < m.getNumJoints(); ++i) {
    const model::Joint& j = m.getJoint(i);
    std::fprintf(out, "  %-24s %-16s %s -> %s\n", j.getName().c_str(), j.typeName(),
                 j.getParentFramePath().c_str(), j.getChildFramePath().c_str());
  }
}

void printCoordinates(const model::Model& m, std::FILE* out) {
  std::fprintf(out, "Coordinates (%d):\n", m.getNumCoordinates());
  for (int i = 0; i < m.getNumCoordinates(); ++i) {
    const model::Coordinate& c = m.getCoordinate(i);
    std::string flags;
    if (c.getDefaultLocked()) flags += " locked";
    if (c.getDefaultClamped()) flags += " clamped";
    if (c.getDefaultIsPrescribed()) flags += " prescribed";
    std::fprintf(out, "  %-24s %-14s default %-10.6g range [%.6g, %.6g]%s\n", c.getName().c_str(),
                 model::motionTypeName(c.getMotionType()), c.getDefaultValue(), c.getRangeMin(),
                 c.getRangeMax(), flags.c_str());
  }
}

void printForcesAndConstraints(const model::Model& m, std::FILE* out) {
  std::fprintf(out, "Forces (%d):\n", m.getNumForces());
  for (int i = 0; i < m.getNumForces(); ++i)
    std::fprintf(out, "  %-24s %s\n", m.getForce(i).getName().c_str(), m.getForce(i).typeName());
  std::fprintf(out, "Constraints (%d):\n", m.getNumConstraints());
  for (int i = 0; i < m.getNumConstraints(); ++i)
    std::fprintf(out, "  %-24s %s\n", m.getConstraint(i).getName().c_str(),
                 m.getConstraint(i).typeName());
  if (m.getNumContactGeometries() == 0) return;
  std::fprintf(out, "Contact geometry (%d):\n", m.getNumContactGeometries());
  for (int i = 0; i < m.getNumContactGeometries(); ++i) {
    const model::ContactGeometry& g = m.getContactGeometry(i);
    std::string detail;
    if (const auto* mesh = dynamic_cast<const model::ContactMesh*>(&g)) detail = " " + mesh->getFilename();
    if (const auto* sphere = dynamic_cast<const model::ContactSphere*>(&g)) {
      char radius[48];
      std::snprintf(radius, sizeof radius, " radius %g", sphere->getRadius());
      detail = radius;
    }
    std::fprintf(out, "  %-24s %s on %s%s\n", g.getName().c_str(), g.typeName(), g.getFramePath().c_str(),
                 detail.c_str());
  }
}

double totalMass(const model::Model& m) {
  double mass = 0;
  for (int i = 0; i < m.getNumBodies(); ++i) mass += m.getBody(i).getMass();
  return mass;
}

void printList(const char* title, const std::vector<std::string>& items, std::FILE* out) {
  if (items.empty()) return;
  std::fprintf(out, "%s (%zu):\n", title, items.size());
  for (const std::string& item : items) std::fprintf(out, "  %s\n", item.c_str());
}

}  // namespace

void runInfo(const CommandLine& line, std::FILE* out, std::FILE* /*err*/) {
  LoadedModel loaded = loadModel(line.modelPath);
  model::Model& m = loaded.model;
  // Building checks the model (sockets, joint graph, masses) and gives the counts.
  const State s = initModel(loaded, line.modelPath);
  std::fprintf(out, "Model: %s (%s)\n", m.getName().c_str(), line.modelPath.c_str());
  printBodies(m, out);
  printJoints(m, out);
  printCoordinates(m, out);
  printForcesAndConstraints(m, out);
  std::fprintf(out, "Degrees of freedom: %d (q: %d, u: %d, auxiliary states: %d)\n",
               m.getNumCoordinates(), s.nq(), s.nu(), s.nz());
  std::fprintf(out, "Total mass: %.6g kg\n", totalMass(m));
  printList("Not simulated yet (awaiting later issues)", summarizePending(loaded.pending), out);
  printList("Warnings", loaded.warnings, out);
  printList("Model warnings", m.getWarnings(), out);
}

}  // namespace sinew::cli
