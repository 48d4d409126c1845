// sinew muscles: each muscle's lengths, pennation, force and moment arms at one
// configuration (the defaults, or --set values), muscles in static equilibrium at
// one activation; a plain-text report or CSV on stdout.
//
// A muscle spans a coordinate when its moment arm about it is nonzero,
// |r| > kSpanThreshold, at the configuration reported (r = -dL/dq: m, or m/rad).
// A muscle that spans none gets a CSV row with an empty coordinate and moment arm.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/sinew/Commands.h"
#include "apps/sinew/ModelFile.h"

namespace sinew::cli {
namespace {

constexpr double kSpanThreshold = 1e-12;
constexpr double kDegreesPerRadian = 180.0 / M_PI;

struct MomentArm {
  const model::Coordinate* coordinate;
  double value;
};

struct MuscleReport {
  const model::Muscle* muscle;
  double pathLength, fiberLength, tendonLength, pennationAngle, force;
  std::vector<MomentArm> momentArms;  ///< about the coordinates it spans, in model order
};

/// A coordinate's unit, and a moment arm's about it (m per unit of the coordinate).
const char* unitOf(const model::Coordinate& c) {
  switch (c.getMotionType()) {
    case model::MotionType::Rotational: return "rad";
    case model::MotionType::Translational: return "m";
    default: return "(coupled units)";
  }
}
const char* momentArmUnitOf(const model::Coordinate& c) {
  switch (c.getMotionType()) {
    case model::MotionType::Rotational: return "m";
    case model::MotionType::Translational: return "m/m";
    default: return "m per coordinate unit";
  }
}

std::string coordinateNames(const model::Model& m) {
  std::string names;
  for (int i = 0; i < m.getNumCoordinates(); ++i)
    names += (names.empty() ? "" : ", ") + m.getCoordinate(i).getName();
  return names.empty() ? "none" : names;
}

const model::Coordinate& findCoordinate(const model::Model& m, const std::string& name,
                                        const std::string& path) {
  for (int i = 0; i < m.getNumCoordinates(); ++i)
    if (m.getCoordinate(i).getName() == name) return m.getCoordinate(i);
  throw std::runtime_error(path + ": --set " + name + ": model '" + m.getName() +
                           "' has no coordinate '" + name + "'; its coordinates: " + coordinateNames(m));
}

/// Writes the --set values (then assembles the constraints, if any); warns about
/// values outside a coordinate's range or moved by the constraints.
void setCoordinates(const model::Model& m, const CommandLine& line, State& s, std::FILE* err) {
  const auto& values = line.muscles.coordinateValues;
  for (const auto& [name, value] : values) {
    const model::Coordinate& c = findCoordinate(m, name, line.modelPath);
    if (value < c.getRangeMin() || value > c.getRangeMax())
      std::fprintf(err, "sinew: warning: %s = %g is outside its range [%g, %g]\n", name.c_str(), value,
                   c.getRangeMin(), c.getRangeMax());
    try {
      c.setValue(s, value, false);
    } catch (const std::exception& e) {
      throw std::runtime_error(line.modelPath + ": --set " + name + ": " + e.what());
    }
  }
  if (values.empty() || m.getNumConstraints() == 0) return;
  m.assemble(s);
  for (const auto& [name, value] : values)
    if (const double now = findCoordinate(m, name, line.modelPath).getValue(s); std::abs(now - value) > 1e-9)
      std::fprintf(err, "sinew: warning: the model's constraints moved %s from %g to %g\n", name.c_str(),
                   value, now);
}

std::vector<MuscleReport> evaluate(const model::Model& m, const std::vector<const model::Muscle*>& muscles,
                                   const State& s) {
  std::vector<MuscleReport> reports;
  for (const model::Muscle* muscle : muscles) {
    MuscleReport r{muscle,
                   muscle->getLength(s),
                   muscle->getFiberLength(s),
                   muscle->getTendonLength(s),
                   muscle->getPennationAngle(s),
                   muscle->getTendonForce(s),
                   {}};
    for (int i = 0; i < m.getNumCoordinates(); ++i) {
      const model::Coordinate& c = m.getCoordinate(i);
      const double arm = muscle->computeMomentArm(s, c);
      if (std::abs(arm) > kSpanThreshold) r.momentArms.push_back({&c, arm});
    }
    reports.push_back(std::move(r));
  }
  return reports;
}

/// A CSV field, quoted when it holds a comma, quote or line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void printCsv(const std::vector<MuscleReport>& reports, std::FILE* out) {
  std::fprintf(out, "muscle,coordinate,moment_arm,path_length,fiber_length,tendon_length,pennation_angle,force\n");
  for (const MuscleReport& r : reports) {
    const std::string muscle = csvField(r.muscle->getName());
    auto row = [&](const std::string& coordinate, const std::string& arm) {
      std::fprintf(out, "%s,%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g\n", muscle.c_str(), coordinate.c_str(),
                   arm.c_str(), r.pathLength, r.fiberLength, r.tendonLength, r.pennationAngle, r.force);
    };
    if (r.momentArms.empty()) row("", "");
    for (const MomentArm& a : r.momentArms) {
      char arm[32];
      std::snprintf(arm, sizeof arm, "%.17g", a.value);
      row(csvField(a.coordinate->getName()), arm);
    }
  }
}

void printText(const model::Model& m, const CommandLine& line, const State& s,
               const std::vector<MuscleReport>& reports, std::FILE* out) {
  std::fprintf(out, "Muscles of %s (%s) in static equilibrium at activation %g\n", m.getName().c_str(),
               line.modelPath.c_str(), line.muscles.activation);
  std::fprintf(out, "Coordinates:");
  for (int i = 0; i < m.getNumCoordinates(); ++i) {
    const model::Coordinate& c = m.getCoordinate(i);
    std::fprintf(out, "%s %s = %.6g %s", i == 0 ? "" : ",", c.getName().c_str(), c.getValue(s), unitOf(c));
  }
  std::fprintf(out, "\n  %-20s %12s %12s %12s %12s %12s\n", "muscle", "path (m)", "fiber (m)", "tendon (m)",
               "pennation", "force (N)");
  for (const MuscleReport& r : reports) {
    std::fprintf(out, "  %-20s %12.6g %12.6g %12.6g %8.4g deg %12.6g\n", r.muscle->getName().c_str(), r.pathLength,
                 r.fiberLength, r.tendonLength, r.pennationAngle * kDegreesPerRadian, r.force);
    for (const MomentArm& a : r.momentArms) {
      std::fprintf(out, "      moment arm about %s: %.6g %s\n", a.coordinate->getName().c_str(), a.value,
                   momentArmUnitOf(*a.coordinate));
    }
    if (r.momentArms.empty()) std::fprintf(out, "      spans no coordinate\n");
  }
}

}  // namespace

void runMuscles(const CommandLine& line, std::FILE* out, std::FILE* err) {
  LoadedModel loaded = loadModel(line.modelPath);
  model::Model& m = loaded.model;
  for (const std::string& p : summarizePending(loaded.pending))
    std::fprintf(err, "sinew: warning: left out (awaits a later issue): %s\n", p.c_str());
  State s = initModel(loaded, line.modelPath);
  const std::vector<const model::Muscle*> muscles = musclesOf(m);
  if (muscles.empty())
    throw std::runtime_error(line.modelPath + ": model '" + m.getName() + "' has no muscles (that apply force)");
  setCoordinates(m, line, s, err);
  for (const model::Muscle* muscle : muscles) {
    muscle->setControl(s, line.muscles.activation);
    muscle->setActivation(s, line.muscles.activation);
  }
  try {
    model::equilibrateMuscles(m, s);
  } catch (const std::exception& e) {
    throw std::runtime_error(line.modelPath + ": " + e.what());
  }
  const std::vector<MuscleReport> reports = evaluate(m, muscles, s);
  if (line.muscles.csv)
    printCsv(reports, out);
  else
    printText(m, line, s, reports, out);
}

}  // namespace sinew::cli
