// ExternalLoads files: the forces of OpenSim's gait10dof18musc walking example,
// read with their data file and applied to the model. At a data row's time the
// force on the body equals the file's force columns, and its moment about the
// body origin is (p - Bo) x F + torque with the file's centre of pressure p.
#include <doctest/doctest.h>

#include <filesystem>

#include "io/Storage.h"
#include "io/osim/ExternalLoads.h"
#include "io/osim/OsimReader.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(SINEW_TEST_DATA_DIR);
const fs::path kLoads = kData / "externalloads" / "gait10dof18musc_subject01_walk_grf.xml";
const fs::path kModel =
    kData / "models/opensim-core/Applications/CMC/tests/resources/gait10dof18musc_subject01.osim";

TEST_CASE("ExternalLoads: reads the forces and their data file") {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  const io::ExternalLoads loads = io::readExternalLoads(kLoads, registry);
  CHECK(loads.name == "WalkingGRF");
  REQUIRE(loads.forces.size() == 2);
  CHECK(loads.forces[0]->getName() == "right");
  CHECK(loads.forces[1]->getName() == "left");
  CHECK(loads.forces[0]->getData().times.size() == 1501);
  CHECK(loads.warnings.empty());
}

TEST_CASE("ExternalLoads: the applied force and moment match the data at a row's time") {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  io::ExternalLoads loads = io::readExternalLoads(kLoads, registry);
  io::ModelReadResult withLoads = io::readOsim(kModel, registry);
  io::ModelReadResult without = io::readOsim(kModel, registry);
  for (auto& f : loads.forces) withLoads.model->addForce(std::move(f));
  State s = withLoads.model->initSystem();
  State s0 = without.model->initSystem();

  const Storage data = Storage::read(kData / "externalloads" / "gait10dof18musc_subject01_walk_grf.mot");
  const int row = 20;  // t = 0.034 s: the right foot carries most of the weight
  s.setTime(data.getTime(row));
  s0.setTime(data.getTime(row));
  const System& system = withLoads.model->getSystem();
  const BodyIndex calcn = withLoads.model->getBodyIndex("calcn_r");
  system.realize(s, Stage::Dynamics);
  without.model->getSystem().realize(s0, Stage::Dynamics);
  const SpatialVec applied = system.getAppliedForces(s).bodyForces_G[calcn] -
                             without.model->getSystem().getAppliedForces(s0).bodyForces_G[calcn];

  auto column = [&](const char* label) { return data.getValue(row, data.requireColumn(label)); };
  const Vec3 F(column("ground_force_vx"), column("ground_force_vy"), column("ground_force_vz"));
  const Vec3 p(column("ground_force_px"), column("ground_force_py"), column("ground_force_pz"));
  const Vec3 T(column("ground_torque_x"), column("ground_torque_y"), column("ground_torque_z"));
  REQUIRE(F.norm() > 100);
  const Vec3 p_GBo = system.getTree().getBodyTransform(s, calcn).p();
  CHECK((applied.tail<3>() - F).norm() < 1e-9 * F.norm());
  const Vec3 M = (p - p_GBo).cross(F) + T;
  CHECK((applied.head<3>() - M).norm() < 1e-9 * std::max(1.0, M.norm()));
}

TEST_CASE("ExternalLoads: errors name the file") {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  CHECK_THROWS_WITH_AS(io::readExternalLoads(kModel, registry),
                       doctest::Contains("holds no <ExternalLoads>"), io::OsimError);
}

}  // namespace
}  // namespace sinew
