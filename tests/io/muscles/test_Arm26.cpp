// Arm26 with Thelen 2003 muscles, read from OpenSim's files: OpenSim 4.5.2's own
// forward run reproduced, moment arms against finite differences of the path
// length, the path power identity, and the SimpleOptimizationExample optimum.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "io/Storage.h"
#include "io/osim/OsimReader.h"
#include "model/ComponentRegistry.h"
#include "model/Model.h"
#include "model/Muscles.h"
#include "tests/models/LagrangeInterpolation.h"

using namespace sinew;

namespace {

const std::filesystem::path kData = SINEW_TEST_DATA_DIR;
const std::filesystem::path kArm26Optimize =
    kData / "models/opensim-core/OpenSim/Examples/SimpleOptimizationExample/Arm26_Optimize.osim";

model::Model readModel(const std::filesystem::path& file) {
  io::ModelReadResult read = io::readOsim(file, model::ComponentRegistry::standard());
  return std::move(*read.model);
}

std::vector<const model::Muscle*> musclesOf(const model::Model& m) {
  std::vector<const model::Muscle*> muscles;
  for (int i = 0; i < m.getNumForces(); ++i)
    if (m.getForce(i).isA("Muscle")) muscles.push_back(&static_cast<const model::Muscle&>(m.getForce(i)));
  return muscles;
}

/// The default state with every excitation at `excitation`, muscles equilibrated.
State excitedDefaultState(model::Model& m, double excitation) {
  State s = m.initSystem();
  for (const model::Muscle* muscle : musclesOf(m)) muscle->setControl(s, excitation);
  model::equilibrateMuscles(m, s);
  return s;
}

/// Column `column` of `table` at time t (tests/models/LagrangeInterpolation.h).
double interpolate(const Storage& table, int column, double t) {
  return testing::lagrangeCubicAt(table.getTimes(), [&](int i) { return table.getValue(i, column); }, t);
}

}  // namespace

TEST_CASE("Arm26_Optimize: OpenSim 4.5.2's run at excitation 0.5 and accuracy 1e-5 is reproduced") {
  model::Model m = readModel(kArm26Optimize);
  const State s0 = excitedDefaultState(m, 0.5);
  const System& system = m.getSystem();
  RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-5);
  Manager manager(system, integrator);
  manager.integrate(s0, 1.0);
  const Trajectory& trajectory = manager.getTrajectory();

  const Storage reference =
      Storage::read(kData / "references/opensim-4.5.2-runs/Arm26_Optimize_exc0.5_acc1e-5_states.sto");
  struct Column {
    std::string label;
    char source;  // 'q', 'u' or 'z'
    int index;
    double tolerance;
  };
  std::vector<Column> columns;
  for (int i = 0; i < m.getNumCoordinates(); ++i) {
    const model::Coordinate& c = m.getCoordinate(i);
    const std::string path = "/jointset/" + m.getJointOfCoordinate(c).getName() + "/" + c.getName();
    columns.push_back({path + "/value", 'q', c.getQIndex(), 1e-3});
    columns.push_back({path + "/speed", 'u', c.getUIndex(), 1e-2});
  }
  for (int i = 0; i < s0.nz(); ++i) columns.push_back({s0.getZName(i), 'z', i, 1e-3});
  REQUIRE(columns.size() == static_cast<size_t>(reference.getNumColumns()));

  for (const Column& column : columns) {
    CAPTURE(column.label);
    const int expected = reference.requireColumn(column.label);
    double largest = 0, worstTime = 0;
    for (int k = 0; k < trajectory.size(); ++k) {
      const double value = column.source == 'q'   ? trajectory.getQ(k)[column.index]
                           : column.source == 'u' ? trajectory.getU(k)[column.index]
                                                  : trajectory.getZ(k)[column.index];
      const double difference = std::abs(value - interpolate(reference, expected, trajectory.time[k]));
      if (difference > largest) largest = difference, worstTime = trajectory.time[k];
    }
    MESSAGE(column.label << ": largest difference " << largest << " at t = " << worstTime);
    CHECK(largest < column.tolerance);
  }
  // Same integrator semantics as Simbody's RK-Merson: the step counts agree too.
  const long steps = manager.getStatistics().stepsTaken, openSimSteps = reference.getNumRows() - 1;
  MESSAGE("steps: Sinew " << steps << ", OpenSim " << openSimSteps);
  CHECK(std::abs(steps - openSimSteps) <= std::max(2L, openSimSteps / 100));
}

TEST_CASE("Arm26_Optimize: moment arms are -dL/dq by finite differences, and the path power is -T dL/dt") {
  model::Model m = readModel(kArm26Optimize);
  State s = m.initSystem();
  const System& system = m.getSystem();
  const double h = 1e-6;
  for (double shoulder : {-0.5, 0.0, 0.8})
    for (double elbow : {0.1, 1.0, 2.0}) {
      m.getCoordinate("r_shoulder_elev").setValue(s, shoulder);
      m.getCoordinate("r_elbow_flex").setValue(s, elbow);
      m.getCoordinate("r_shoulder_elev").setSpeedValue(s, 0.7);
      m.getCoordinate("r_elbow_flex").setSpeedValue(s, -1.3);
      for (const model::Muscle* muscle : musclesOf(m)) {
        CAPTURE(muscle->getName());
        double power = 0;
        for (int i = 0; i < m.getNumCoordinates(); ++i) {
          const model::Coordinate& c = m.getCoordinate(i);
          const double q = c.getValue(s);
          State probe = s;
          c.setValue(probe, q + h);
          const double plus = muscle->getLength(probe);
          c.setValue(probe, q - h);
          const double minus = muscle->getLength(probe);
          const double momentArm = muscle->computeMomentArm(s, c);
          CHECK(momentArm == doctest::Approx(-(plus - minus) / (2 * h)).epsilon(1e-6).scale(1e-3));
          power += momentArm * c.getSpeedValue(s);
        }
        // Unit tension: the generalized forces' power equals -dL/dt.
        system.realize(s, Stage::Velocity);
        CHECK(power == doctest::Approx(-muscle->getLengtheningSpeed(s)).epsilon(1e-10));
      }
    }
}

TEST_CASE("Arm26_Optimize: the largest BICshort moment arm about the elbow is OpenSim's 0.049390 m") {
  // SimpleOptimizationExample (opensim-core): maximize BICshort's moment arm about
  // r_elbow_flex over the elbow angle, shoulder at 0; its test expects 0.049390 m (1e-5).
  model::Model m = readModel(kArm26Optimize);
  State s = m.initSystem();
  const model::Coordinate& elbow = m.getCoordinate("r_elbow_flex");
  const auto& biceps = static_cast<const model::Muscle&>(m.getForce("BICshort"));
  auto momentArm = [&](double angle) {
    elbow.setValue(s, angle);
    return biceps.computeMomentArm(s, elbow);
  };
  // Bracket the maximum on a grid, then golden-section search.
  double best = 0, bestArm = -1;
  for (double a = 0; a <= 2.5; a += 0.05)
    if (const double r = momentArm(a); r > bestArm) bestArm = r, best = a;
  double lo = best - 0.05, hi = best + 0.05;
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 60; ++k) {
    const double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
    (momentArm(a) > momentArm(b) ? hi : lo) = (momentArm(a) > momentArm(b) ? b : a);
  }
  const double optimum = momentArm(0.5 * (lo + hi));
  MESSAGE("largest BICshort moment arm " << optimum << " m at elbow " << 0.5 * (lo + hi) << " rad");
  CHECK(optimum == doctest::Approx(0.049390).epsilon(0).scale(1).epsilon(2e-4));
  CHECK(std::abs(optimum - 0.049390) < 1e-5);
}

TEST_CASE("arm26 with wrap objects loads and runs, with one warning that wrapping is ignored") {
  model::Model m = readModel(kData / "models/opensim-models/Models/Arm26/arm26.osim");
  State s = excitedDefaultState(m, 0.5);
  int wrapWarnings = 0;
  for (const std::string& w : m.getWarnings())
    if (w.find("wrapping") != std::string::npos) ++wrapWarnings;
  CHECK(wrapWarnings == 1);
  RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(1e-5);
  Manager manager(m.getSystem(), integrator);
  const State final = manager.integrate(s, 0.2);
  CHECK(final.getQ().allFinite());
  CHECK(final.getZ().allFinite());
  // With the wraps ignored the run differs from OpenSim's (which wraps): the
  // comparison waits for the wrapping issue; the run itself must be sound.
  CHECK(final.getTime() == 0.2);
}
