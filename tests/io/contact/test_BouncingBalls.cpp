// opensim-core's bouncing-ball models (OpenSim/Simulation/Test, read from their 2.x
// files): a 1 kg ball of radius 0.5 dropped from 0.5 m onto a ContactHalfSpace, with
// a HuntCrossleyForce (a ContactSphere) or an ElasticFoundationForce (sphere.obj, a
// ContactMesh). As in OpenSim's testForces: after 2 s at accuracy 1e-6 the ball is at
// rest, the vertical contact force equals its weight within 1e-3 N (2e-3 N for the
// elastic foundation, as OpenSim's testElasticFoundation allows: its dissipation
// c = 0.75 s/m damps the bounce as exp(-c g t / 2), which leaves about 1e-3 N of
// oscillation at 2 s), and the other components vanish within 1e-4. At 3 s both are
// within 1e-3 N. Read back after writing, the models give the same forces.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/osim/OsimReader.h"
#include "io/osim/OsimWriter.h"
#include "model/Manager.h"
#include "model/Model.h"
#include "tests/io/StorageTestFiles.h"

namespace model = sinew::model;
namespace fs = std::filesystem;

namespace {

const fs::path kTestModels =
    fs::path(SINEW_TEST_DATA_DIR) / "models/opensim-core/OpenSim/Simulation/Test";

struct Settled {
  std::vector<std::string> labels;
  std::vector<double> values;
  double height = 0;
  double speed = 0;
};

/// Drops the ball from 0.5 m and returns the contact force's record after `seconds`.
Settled dropBall(model::Model& m, double seconds = 2.0) {
  sinew::State s = m.initSystem();
  m.getCoordinate("ball_ty").setValue(s, 0.5);
  model::Manager manager(m);
  manager.setIntegratorAccuracy(1e-6);
  const sinew::State final = manager.integrate(s, seconds);
  const model::Force& contact = m.getForce("contact");
  Settled result;
  result.labels = contact.getRecordLabels();
  contact.getRecordValues(final, result.values);
  result.height = m.getCoordinate("ball_ty").getValue(final);
  result.speed = m.getCoordinate("ball_ty").getSpeedValue(final);
  return result;
}

double valueOf(const Settled& r, const std::string& label) {
  for (size_t i = 0; i < r.labels.size(); ++i)
    if (r.labels[i] == label) return r.values[i];
  FAIL("no column " << label);
  return 0;
}

void checkAtRest(const Settled& r, double weight, double tolerance) {
  REQUIRE(r.values.size() == r.labels.size());
  REQUIRE(r.labels.size() == 12);  // ball and ground: force and torque each
  MESSAGE("height " << r.height << " m, speed " << r.speed << " m/s, contact Fy "
                    << valueOf(r, "contact.ball.force.Y") << " N");
  CHECK(std::abs(valueOf(r, "contact.ball.force.Y") - weight) < tolerance);
  for (const char* axis : {"X", "Z"}) CHECK(std::abs(valueOf(r, std::string("contact.ball.force.") + axis)) < 1e-4);
  for (const char* axis : {"X", "Y", "Z"})
    CHECK(std::abs(valueOf(r, std::string("contact.ball.torque.") + axis)) < 1e-4);
  CHECK(valueOf(r, "contact.ground.force.Y") == -valueOf(r, "contact.ball.force.Y"));
}

}  // namespace

TEST_CASE("bouncing balls: Hunt-Crossley and elastic foundation bring the ball to rest on its weight") {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  for (const char* file : {"BouncingBall_HuntCrossley.osim", "BouncingBallModelEF.osim"}) {
    CAPTURE(file);
    sinew::io::ModelReadResult read = sinew::io::readOsim(kTestModels / file, registry);
    CHECK(read.pending.empty());
    model::Model& m = *read.model;
    REQUIRE(m.getNumContactGeometries() == 2);
    const double weight = 1.0 * 9.8065;  // the files' gravity
    const bool elasticFoundation = std::string(file).find("EF") != std::string::npos;
    const Settled first = dropBall(m);
    checkAtRest(first, weight, elasticFoundation ? 2e-3 : 1e-3);
    checkAtRest(dropBall(m, 3.0), weight, 1e-3);
    CHECK(first.height < 0.5);  // resting on (a little into) the floor at y = 0 under its centre
    CHECK(first.height > 0.45);

    // Written in the current format and read back: the same model, the same forces.
    sinew::test::TempDir scratch;
    const fs::path copy = scratch.path() / file;
    sinew::io::writeOsim(m, copy);
    if (elasticFoundation)
      fs::copy_file(kTestModels / "sphere.obj", scratch.path() / "sphere.obj");
    sinew::io::ModelReadResult again = sinew::io::readOsim(copy, registry);
    CHECK(again.pending.empty());
    CHECK(again.warnings.empty());
    const Settled second = dropBall(*again.model);
    CHECK(second.labels == first.labels);
    for (size_t i = 0; i < first.values.size(); ++i) CHECK(second.values[i] == first.values[i]);
  }
}

TEST_CASE("bouncing balls: a model whose contact mesh is broken is refused naming the file, the line and the mesh") {
  sinew::test::TempDir scratch;
  fs::copy_file(kTestModels / "BouncingBallModelEF.osim", scratch.path() / "ball.osim");
  // sphere.obj beside it, its last face gone: the mesh is open.
  const std::string sphere = sinew::test::fileText(kTestModels / "sphere.obj");
  scratch.write("sphere.obj", sphere.substr(0, sphere.rfind("\nf ") + 1));
  try {
    sinew::io::readOsim(scratch.path() / "ball.osim", model::ComponentRegistry::standard());
    FAIL("the broken mesh was accepted");
  } catch (const sinew::io::OsimError& e) {
    const std::string message = e.what();
    CAPTURE(message);
    CHECK(e.file() == (scratch.path() / "ball.osim").string());
    CHECK(e.line() > 0);
    CHECK(message.find("ContactMesh 'sphere'") != std::string::npos);
    CHECK(message.find("sphere.obj") != std::string::npos);
    CHECK(message.find("edge") != std::string::npos);
  }
  // Without the file: a warning when read, an error naming it when built.
  fs::remove(scratch.path() / "sphere.obj");
  sinew::io::ModelReadResult read =
      sinew::io::readOsim(scratch.path() / "ball.osim", model::ComponentRegistry::standard());
  REQUIRE(read.warnings.size() == 1);
  CHECK(read.warnings.front().message.find("sphere.obj") != std::string::npos);
  CHECK_THROWS_WITH_AS(read.model->initSystem(), doctest::Contains("sphere.obj"), std::invalid_argument);
}
