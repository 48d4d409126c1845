// The tug-of-war examples (examples/tug_of_war, the guide's chapter-2 exercises) run
// as processes: each writes the guide's files and nothing else, every file reads
// back (the model builds with the same components as TugOfWarModel.h's; the
// tables have OpenSim 4.x labels and the rows of the same run done here), the
// degrees file is the radians file converted, the falling block falls as
// y0 - g t^2 / 2, the reported prescribed force is its function, and existing
// outputs are never replaced unless asked.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>
#include <sys/wait.h>

#include "examples/tug_of_war/ExampleRun.h"
#include "examples/tug_of_war/TugOfWarModel.h"
#include "io/Storage.h"
#include "io/osim/OsimReader.h"
#include "tests/io/StorageTestFiles.h"

namespace tow = sinew::examples::tug_of_war;
namespace model = sinew::model;
namespace fs = std::filesystem;
using sinew::Storage;
using sinew::test::TempDir;

namespace {

/// The exercises; each has a program (8, the complete one, is `tug_of_war`).
const int kExercises[] = {1, 2, 3, 4, 5, 6, 7, 8};

/// The model of an exercise as the program builds it, after initSystem() (and the
/// muscles' equilibrium), with the state it starts from.
struct BuiltModel {
  model::Model model;
  sinew::State initial;
};
BuiltModel buildModel(int exercise) {
  BuiltModel b{tow::buildExerciseModel(exercise), {}};
  b.initial = b.model.initSystem();
  if (exercise >= 5) model::equilibrateMuscles(b.model, b.initial);
  return b;
}

}  // namespace

#ifdef SINEW_TUG_OF_WAR_BIN_DIR  // the examples are built (SINEW_BUILD_EXAMPLES)

namespace {

/// The accuracy each program integrates at (8 is the complete model's).
double accuracyOf(int exercise) {
  return exercise == 8 ? tow::kCompleteAccuracy : tow::kIntegratorAccuracy;
}

/// The files each program writes.
std::vector<std::string> outputsOf(int exercise) {
  switch (exercise) {
    case 1: return {};
    case 2:
    case 3: return {tow::kModelFile};
    case 4:
    case 5: return {tow::kModelFile, tow::kStatesFile, tow::kStatesDegreesFile};
    case 6: return {tow::kModelFile, tow::kBlockMeshFile, tow::kStatesFile, tow::kStatesDegreesFile};
    case 7:
    case 8:
      return {tow::kModelFile, tow::kBlockMeshFile, tow::kStatesFile, tow::kStatesDegreesFile, tow::kForcesFile};
  }
  FAIL("no program for exercise " << exercise);
  return {};
}

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

double value(const Storage& table, int row, const std::string& label) {
  return table.getValue(row, table.requireColumn(label));
}

void checkAllFinite(const Storage& table) {
  for (double v : table.getData()) REQUIRE(std::isfinite(v));
}


struct Run {
  int exitCode = -1;
  std::string out, err;
};

/// `p` in double quotes (built in place: GCC 12 warns falsely on "\"" + text).
std::string quoted(const fs::path& p) {
  std::string text = p.string();
  text.insert(text.begin(), '"');
  text.push_back('"');
  return text;
}

std::string programOf(int exercise) {
  return exercise == 8 ? "tug_of_war" : "tug_of_war_ex" + std::to_string(exercise);
}

/// Runs the exercise's program with `arguments`, stdout and stderr captured in files.
Run runExample(int exercise, const std::string& arguments, const TempDir& scratch) {
  const fs::path program = fs::path(SINEW_TUG_OF_WAR_BIN_DIR) / programOf(exercise);
  const fs::path out = scratch.path() / "stdout.txt", err = scratch.path() / "stderr.txt";
  const std::string command = quoted(program) + " " + arguments + " > " + quoted(out) + " 2> " + quoted(err);
  const int status = std::system(command.c_str());
  Run run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = sinew::test::fileText(out);
  run.err = sinew::test::fileText(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}


/// Runs an exercise into <scratch>/out and checks the exit, the one-line summary and
/// that exactly the guide's files were written. Returns the output folder.
fs::path runInto(int exercise, const TempDir& scratch) {
  const fs::path dir = scratch.path() / "out";
  const Run run = runExample(exercise, "--out " + quoted(dir), scratch);
  CHECK(run.exitCode == 0);
  CHECK(run.err.empty());
  CHECK(run.out.rfind(programOf(exercise) + ": ", 0) == 0);
  CHECK(std::count(run.out.begin(), run.out.end(), '\n') == 1);
  const std::vector<std::string> expected = outputsOf(exercise);
  if (expected.empty()) CHECK_FALSE(fs::exists(dir));
  else CHECK(filesIn(dir) == std::set<std::string>(expected.begin(), expected.end()));
  return dir;
}

/// The states table's labels for a model: 4.x coordinate paths, then the muscles' states.
std::vector<std::string> expectedStateLabels(const model::Model& m, int exercise) {
  std::vector<std::string> labels;
  for (const char* name : tow::kCoordinateNames) {
    const std::string path = std::string("/jointset/") + tow::kBlockJointName + "/" + name;
    labels.push_back(path + "/value");
    labels.push_back(path + "/speed");
  }
  if (exercise >= 5)
    for (const char* muscle : {"muscle1", "muscle2"}) {
      labels.push_back(std::string("/forceset/") + muscle + "/activation");
      labels.push_back(std::string("/forceset/") + muscle + "/fiber_length");
    }
  REQUIRE(m.getNumCoordinates() == 6);
  return labels;
}

}  // namespace

TEST_CASE("tug-of-war examples: each writes the guide's files, and the model reads back and builds the same") {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  for (int exercise : kExercises) {
    CAPTURE(exercise);
    TempDir scratch;
    const fs::path dir = runInto(exercise, scratch);
    if (exercise == 1) continue;
    sinew::io::ModelReadResult read = sinew::io::readOsim(dir / tow::kModelFile, registry);
    CHECK(read.pending.empty());
    CHECK(read.warnings.empty());
    model::Model& m = *read.model;
    CHECK_NOTHROW(m.initSystem());
    const BuiltModel expected = buildModel(exercise);
    CHECK(m.getName() == "tugOfWar");
    CHECK(m.getNumBodies() == expected.model.getNumBodies());
    CHECK(m.getNumJoints() == expected.model.getNumJoints());
    CHECK(m.getNumCoordinates() == expected.model.getNumCoordinates());
    CHECK(m.getNumForces() == expected.model.getNumForces());
    CHECK(m.getNumControllers() == expected.model.getNumControllers());
    CHECK(m.getNumBodies() == (exercise >= 3 ? 1 : 0));
    CHECK(m.getNumForces() == (exercise >= 7 ? 4 : exercise == 6 ? 3 : exercise == 5 ? 2 : 0));
    CHECK(m.getNumControllers() == (exercise >= 5 ? 1 : 0));
    CHECK(m.getNumContactGeometries() == (exercise >= 6 ? 2 : 0));
    CHECK(m.getNumConstraints() == (exercise >= 8 ? 1 : 0));
    for (int i = 0; i < m.getNumCoordinates(); ++i) {
      const model::Coordinate& c = m.getCoordinate(i);
      CHECK(c.getName() == tow::kCoordinateNames[i]);
      CHECK(c.getRangeMax() == doctest::Approx(i < 3 ? M_PI / 2 : 1.0).epsilon(1e-15));
      CHECK(c.getRangeMin() == -c.getRangeMax());
      CHECK(c.getDefaultValue() == expected.model.getCoordinate(i).getDefaultValue());
    }
  }
}

TEST_CASE("tug-of-war examples: the states and forces tables read back, the rows of the same run") {
  for (int exercise : {4, 5, 6, 7, 8}) {
    CAPTURE(exercise);
    TempDir scratch;
    const fs::path dir = runInto(exercise, scratch);
    const Storage states = Storage::read(dir / tow::kStatesFile);
    const Storage degrees = Storage::read(dir / tow::kStatesDegreesFile);
    BuiltModel built = buildModel(exercise);
    CHECK(states.getColumnLabels() == expectedStateLabels(built.model, exercise));
    CHECK(degrees.getColumnLabels() == states.getColumnLabels());
    CHECK_FALSE(states.isInDegrees());
    CHECK(degrees.isInDegrees());
    checkAllFinite(states);
    checkAllFinite(degrees);

    // The same run here (deterministic): as many rows, the same values to the
    // printed precision, and 3 s of simulation.
    const tow::Simulation run = tow::simulate(built.model, built.initial, tow::kFinalTime, accuracyOf(exercise));
    REQUIRE(states.getNumRows() == run.states.getNumRows());
    REQUIRE(degrees.getNumRows() == states.getNumRows());
    CHECK(states.getTime(states.getNumRows() - 1) == tow::kFinalTime);
    for (int r = 0; r < states.getNumRows(); ++r) {
      CHECK(states.getTime(r) == run.states.getTime(r));
      for (int c = 0; c < states.getNumColumns(); ++c)
        REQUIRE(states.getValue(r, c) == doctest::Approx(run.states.getValue(r, c)).epsilon(1e-15));
    }

    // Degrees: the rotations' values and speeds times 180/pi, the rest unchanged.
    for (int c = 0; c < states.getNumColumns(); ++c) {
      const bool rotation = states.getColumnLabel(c).find("Rotation/") != std::string::npos;
      for (int r = 0; r < states.getNumRows(); ++r)
        REQUIRE(degrees.getValue(r, c) ==
                doctest::Approx(states.getValue(r, c) * (rotation ? 180.0 / M_PI : 1.0)).epsilon(1e-14));
    }
    if (exercise >= 5) {  // the muscles turn the block: the conversion is seen
      const int xRotation = states.requireColumn("/jointset/blockToGround/blockToGround_xRotation/value");
      double largest = 0;
      for (double v : states.getColumn(xRotation)) largest = std::max(largest, std::abs(v));
      CHECK(largest > 0.01);
    }

    if (exercise >= 7) {  // OpenSim's columns, in its order (std_tugOfWar_forces.mot)
      const Storage forces = Storage::read(dir / tow::kForcesFile);
      std::vector<std::string> labels{"muscle1", "muscle2"};
      for (const char* body : {"block", "ground"})
        for (const char* quantity : {"force", "torque"})
          for (const char* axis : {"X", "Y", "Z"})
            labels.push_back(std::string("contactForce.") + body + "." + quantity + "." + axis);
      for (const char* axis : {"fx", "fy", "fz", "px", "py", "pz"})
        labels.push_back(std::string("ground_prescribedForce_") + axis);
      CHECK(forces.getColumnLabels() == labels);
      CHECK(forces.getNumRows() == states.getNumRows());
      checkAllFinite(forces);
    }
  }
}

TEST_CASE("tug-of-war example 4: the block falls freely, y = y0 - g t^2 / 2") {
  TempDir scratch;
  const Storage states = Storage::read(runInto(4, scratch) / tow::kStatesFile);
  const std::string block = "/jointset/blockToGround/blockToGround_";
  REQUIRE(states.getNumRows() >= 3);
  for (int r = 0; r < states.getNumRows(); ++r) {
    const double t = states.getTime(r);
    CAPTURE(t);
    CHECK(value(states, r, block + "yTranslation/value") ==
          doctest::Approx(tow::kDefaultY - tow::kGravity * t * t / 2).epsilon(1e-12));
    CHECK(value(states, r, block + "yTranslation/speed") == doctest::Approx(-tow::kGravity * t).epsilon(1e-12));
    CHECK(value(states, r, block + "xTranslation/value") == tow::kDefaultX);
    CHECK(value(states, r, block + "zTranslation/value") == 0.0);
    for (const char* rotation : {"xRotation", "yRotation", "zRotation"})
      CHECK(value(states, r, block + rotation + "/value") == 0.0);
  }
}

TEST_CASE("tug-of-war example 7: the reported forces are the prescribed function and the muscles' tendon forces") {
  TempDir scratch;
  const fs::path dir = runInto(7, scratch);
  const Storage forces = Storage::read(dir / tow::kForcesFile);
  const Storage states = Storage::read(dir / tow::kStatesFile);
  REQUIRE(forces.getNumRows() == states.getNumRows());
  REQUIRE(forces.getNumRows() > 100);
  CHECK(value(forces, forces.getNumRows() - 1, "ground_prescribedForce_fx") ==
        doctest::Approx(3 * tow::kBlockMass * tow::kGravity).epsilon(1e-12));
  // Each muscle's reported force is its tendon force at the recorded state.
  BuiltModel built = buildModel(7);
  const model::Model& m = built.model;
  sinew::State s = built.initial;
  const int nq = s.nq(), nz = s.nz();
  REQUIRE(states.getNumColumns() == 2 * nq + nz);
  for (int r = 0; r < forces.getNumRows(); r += 37) {
    const double t = forces.getTime(r);
    CAPTURE(t);
    REQUIRE(states.getTime(r) == t);
    CHECK(value(forces, r, "ground_prescribedForce_fx") ==
          doctest::Approx(tow::kPushAtFinalTime * t / tow::kFinalTime).epsilon(1e-12).scale(1.0));
    for (const char* other : {"fy", "fz", "px", "py", "pz"})
      CHECK(value(forces, r, std::string("ground_prescribedForce_") + other) == 0.0);
    s.setTime(t);
    for (int i = 0; i < nq; ++i) {
      const model::Coordinate& c = m.getCoordinate(i);
      c.setValue(s, value(states, r, "/jointset/blockToGround/" + c.getName() + "/value"), false);
      c.setSpeedValue(s, value(states, r, "/jointset/blockToGround/" + c.getName() + "/speed"));
    }
    for (const char* name : {"muscle1", "muscle2"}) {
      const auto& muscle = static_cast<const model::Muscle&>(m.getForce(name));
      muscle.setActivation(s, value(states, r, std::string("/forceset/") + name + "/activation"));
      muscle.setFiberLength(s, value(states, r, std::string("/forceset/") + name + "/fiber_length"));
    }
    for (const char* name : {"muscle1", "muscle2"}) {
      const auto& muscle = static_cast<const model::Muscle&>(m.getForce(name));
      CHECK(value(forces, r, name) == doctest::Approx(muscle.getTendonForce(s)).epsilon(1e-12).scale(1.0));
      CHECK(value(forces, r, name) >= 0.0);
    }
  }
}

TEST_CASE("tug-of-war examples: existing outputs are kept unless --overwrite, and bad arguments exit 1") {
  TempDir scratch;
  const fs::path dir = scratch.path() / "out";
  fs::create_directories(dir);
  const std::string kept = "not a model\n";
  scratch.write("out/tugOfWar_forces.mot", kept);

  // Exercise 7 finds its forces file there: one line naming it, nothing written.
  const Run refused = runExample(7, "--out " + quoted(dir), scratch);
  CHECK(refused.exitCode == 1);
  CHECK(refused.out.empty());
  CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
  CHECK(sinew::test::contains(refused.err, (dir / tow::kForcesFile).string()));
  CHECK(sinew::test::contains(refused.err, "--overwrite"));
  CHECK(filesIn(dir) == std::set<std::string>{tow::kForcesFile});
  CHECK(sinew::test::fileText(dir / tow::kForcesFile) == kept);

  // Exercise 2 writes beside it, then refuses a second run until --overwrite.
  CHECK(runExample(2, "--out " + quoted(dir), scratch).exitCode == 0);
  const std::string model = sinew::test::fileText(dir / tow::kModelFile);
  scratch.write("out/tugOfWar_model.osim", "edited\n");
  CHECK(runExample(2, "--out " + quoted(dir), scratch).exitCode == 1);
  CHECK(sinew::test::fileText(dir / tow::kModelFile) == "edited\n");
  CHECK(runExample(2, "--out " + quoted(dir) + " --overwrite", scratch).exitCode == 0);
  CHECK(sinew::test::fileText(dir / tow::kModelFile) == model);

  const Run unknown = runExample(3, "--outdir x", scratch);
  CHECK(unknown.exitCode == 1);
  CHECK(unknown.err == "tug_of_war_ex3: unknown argument '--outdir'; expected --out DIR, --overwrite or --help\n");
  const Run missing = runExample(3, "--out", scratch);
  CHECK(missing.exitCode == 1);
  CHECK(sinew::test::contains(missing.err, "--out needs a folder"));
}

TEST_CASE("tug-of-war complete: --guide builds the guide's variant, which reads back and builds") {
  TempDir scratch;
  const fs::path dir = scratch.path() / "guide";
  const Run run = runExample(8, "--guide --out " + quoted(dir), scratch);
  CHECK(run.exitCode == 0);
  CHECK(run.err.empty());
  CHECK(sinew::test::contains(run.out, "the guide's complete tug-of-war"));
  CHECK(filesIn(dir) == std::set<std::string>{tow::kModelFile, tow::kGuideBlockMeshFile, tow::kStatesFile,
                                              tow::kStatesDegreesFile, tow::kForcesFile});
  sinew::io::ModelReadResult read = sinew::io::readOsim(dir / tow::kModelFile, model::ComponentRegistry::standard());
  CHECK(read.pending.empty());
  CHECK(read.warnings.empty());
  model::Model& m = *read.model;
  CHECK_NOTHROW(m.initSystem());
  CHECK(m.getConstraint(0).typeName() == std::string("PointOnLineConstraint"));
  CHECK(static_cast<const model::ContactMesh&>(m.getContactGeometry("cube")).getFilename() == tow::kGuideBlockMeshFile);
  const auto& contact = static_cast<const model::ContactForce&>(m.getForce("contactForce"));
  CHECK(contact.getContactParameters(0).getMaterial().stiffness == 1e8);
  const auto& muscle = static_cast<const model::Thelen2003Muscle&>(m.getForce("muscle1"));
  CHECK(muscle.getOptimalFiberLength() == 0.1);
  const Storage states = Storage::read(dir / tow::kStatesFile);
  CHECK(states.getTime(states.getNumRows() - 1) == tow::kFinalTime);
  checkAllFinite(states);
}

#endif  // SINEW_TUG_OF_WAR_BIN_DIR

TEST_CASE("tug-of-war model: the exercises add to each other, and exercise 9 is refused") {
  int previousForces = 0;
  for (int exercise : kExercises) {
    CAPTURE(exercise);
    BuiltModel b = buildModel(exercise);
    CHECK(b.model.getNumForces() >= previousForces);
    previousForces = b.model.getNumForces();
  }
  CHECK_THROWS_WITH_AS(tow::buildExerciseModel(9), doctest::Contains("expected 1 to 8"), std::invalid_argument);
  // The block's inertia is 4.5's (0.1333 kg m^2), the excitations start at the
  // default activations.
  const BuiltModel b = buildModel(5);
  CHECK(b.model.getBody("block").getInertiaVector()[0] == doctest::Approx(20.0 * 0.02 / 3).epsilon(1e-14));
  for (const char* name : {"muscle1", "muscle2"}) {
    const auto& muscle = static_cast<const model::Muscle&>(b.model.getForce(name));
    CHECK(muscle.getExcitation(b.initial) == doctest::Approx(muscle.getActivation(b.initial)).epsilon(1e-15));
  }
}
