// Every model file of tests/data/models (OpenSim's own models and test files,
// versions 1.9 to 4.6) loads, and its bodies' masses and mass centers and its
// coordinate count match tests/data/models/expected.csv, which
// scripts/osim_expected.py wrote with Python's XML parser, independently of
// Sinew's reader. Each model then builds (initSystem), or fails with the clear
// message of a feature listed in kNotBuildableYet.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/osim/OsimReader.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = fs::path(SINEW_TEST_DATA_DIR) / "models";

struct ExpectedBody {
  std::string name;
  double mass = 0;
  Vec3 massCenter = Vec3::Zero();
};
struct ExpectedModel {
  int numCoordinates = -1;
  std::vector<ExpectedBody> bodies;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::map<std::string, ExpectedModel> readExpected() {
  std::ifstream in(kModels / "expected.csv");
  REQUIRE_MESSAGE(in, "cannot open tests/data/models/expected.csv");
  std::map<std::string, ExpectedModel> expected;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::vector<std::string> c = splitCsv(line);
    REQUIRE(c.size() == 7);
    ExpectedModel& m = expected[c[0]];
    if (c[1] == "coordinates")
      m.numCoordinates = std::stoi(c[3]);
    else
      m.bodies.push_back({c[2], std::stod(c[3]), Vec3(std::stod(c[4]), std::stod(c[5]), std::stod(c[6]))});
  }
  return expected;
}

std::vector<fs::path> modelFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kModels))
    if (entry.path().extension() == ".osim") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

/// Models that load but cannot be built yet, with the words their error must contain.
const std::map<std::string, std::string> kNotBuildableYet = {
    {"opensim-core/OpenSim/Simulation/SimbodyEngine/Test/double_pendulum_testReverse.osim",
     "reversed joints are not supported yet"},
    // As the refdata MANIFEST says, OpenSim 4's Thelen2003Muscle refuses this file too
    // (minimum_activation 0 and min_control 1e-5, below the class's 0.01 floor).
    {"opensim-core/Applications/Analyze/tests/resources/arm26.osim",
     "property 'minimum_activation' = 0: must be in [0.01, 1)"},
};

TEST_CASE("ModelLibrary: every model file loads with the masses, mass centers and coordinates the file gives") {
  const std::map<std::string, ExpectedModel> expected = readExpected();
  const std::vector<fs::path> files = modelFiles();
  CHECK(files.size() == expected.size());
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, kModels).generic_string();
    CAPTURE(name);
    const auto it = expected.find(name);
    REQUIRE_MESSAGE(it != expected.end(), "not in expected.csv: rerun scripts/osim_expected.py");
    io::ModelReadResult read = io::readOsim(file, registry);
    REQUIRE(read.model);
    const model::Model& m = *read.model;
    CHECK(m.getNumCoordinates() == it->second.numCoordinates);
    REQUIRE(m.getNumBodies() == static_cast<int>(it->second.bodies.size()));
    for (const ExpectedBody& body : it->second.bodies) {
      CAPTURE(body.name);
      const model::Body& b = m.getBody(body.name);
      CHECK(close(b.getMass(), body.mass));
      for (int k = 0; k < 3; ++k) CHECK(close(b.getMassCenter()[k], body.massCenter[k]));
    }
  }
}

TEST_CASE("ModelLibrary: every model file builds, or names the missing feature") {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  for (const fs::path& file : modelFiles()) {
    const std::string name = fs::relative(file, kModels).generic_string();
    CAPTURE(name);
    io::ModelReadResult read = io::readOsim(file, registry);
    REQUIRE(read.model);
    const auto notYet = kNotBuildableYet.find(name);
    if (notYet == kNotBuildableYet.end()) {
      State s = read.model->initSystem();
      CHECK(s.nu() >= 0);
      CHECK(s.getQ().allFinite());
    } else {
      try {
        read.model->initSystem();
        FAIL("builds now: remove it from kNotBuildableYet");
      } catch (const std::exception& e) {
        CHECK(std::string(e.what()).find(notYet->second) != std::string::npos);
      }
    }
  }
}

}  // namespace
}  // namespace sinew
