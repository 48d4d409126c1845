// MuscleAnalysis on a tug-of-war with a rotating arm: every column against the
// muscle's getters at the recorded states, moment arms against finite differences
// of the path length, velocities against finite differences in time, the power and
// force identities, the lists and their errors, and OpenSim's file names.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "model/ComponentRegistry.h"
#include "model/Manager.h"
#include "model/Muscles.h"
#include "model/analyses/MuscleAnalysis.h"
#include "tests/model/ModelTestModels.h"

using namespace sinew::model;
using sinew::State;
using sinew::Storage;
using sinew::Vec3;

namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kOptimalFiberLength = 0.25, kMaxContractionVelocity = 10;  // Thelen's default

/// A block on a horizontal slider "x" carrying an arm on a pin "phi" (about z);
/// two Thelen muscles pull the arm's ends towards anchors at x = -0.35 and +0.35,
/// so both path lengths depend on x and phi. "right" is pennated (0.2 rad).
Model tugOfWarWithArm() {
  Model m("tugOfWarArm");
  m.addBody(std::make_unique<Body>("block", 20.0, Vec3::Zero(), sinew::Inertia(0.1, 0.1, 0.1)));
  m.addBody(std::make_unique<Body>("arm", 2.0, Vec3::Zero(), sinew::Inertia(0.5, 0.5, 0.5)));
  auto& slider = m.addJoint(std::make_unique<SliderJoint>("slide"));
  slider.connect("/ground", Vec3(0, 0.05, 0), Vec3::Zero(), "/bodyset/block", Vec3::Zero(), Vec3::Zero());
  slider.updCoordinate(0).setName("x");
  auto& pin = m.addJoint(std::make_unique<PinJoint>("hinge"));
  pin.connect("/bodyset/block", Vec3::Zero(), Vec3::Zero(), "/bodyset/arm", Vec3::Zero(), Vec3::Zero());
  pin.updCoordinate(0).setName("phi");
  for (int side : {-1, 1}) {
    auto muscle = std::make_unique<Thelen2003Muscle>(side < 0 ? "left" : "right", 1000.0, kOptimalFiberLength,
                                                     0.1, side < 0 ? 0.0 : 0.2);
    muscle->updGeometryPath().appendNewPathPoint("origin", "/ground", Vec3(0.35 * side, 0.05, 0.0));
    muscle->updGeometryPath().appendNewPathPoint("insertion", "/bodyset/arm", Vec3(0.05 * side, 0.04, 0.0));
    m.addForce(std::move(muscle));
  }
  return m;
}

const Muscle& muscle(const Model& m, const std::string& name) {
  return static_cast<const Muscle&>(m.getForce(name));
}

double value(const Storage& t, int row, const std::string& label) {
  return t.getValue(row, t.requireColumn(label));
}

/// The default state, excitations left 0.6 and right 0.3, muscles equilibrated.
State excitedState(const Model& m, State s) {
  muscle(m, "left").setControl(s, 0.6);
  muscle(m, "right").setControl(s, 0.3);
  equilibrateMuscles(m, s);
  return s;
}

constexpr double kReportInterval = 2e-4;

/// Runs 0.2 s, recording every kReportInterval at a tight accuracy.
sinew::Trajectory run(const Model& m, const State& s0) {
  Manager manager(m);
  manager.setIntegratorAccuracy(1e-10);
  manager.setReportInterval(kReportInterval);
  manager.integrate(s0, 0.2);
  return manager.getTrajectory();
}

State stateAt(const sinew::Trajectory& tr, int k, State probe) {
  probe.setTime(tr.time[size_t(k)]);
  probe.setQ(tr.getQ(k));
  probe.setU(tr.getU(k));
  probe.setZ(tr.getZ(k));
  return probe;
}

}  // namespace

TEST_CASE("MuscleAnalysis: every column is the muscle's getter at the recorded state") {
  Model m = tugOfWarWithArm();
  auto& analysis = m.addAnalysis(std::make_unique<MuscleAnalysis>());
  const State s0 = excitedState(m, m.initSystem());
  const sinew::Trajectory tr = run(m, s0);

  const Storage& length = analysis.getStorage("Length");
  REQUIRE(length.getNumRows() == tr.size());
  CHECK(length.getColumnLabels() == std::vector<std::string>{"left", "right"});
  CHECK(analysis.getNumStorages() == 18 + 2 * 2);  // the quantities, MomentArm_ and Moment_ of x, phi
  CHECK(analysis.getStorage("PennationAngle").isInDegrees());
  CHECK_FALSE(length.isInDegrees());
  const double phiTravel = std::abs(tr.getQ(tr.size() - 1)[m.getCoordinate("phi").getQIndex()]);
  CHECK(phiTravel > 0.02);  // the arm turned: moment arms about phi change along the run

  for (int k = 0; k < tr.size(); k += 20) {
    const State s = stateAt(tr, k, s0);
    for (const std::string name : {"left", "right"}) {
      CAPTURE(k);
      CAPTURE(name);
      const Muscle& mu = muscle(m, name);
      auto column = [&](const char* table) { return value(analysis.getStorage(table), k, name); };
      CHECK(analysis.getStorage("Length").getTime(k) == tr.time[size_t(k)]);
      CHECK(column("Length") == doctest::Approx(mu.getLength(s)).epsilon(1e-14));
      CHECK(column("FiberLength") == doctest::Approx(mu.getFiberLength(s)).epsilon(1e-14));
      CHECK(column("NormalizedFiberLength") == doctest::Approx(mu.getNormalizedFiberLength(s)).epsilon(1e-14));
      CHECK(column("TendonLength") == doctest::Approx(mu.getTendonLength(s)).epsilon(1e-14));
      CHECK(column("PennationAngle") == doctest::Approx(mu.getPennationAngle(s) * kDeg).epsilon(1e-14));
      CHECK(column("FiberVelocity") == doctest::Approx(mu.getFiberVelocity(s)).epsilon(1e-12).scale(1e-12));
      CHECK(column("TendonForce") == doctest::Approx(mu.getTendonForce(s)).epsilon(1e-14));
      CHECK(column("FiberForce") == doctest::Approx(mu.getFiberForce(s)).epsilon(1e-14));
      CHECK(column("ActiveFiberForce") == doctest::Approx(mu.getActiveFiberForce(s)).epsilon(1e-14));
      CHECK(column("PassiveFiberForce") == doctest::Approx(mu.getPassiveFiberForce(s)).epsilon(1e-14).scale(1e-12));
      CHECK(column("MuscleActuatorPower") == doctest::Approx(mu.getPower(s)).epsilon(1e-12).scale(1e-9));
      for (const char* c : {"x", "phi"}) {
        const double arm = mu.computeMomentArm(s, m.getCoordinate(c));
        CHECK(column(("MomentArm_" + std::string(c)).c_str()) == doctest::Approx(arm).epsilon(1e-14));
        CHECK(column(("Moment_" + std::string(c)).c_str()) ==
              doctest::Approx(arm * mu.getTendonForce(s)).epsilon(1e-14));
      }
    }
  }
}

TEST_CASE("MuscleAnalysis: lengths, forces and powers obey the muscle's identities") {
  Model m = tugOfWarWithArm();
  auto& analysis = m.addAnalysis(std::make_unique<MuscleAnalysis>());
  analysis.setInDegrees(false);
  const State s0 = excitedState(m, m.initSystem());
  const sinew::Trajectory tr = run(m, s0);
  auto table = [&](const char* name) -> const Storage& { return analysis.getStorage(name); };
  CHECK_FALSE(table("PennationAngle").isInDegrees());
  const int ux = m.getCoordinate("x").getUIndex(), uphi = m.getCoordinate("phi").getUIndex();
  for (int k = 0; k < tr.size(); ++k)
    for (const std::string name : {"left", "right"}) {
      CAPTURE(k);
      CAPTURE(name);
      auto v = [&](const char* t) { return value(table(t), k, name); };
      const double cosPhi = std::cos(v("PennationAngle"));
      CHECK(v("Length") == doctest::Approx(v("TendonLength") + v("FiberLength") * cosPhi).epsilon(1e-12));
      CHECK(v("NormalizedFiberLength") == doctest::Approx(v("FiberLength") / kOptimalFiberLength).epsilon(1e-12));
      CHECK(v("NormFiberVelocity") * kOptimalFiberLength * kMaxContractionVelocity ==
            doctest::Approx(v("FiberVelocity")).epsilon(1e-12).scale(1e-12));
      // The fiber force projected on the tendon is the tendon force (Hill model in series).
      CHECK(v("FiberForce") == doctest::Approx(v("ActiveFiberForce") + v("PassiveFiberForce")).epsilon(1e-12));
      CHECK(v("ActiveFiberForceAlongTendon") + v("PassiveFiberForceAlongTendon") ==
            doctest::Approx(v("TendonForce")).epsilon(1e-7));
      CHECK(v("FiberActivePower") == doctest::Approx(-v("ActiveFiberForce") * v("FiberVelocity")).epsilon(1e-12).scale(1e-9));
      CHECK(v("FiberPassivePower") == doctest::Approx(-v("PassiveFiberForce") * v("FiberVelocity")).epsilon(1e-12).scale(1e-9));
      // Path power: dL/dt = -(r_x u_x + r_phi u_phi), so -T dL/dt = T (r . u).
      const double rDotU = v("MomentArm_x") * tr.getU(k)[ux] + v("MomentArm_phi") * tr.getU(k)[uphi];
      CHECK(v("MuscleActuatorPower") == doctest::Approx(v("TendonForce") * rDotU).epsilon(1e-10).scale(1e-9));
      CHECK(v("Moment_phi") == doctest::Approx(v("MomentArm_phi") * v("TendonForce")).epsilon(1e-14));
    }
  // Velocities against central differences of the recorded lengths and angle at h
  // and 2h, Richardson-extrapolated (error O(h^4)).
  const double h = kReportInterval;
  double largestFiberSpeed = 0;
  int skipped = 0;
  for (int k = 2; k + 2 < tr.size(); ++k)
    for (const std::string name : {"left", "right"}) {
      CAPTURE(k);
      CAPTURE(name);
      auto v = [&](const char* t, int row) { return value(table(t), row, name); };
      auto rate = [&](const char* t) {
        const double fd1 = (v(t, k + 1) - v(t, k - 1)) / (2 * h), fd2 = (v(t, k + 2) - v(t, k - 2)) / (4 * h);
        return (4 * fd1 - fd2) / 3;
      };
      largestFiberSpeed = std::max(largestFiberSpeed, std::abs(v("FiberVelocity", k)));
      // The force-velocity curve's slope jumps at vM = 0, so the velocity has a kink
      // there and the differences are only O(h) across it: skip those stencils.
      bool crossesZero = false;
      for (int j = k - 2; j < k + 2; ++j)
        crossesZero = crossesZero || v("FiberVelocity", j) * v("FiberVelocity", j + 1) <= 0;
      if (crossesZero) {
        ++skipped;
        continue;
      }
      // Tolerances: the fast first milliseconds of activation (FD error ~6e-5
      // relative) and the integration error of the lengths over h (~1e-5 W).
      CHECK(v("FiberVelocity", k) == doctest::Approx(rate("FiberLength")).epsilon(2e-4).scale(1e-2));
      CHECK(v("PennationAngularVelocity", k) ==
            doctest::Approx(rate("PennationAngle")).epsilon(2e-4).scale(1e-2));
      CHECK(v("TendonPower", k) ==
            doctest::Approx(-v("TendonForce", k) * rate("TendonLength")).epsilon(1e-4).scale(1.0));
    }
  CHECK(largestFiberSpeed > 0.01);  // the fibers moved
  CHECK(skipped < 10);
}

TEST_CASE("MuscleAnalysis: moment arms are -dL/dq by finite differences of its Length column") {
  Model m = tugOfWarWithArm();
  auto& analysis = m.addAnalysis(std::make_unique<MuscleAnalysis>());
  State s = m.initSystem();
  const double h = 1e-6;
  auto recordAt = [&](double x, double phi) {
    m.getCoordinate("x").setValue(s, x);
    m.getCoordinate("phi").setValue(s, phi);
    analysis.begin(s);  // records s as its only row
  };
  for (double x : {-0.05, 0.0, 0.08})
    for (double phi : {-0.6, 0.0, 0.4}) {
      recordAt(x, phi);
      std::vector<double> armX, armPhi;
      for (const char* name : {"left", "right"}) {
        armX.push_back(value(analysis.getStorage("MomentArm_x"), 0, name));
        armPhi.push_back(value(analysis.getStorage("MomentArm_phi"), 0, name));
      }
      auto lengths = [&](double dx, double dphi) {
        recordAt(x + dx, phi + dphi);
        return std::vector<double>{value(analysis.getStorage("Length"), 0, "left"),
                                   value(analysis.getStorage("Length"), 0, "right")};
      };
      const auto xPlus = lengths(h, 0), xMinus = lengths(-h, 0);
      const auto phiPlus = lengths(0, h), phiMinus = lengths(0, -h);
      for (size_t i = 0; i < 2; ++i) {
        CAPTURE(x);
        CAPTURE(phi);
        CAPTURE(i);
        CHECK(armX[i] == doctest::Approx(-(xPlus[i] - xMinus[i]) / (2 * h)).epsilon(1e-7));
        CHECK(armPhi[i] == doctest::Approx(-(phiPlus[i] - phiMinus[i]) / (2 * h)).epsilon(1e-6).scale(1e-9));
        CHECK(std::abs(armPhi[i]) > 1e-3);
      }
    }
}

TEST_CASE("MuscleAnalysis: muscle_list, moment_arm_coordinate_list and compute_moments select the tables") {
  Model m = tugOfWarWithArm();
  auto& analysis = m.addAnalysis(std::make_unique<MuscleAnalysis>());
  analysis.setMuscles({"right"});
  analysis.setCoordinates({"phi"});
  const State s = m.initSystem();
  analysis.begin(s);
  CHECK(analysis.getNumStorages() == 18 + 2);
  CHECK(analysis.getStorage("FiberLength").getColumnLabels() == std::vector<std::string>{"right"});
  CHECK_NOTHROW(analysis.getStorage("MomentArm_phi"));
  CHECK_NOTHROW(analysis.getStorage("Moment_phi"));
  CHECK_THROWS_WITH_AS(analysis.getStorage("MomentArm_x"), doctest::Contains("no storage named 'MomentArm_x'"),
                       std::invalid_argument);
  CHECK(analysis.getStorage(0).getName() == "PennationAngle");
  CHECK(analysis.getStorage(17).getName() == "MuscleActuatorPower");

  analysis.setComputeMoments(false);
  analysis.begin(s);
  CHECK(analysis.getNumStorages() == 18);

  auto beginError = [&] {
    try {
      analysis.begin(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  analysis.setMuscles({"biceps"});
  const std::string unknownMuscle = beginError();
  CHECK(unknownMuscle.find("property 'muscle_list'") != std::string::npos);
  CHECK(unknownMuscle.find("names 'biceps', which is not a muscle") != std::string::npos);
  CHECK(unknownMuscle.find("its muscles: left, right") != std::string::npos);
  analysis.setMuscles({"all"});
  analysis.setComputeMoments(true);
  analysis.setCoordinates({"knee"});
  const std::string unknownCoordinate = beginError();
  CHECK(unknownCoordinate.find("property 'moment_arm_coordinate_list'") != std::string::npos);
  CHECK(unknownCoordinate.find("knee") != std::string::npos);

  // The registry makes it by OpenSim's tag, with OpenSim's properties.
  const ComponentRegistry registry = ComponentRegistry::standard();
  auto made = registry.create("MuscleAnalysis");
  CHECK(std::string(made->category()) == "Analysis");
  for (const char* p : {"muscle_list", "moment_arm_coordinate_list", "compute_moments", "in_degrees"})
    CHECK(made->findProperty(p) != nullptr);
}

TEST_CASE("MuscleAnalysis: printResults writes OpenSim's file names and reads back") {
  Model m = tugOfWarWithArm();
  auto& analysis = m.addAnalysis(std::make_unique<MuscleAnalysis>());
  const State s0 = excitedState(m, m.initSystem());
  Manager manager(m);
  manager.setReportInterval(0.01);
  manager.integrate(s0, 0.05);
  const auto dir = sinew::model::testing::freshDirectory("muscle_analysis", "print");
  analysis.printResults("tug", dir);
  std::vector<std::string> suffixes = MuscleAnalysis::getQuantityNames();
  for (const char* extra : {"MomentArm_x", "MomentArm_phi", "Moment_x", "Moment_phi"}) suffixes.push_back(extra);
  for (const std::string& suffix : suffixes) {
    CAPTURE(suffix);
    CHECK(std::filesystem::exists(dir / ("tug_MuscleAnalysis_" + suffix + ".sto")));
  }
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 22);
  const Storage back = Storage::read(dir / "tug_MuscleAnalysis_PennationAngle.sto");
  CHECK(back.getName() == "PennationAngle");
  CHECK(back.isInDegrees());
  CHECK(back.getColumnLabels() == std::vector<std::string>{"left", "right"});
  CHECK(back.getData() == analysis.getStorage("PennationAngle").getData());
  CHECK(value(back, 0, "right") > 10.0);  // 0.2 rad or more, in degrees
  CHECK_THROWS_WITH_AS(analysis.printResults("tug", dir), doctest::Contains("already exists"), std::runtime_error);
  std::filesystem::remove_all(dir);
}
