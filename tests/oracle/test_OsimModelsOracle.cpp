// Real OpenSim models (tests/data/models) read by Sinew's .osim reader, built by
// the modeling layer, and rebuilt in Simbody 3.7 from the built tree: forward
// dynamics with gravity at random states agree to 1e-10 relative, on CustomJoint
// models with coupled coordinates and spline-driven knee translations
// (FunctionBased mobilizers) among others. Then the `sinew simulate` command
// itself, on pendulum models, against Simbody's RK-Merson at accuracy 1e-10.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/Storage.h"
#include "io/osim/OsimReader.h"
#include "tests/oracle/BuiltSystemSpec.h"
#include "tests/oracle/SimbodyModels.h"
#include "tests/oracle/simbody/SimbodyIntegrationPeer.h"

namespace sinew::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = fs::path(SINEW_TEST_DATA_DIR) / "models";

struct LoadedForOracle {
  std::unique_ptr<model::Model> model;
  State state;
  BuiltSystemSpec built;
};

LoadedForOracle load(const std::string& relativePath) {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  io::ModelReadResult read = io::readOsim(kModels / relativePath, registry);
  LoadedForOracle out{std::move(read.model), State(), {}};
  out.state = out.model->initSystem();
  out.built = specOfBuiltSystem(out.model->getSystem(), out.model->getGravity());
  return out;
}

/// Simbody's FunctionBased needs three independent rotation axes and three
/// independent translation axes, even where an axis moves by nothing; OpenSim's
/// files often leave an unused axis parallel to a used one. An axis without a
/// function never moves the body, so any direction will do: the cross product of
/// the other two of its group, or a perpendicular of one.
void makeAxesIndependent(oracle::PeerModel& peer) {
  for (oracle::PeerBody& b : peer.bodies) {
    if (b.kind != oracle::PeerKind::FunctionBased) continue;
    for (int group = 0; group < 6; group += 3) {
      for (int i = 0; i < 3; ++i) {
        oracle::PeerAxis& axis = b.axes[group + i];
        if (axis.function) continue;
        const Eigen::Vector3d& a = b.axes[group + (i + 1) % 3].direction;
        const Eigen::Vector3d& c = b.axes[group + (i + 2) % 3].direction;
        Eigen::Vector3d d = a.cross(c);
        if (d.norm() < 1e-6) d = a.unitOrthogonal();
        axis.direction = d.normalized();
      }
    }
  }
}

/// Sinew (the model's tree with gravity only) against Simbody at random states.
double maxForwardDynamicsError(const std::string& relativePath) {
  const LoadedForOracle m = load(relativePath);
  const std::unique_ptr<System> sinewSystem = buildSystem(m.built.spec);
  oracle::PeerModel peer =
      toPeerModel(m.built.spec, *sinewSystem, m.built.functionBasedAxes, /*useEulerAngles=*/true);
  makeAxesIndependent(peer);
  oracle::SimbodyModel simbody(peer);
  State s = sinewSystem->makeState();
  double worst = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    randomizeState(*sinewSystem, s, seed);
    sinewSystem->realize(s, Stage::Acceleration);
    simbody.setState(s.getQ(), s.getU());
    worst = std::max(worst, relativeError(s.getUDot(), simbody.calcUDot()));
  }
  return worst;
}

TEST_CASE("OsimModels: forward dynamics of CustomJoint and pin models agree with Simbody") {
  for (const std::string path : {
           "opensim-core/Applications/Analyze/tests/resources/DoublePendulum3D.osim",
           "opensim-core/Applications/Analyze/tests/resources/SinglePin.osim",
           "opensim-models/Models/Arm26/arm26.osim",
           "opensim-models/Models/Leg6Dof9Musc/leg6dof9musc.osim",
           "opensim-models/Models/Gait10dof18musc/gait10dof18musc.osim",
           "opensim-models/Models/Gait2392_Simbody/gait2392_thelen2003muscle.osim",
           "opensim-models/Models/WalkerModel/WalkerModel.osim",
       }) {
    CAPTURE(path);
    const double error = maxForwardDynamicsError(path);
    MESSAGE(path << ": " << error);
    CHECK(error < 1e-10);
  }
}

/// Rajagopal2016's knees turn about three axes, each a function of the knee angle:
/// coupled rotations, where Simbody 3.7's FunctionBased mobilizer gets the
/// velocity-dependent terms wrong (see "FunctionBased whose first rotation takes
/// two coordinates" in test_SimbodyOracle.cpp). So: the mass matrix against
/// Simbody, and every body's acceleration against central differences of Sinew's
/// own body velocities along the motion (q + t qdot, u + t udot).
TEST_CASE("OsimModels: Rajagopal2016 mass matrix agrees with Simbody, accelerations with finite differences") {
  const LoadedForOracle m = load("opensim-models/Models/Rajagopal/Rajagopal2016.osim");
  const std::unique_ptr<System> system = buildSystem(m.built.spec);
  const MultibodyTree& tree = system->getTree();
  oracle::PeerModel peer =
      toPeerModel(m.built.spec, *system, m.built.functionBasedAxes, /*useEulerAngles=*/true);
  makeAxesIndependent(peer);
  oracle::SimbodyModel simbody(peer);
  State s = system->makeState();
  randomizeState(*system, s, 7);
  system->realize(s, Stage::Acceleration);
  simbody.setState(s.getQ(), s.getU());
  Matrix M;
  tree.calcM(s, M);
  const Matrix M_simbody = simbody.calcM();
  CHECK(relativeError(M, M_simbody) < 1e-10);

  Vector qdot(s.nq());
  tree.calcQDot(s, s.getU(), qdot);
  const Vector udot = s.getUDot();
  const double h = 1e-5;
  auto velocities = [&](double t) {
    State p = system->makeState();
    p.updQ() = s.getQ() + t * qdot;
    p.updU() = s.getU() + t * udot;
    system->realize(p, Stage::Velocity);
    std::vector<SpatialVec> V;
    for (int b = 1; b < tree.getNumBodies(); ++b) V.push_back(tree.getBodyVelocity(p, BodyIndex(b)));
    return V;
  };
  const std::vector<SpatialVec> plus = velocities(h), minus = velocities(-h);
  double worst = 0;
  for (int b = 1; b < tree.getNumBodies(); ++b) {
    const SpatialVec fd = (plus[b - 1] - minus[b - 1]) / (2 * h);
    const SpatialVec A = tree.getBodyAcceleration(s, BodyIndex(b));
    worst = std::max(worst, (A - fd).norm() / std::max(1.0, fd.norm()));
  }
  MESSAGE("Rajagopal2016: |A - finite difference| / max(1, |A|), worst body: " << worst);
  CHECK(worst < 1e-6);
}

/// Runs the command; returns its exit status.
int runSinew(const std::string& arguments) {
  const std::string command = std::string("\"") + SINEW_COMMAND_PATH + "\" " + arguments;
  return std::system(command.c_str());
}

/// `sinew simulate` at accuracy 1e-10 against Simbody's RK-Merson at 1e-10 from the
/// same default state: final coordinates and speeds to 1e-7 (absolute; both runs
/// carry errors of about the accuracy times the number of steps).
void checkSimulateAgainstSimbody(const std::string& relativePath, double finalTime) {
  const LoadedForOracle m = load(relativePath);
  const fs::path states = fs::temp_directory_path() / ("sinew_oracle_" + m.model->getName() + ".sto");
  const std::string arguments = "simulate \"" + (kModels / relativePath).string() +
                                "\" --final-time " + std::to_string(finalTime) +
                                " --accuracy 1e-10 --quiet --overwrite --states \"" +
                                states.string() + "\" > /dev/null";
  REQUIRE(runSinew(arguments) == 0);
  const Storage table = Storage::read(states);
  fs::remove(states);
  REQUIRE(table.getNumRows() > 1);
  CHECK(table.getTime(table.getNumRows() - 1) == doctest::Approx(finalTime).epsilon(1e-12));

  oracle::PeerModel peer = toPeerModel(m.built.spec, m.model->getSystem(),
                                       m.built.functionBasedAxes, /*useEulerAngles=*/true);
  makeAxesIndependent(peer);
  oracle::SimbodyIntegrationPeer simbody(peer, {}, m.state.getQ(), m.state.getU());
  oracle::PeerIntegrationSettings settings;
  settings.accuracy = 1e-10;
  settings.finalTime = finalTime;
  const oracle::PeerIntegrationResult result = simbody.runRungeKuttaMerson(settings);

  const int last = table.getNumRows() - 1;
  for (int i = 0; i < m.model->getNumCoordinates(); ++i) {
    const model::Coordinate& c = m.model->getCoordinate(i);
    CAPTURE(c.getName());
    const double q = table.getValue(last, table.findCoordinateValueColumn(c.getName()));
    const double u = table.getValue(last, table.findCoordinateSpeedColumn(c.getName()));
    CHECK(std::abs(q - result.q[c.getQIndex()]) < 1e-7);
    CHECK(std::abs(u - result.u[c.getUIndex()]) < 1e-7);
  }
}

TEST_CASE("OsimModels: sinew simulate of the pendulum agrees with Simbody") {
  checkSimulateAgainstSimbody("opensim-core/Applications/Forward/tests/resources/pendulum.osim", 10);
}

TEST_CASE("OsimModels: sinew simulate of the double pendulum agrees with Simbody") {
  checkSimulateAgainstSimbody("opensim-models/Models/DoublePendulum/double_pendulum.osim", 5);
}

}  // namespace
}  // namespace sinew::testing
