#include "model/analyses/MuscleAnalysis.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "model/Model.h"
#include "model/Muscles.h"

namespace sinew::model {
namespace {

/// What one muscle's columns are computed from at one State.
struct MuscleSample {
  const Thelen2003Result& r;
  double length, lengtheningSpeed;  ///< of the path
};

struct Quantity {
  const char* name;
  bool angular;  ///< in degrees when in_degrees
  double (*value)(const MuscleSample&);
};

// OpenSim's tables in OpenSim's order (powers: OpenSim's Muscle power conventions).
constexpr Quantity kQuantities[] = {
    {"PennationAngle", true, [](const MuscleSample& m) { return m.r.pennationAngle; }},
    {"Length", false, [](const MuscleSample& m) { return m.length; }},
    {"FiberLength", false, [](const MuscleSample& m) { return m.r.fiberLength; }},
    {"NormalizedFiberLength", false, [](const MuscleSample& m) { return m.r.normalizedFiberLength; }},
    {"TendonLength", false, [](const MuscleSample& m) { return m.r.tendonLength; }},
    {"FiberVelocity", false, [](const MuscleSample& m) { return m.r.fiberVelocity; }},
    {"NormFiberVelocity", false, [](const MuscleSample& m) { return m.r.normalizedFiberVelocity; }},
    {"PennationAngularVelocity", true, [](const MuscleSample& m) { return m.r.pennationAngularVelocity; }},
    {"TendonForce", false, [](const MuscleSample& m) { return m.r.tendonForce; }},
    {"FiberForce", false, [](const MuscleSample& m) { return m.r.fiberForce; }},
    {"ActiveFiberForce", false, [](const MuscleSample& m) { return m.r.activeFiberForce; }},
    {"PassiveFiberForce", false, [](const MuscleSample& m) { return m.r.passiveFiberForce; }},
    {"ActiveFiberForceAlongTendon", false,
     [](const MuscleSample& m) { return m.r.activeFiberForce * std::cos(m.r.pennationAngle); }},
    {"PassiveFiberForceAlongTendon", false,
     [](const MuscleSample& m) { return m.r.passiveFiberForce * std::cos(m.r.pennationAngle); }},
    {"FiberActivePower", false, [](const MuscleSample& m) { return -m.r.activeFiberForce * m.r.fiberVelocity; }},
    {"FiberPassivePower", false, [](const MuscleSample& m) { return -m.r.passiveFiberForce * m.r.fiberVelocity; }},
    {"TendonPower", false, [](const MuscleSample& m) { return -m.r.tendonForce * m.r.tendonVelocity; }},
    {"MuscleActuatorPower", false, [](const MuscleSample& m) { return -m.r.tendonForce * m.lengtheningSpeed; }},
};
constexpr int kNumQuantities = static_cast<int>(std::size(kQuantities));

bool isAll(const std::vector<std::string>& names) {
  return names.size() == 1 && (names[0] == "all" || names[0] == "ALL");
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

std::vector<std::string> muscleNamesOf(const Model& m) {
  std::vector<std::string> names;
  for (int i = 0; i < m.getNumForces(); ++i)
    if (m.getForce(i).isA("Muscle")) names.push_back(m.getForce(i).getName());
  return names;
}

}  // namespace

MuscleAnalysis::MuscleAnalysis() : ComponentBase("MuscleAnalysis") {
  muscles_ = addProperty(Property::makeStringList(
      "muscle_list", {"all"}, "Names of the muscles to analyse; 'all' for every muscle"));
  coordinates_ = addProperty(Property::makeStringList(
      "moment_arm_coordinate_list", {"all"},
      "Names of the coordinates to compute moment arms about; 'all' for every coordinate"));
  computeMoments_ = addProperty(Property::makeBool(
      "compute_moments", true, "Whether to compute the moment arms and moments"));
}

std::vector<std::string> MuscleAnalysis::getQuantityNames() {
  std::vector<std::string> names;
  for (const Quantity& q : kQuantities) names.emplace_back(q.name);
  return names;
}

void MuscleAnalysis::resolveMuscles() {
  const Model& m = getModel();
  recorded_.clear();
  if (isAll(getMuscles())) {
    for (int i = 0; i < m.getNumForces(); ++i) {
      const Force& f = m.getForce(i);
      if (f.isA("Muscle") && f.getAppliesForce()) recorded_.push_back(&static_cast<const Muscle&>(f));
    }
    return;
  }
  for (const std::string& name : getMuscles()) {
    const std::vector<std::string> known = muscleNamesOf(m);
    if (std::find(known.begin(), known.end(), name) == known.end())
      failProperty("muscle_list", "names '" + name + "', which is not a muscle of model '" + m.getName() +
                                      "'; its muscles: " + joined(known));
    const auto& muscle = static_cast<const Muscle&>(m.getForce(name));
    if (!muscle.getAppliesForce())
      failProperty("muscle_list", "names '" + name + "', which does not apply force (appliesForce false) "
                                  "and so has no state to analyse");
    recorded_.push_back(&muscle);
  }
}

void MuscleAnalysis::resolveCoordinates() {
  const Model& m = getModel();
  momentAbout_.clear();
  if (!getComputeMoments()) return;
  if (isAll(getCoordinates())) {
    for (int i = 0; i < m.getNumCoordinates(); ++i) momentAbout_.push_back(&m.getCoordinate(i));
    return;
  }
  for (const std::string& name : getCoordinates()) {
    try {
      momentAbout_.push_back(&m.getCoordinate(name));
    } catch (const std::exception& e) {
      failProperty("moment_arm_coordinate_list", e.what());
    }
  }
}

void MuscleAnalysis::setUp(const State&) {
  resolveMuscles();
  resolveCoordinates();
  std::vector<std::string> labels;
  for (const Muscle* muscle : recorded_) labels.push_back(muscle->getName());
  for (const Quantity& q : kQuantities)
    updStorage(addStorage(q.name, labels)).setInDegrees(q.angular && getInDegrees());
  for (const Coordinate* c : momentAbout_) addStorage("MomentArm_" + c->getName(), labels);
  for (const Coordinate* c : momentAbout_) addStorage("Moment_" + c->getName(), labels);
  values_.assign(size_t(kNumQuantities) * recorded_.size(), 0.0);
  momentArms_.assign(recorded_.size(), 0.0);
  moments_.assign(recorded_.size(), 0.0);
}

void MuscleAnalysis::record(const State& s) {
  getSystem().realize(s, Stage::Dynamics);
  const size_t n = recorded_.size();
  for (size_t i = 0; i < n; ++i) {
    const Muscle& muscle = *recorded_[i];
    const MuscleSample sample{muscle.getEvaluation(s), muscle.getLength(s), muscle.getLengtheningSpeed(s)};
    for (int q = 0; q < kNumQuantities; ++q) {
      const double v = kQuantities[q].value(sample);
      values_[size_t(q) * n + i] = kQuantities[q].angular ? angle(v) : v;
    }
  }
  const double t = s.getTime();
  for (int q = 0; q < kNumQuantities; ++q)
    appendRow(q, t, std::span<const double>(values_.data() + size_t(q) * n, n));
  const int numCoordinates = static_cast<int>(momentAbout_.size());
  for (int c = 0; c < numCoordinates; ++c) {
    for (size_t i = 0; i < n; ++i) {
      momentArms_[i] = recorded_[i]->computeMomentArm(s, *momentAbout_[size_t(c)]);
      moments_[i] = momentArms_[i] * recorded_[i]->getTendonForce(s);
    }
    appendRow(kNumQuantities + c, t, momentArms_);
    appendRow(kNumQuantities + numCoordinates + c, t, moments_);
  }
}

}  // namespace sinew::model
