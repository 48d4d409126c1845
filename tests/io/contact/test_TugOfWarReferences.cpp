// The complete tug-of-war (examples/tug_of_war, exercise 8, built in C++ as the
// program builds it) against OpenSim's references: opensim-core's
// std_tugOfWar_states.sto and std_tugOfWar_forces.mot within testExampleMain's
// tolerances (states RMS 0.1; forces RMS 10 N for the muscles, 1.0 for the other
// columns), and OpenSim 4.5.2's run of the same example ten times tighter for the
// forces and RMS 1e-2 for every state. RMS over the reference's rows, Sinew's run
// interpolated there (4-point Lagrange).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "examples/tug_of_war/ExampleRun.h"
#include "examples/tug_of_war/TugOfWarModel.h"
#include "io/Storage.h"
#include "model/analyses/ForceReporter.h"
#include "tests/models/LagrangeInterpolation.h"

namespace tow = sinew::examples::tug_of_war;
namespace model = sinew::model;
namespace fs = std::filesystem;
using sinew::Storage;

namespace {

const fs::path kReferences = fs::path(SINEW_TEST_DATA_DIR) / "references";

struct CompleteRun {
  Storage states, forces;
  long steps = 0;
};

/// The complete program's run (3 s, accuracy 1e-6, muscles equilibrated).
const CompleteRun& completeRun() {
  static const CompleteRun run = [] {
    model::Model m = tow::buildExerciseModel(8);
    auto& reporter = m.addAnalysis(std::make_unique<model::ForceReporter>());
    sinew::State initial = m.initSystem();
    model::equilibrateMuscles(m, initial);
    const tow::Simulation simulation = tow::simulate(m, initial, tow::kFinalTime, tow::kCompleteAccuracy);
    return CompleteRun{simulation.states, reporter.getForceStorage(), simulation.steps};
  }();
  return run;
}

/// RMS over the reference's rows in [0, 3] of (ours at t - reference), for one column.
double rmsDifference(const Storage& ours, int ourColumn, const Storage& reference, int referenceColumn) {
  double sum = 0;
  int n = 0;
  for (int r = 0; r < reference.getNumRows(); ++r) {
    const double t = reference.getTime(r);
    if (t < 0 || t > tow::kFinalTime + 1e-12) continue;
    const double value = sinew::testing::lagrangeCubicAt(
        ours.getTimes(), [&](int i) { return ours.getValue(i, ourColumn); }, t);
    const double d = value - reference.getValue(r, referenceColumn);
    sum += d * d;
    ++n;
  }
  REQUIRE(n > 100);
  return std::sqrt(sum / n);
}

/// The 2012 reference's state label for one of ours: coordinates by name ("_u" for
/// speeds), muscle states as "<muscle>.<state>".
std::string legacyStateLabel(const std::string& label) {
  const auto last = label.find_last_of('/');
  const std::string leaf = label.substr(last + 1), parent = label.substr(0, last);
  const std::string owner = parent.substr(parent.find_last_of('/') + 1);
  if (label.rfind("/forceset/", 0) == 0) return owner + "." + leaf;
  return leaf == "speed" ? owner + "_u" : owner;
}

}  // namespace

TEST_CASE("tug-of-war complete: the states match opensim-core's std_tugOfWar_states.sto (RMS < 0.1)") {
  const CompleteRun& run = completeRun();
  const Storage reference = Storage::read(kReferences / "opensim-core/OpenSim/Tests/ExampleMain/std_tugOfWar_states.sto");
  REQUIRE(run.states.getNumColumns() == 16);
  double largest = 0;
  for (int c = 0; c < run.states.getNumColumns(); ++c) {
    const std::string label = legacyStateLabel(run.states.getColumnLabel(c));
    CAPTURE(label);
    const double rms = rmsDifference(run.states, c, reference, reference.requireColumn(label));
    CHECK(rms < 0.1);
    largest = std::max(largest, rms);
  }
  MESSAGE("largest state RMS difference to std_tugOfWar_states.sto: " << largest);
}

TEST_CASE("tug-of-war complete: the forces match std_tugOfWar_forces.mot (muscles RMS < 10 N, others < 1.0)") {
  const CompleteRun& run = completeRun();
  const Storage reference = Storage::read(kReferences / "opensim-core/OpenSim/Tests/ExampleMain/std_tugOfWar_forces.mot");
  // Column by column: the same labels in the same order.
  REQUIRE(run.forces.getColumnLabels() == reference.getColumnLabels());
  double largestMuscle = 0, largestOther = 0;
  for (int c = 0; c < run.forces.getNumColumns(); ++c) {
    const std::string& label = run.forces.getColumnLabel(c);
    CAPTURE(label);
    const double rms = rmsDifference(run.forces, c, reference, c);
    const bool muscle = label.rfind("muscle", 0) == 0;
    CHECK(rms < (muscle ? 10.0 : 1.0));
    (muscle ? largestMuscle : largestOther) = std::max(muscle ? largestMuscle : largestOther, rms);
  }
  MESSAGE("largest force RMS difference to std_tugOfWar_forces.mot: muscles " << largestMuscle << " N, others "
                                                                            << largestOther);
}

TEST_CASE("tug-of-war complete: OpenSim 4.5.2's run of the same example is reproduced, states and forces") {
  const CompleteRun& run = completeRun();
  const Storage states = Storage::read(kReferences / "opensim-4.5.2-runs/tugOfWar_acc1e-6_states.sto");
  const Storage forces = Storage::read(kReferences / "opensim-4.5.2-runs/tugOfWar_acc1e-6_forces.sto");
  // 4.5.2 printed its coordinates as blockToGround_coord_0..5: match by order.
  REQUIRE(states.getNumColumns() == run.states.getNumColumns());
  double largestState = 0;
  for (int c = 0; c < run.states.getNumColumns(); ++c) {
    CAPTURE(run.states.getColumnLabel(c));
    const double rms = rmsDifference(run.states, c, states, c);
    CHECK(rms < 1e-2);
    largestState = std::max(largestState, rms);
  }
  REQUIRE(run.forces.getColumnLabels() == forces.getColumnLabels());
  double largestForce = 0;
  for (int c = 0; c < run.forces.getNumColumns(); ++c) {
    CAPTURE(run.forces.getColumnLabel(c));
    const double rms = rmsDifference(run.forces, c, forces, c);
    CHECK(rms < (run.forces.getColumnLabel(c).rfind("muscle", 0) == 0 ? 1.0 : 0.1));
    largestForce = std::max(largestForce, rms);
  }
  MESSAGE("largest RMS difference to OpenSim 4.5.2's run: states " << largestState << ", forces " << largestForce
                                                                  << "; steps: Sinew " << run.steps << ", OpenSim "
                                                                  << states.getNumRows() - 1);
  CHECK(std::abs(run.steps - (states.getNumRows() - 1)) <= (states.getNumRows() - 1) / 50);
}

TEST_CASE("tug-of-war complete: at rest on the floor the contact carries the weight, about the right point") {
  // The first row: the block in equilibrium on the floor (no push yet), its contact
  // force up equals m g minus the muscles' vertical pull (0: they pull along z).
  const CompleteRun& run = completeRun();
  const Storage& f = run.forces;
  const double weight = tow::kBlockMass * tow::kGravity;
  CHECK(f.getValue(0, f.requireColumn("contactForce.block.force.Y")) == doctest::Approx(weight).epsilon(1e-3));
  CHECK(f.getValue(0, f.requireColumn("contactForce.ground.force.Y")) ==
        -f.getValue(0, f.requireColumn("contactForce.block.force.Y")));
  // Ground's torque about its origin: the force acts under the block, at x = 0.2.
  CHECK(f.getValue(0, f.requireColumn("contactForce.ground.torque.Z")) ==
        doctest::Approx(-tow::kDefaultX * f.getValue(0, f.requireColumn("contactForce.block.force.Y"))).epsilon(1e-3));
}
