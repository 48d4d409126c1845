// The modeling layer's contact (model/Contact.h): geometry in the ContactGeometrySet,
// ElasticFoundationForce and HuntCrossleyForce built from their parameter sets, what
// ForceReporter records of them (OpenSim's labels; the spatial force on each body
// about its origin, in ground; the contact points when asked), and the errors for
// bad input, each naming the component and the property.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "contact/ContactTriangleMesh.h"
#include "model/Manager.h"
#include "model/Model.h"
#include "model/analyses/ForceReporter.h"

namespace model = sinew::model;
namespace fs = std::filesystem;
using sinew::ContactMaterial;
using sinew::Vec3;

namespace {

const fs::path kBlockMesh = fs::path(SINEW_TEST_DATA_DIR) / "meshes/blockMesh.obj";
constexpr double kMass = 20, kHalfSide = 0.05, kFaceArea = 0.01;  // the 0.1 m block
constexpr double kStiffness = 1e7;

/// A 20 kg block (blockMesh.obj) on a FreeJoint above a floor (a half-space whose
/// inside is -y), touching it through an elastic foundation named "contact".
model::Model blockOnFloor(const ContactMaterial& material = {kStiffness, 0.1, 0.2, 0.2, 0.01}) {
  // (dissipation 0.1 s/m as the tug-of-war's; the settling test damps more)
  model::Model m("block");
  m.addBody(std::make_unique<model::Body>("block", kMass, Vec3::Zero(),
                                          sinew::Inertia::solidBox(kMass, Vec3(0.1, 0.1, 0.1))));
  auto& joint = m.addJoint(std::make_unique<model::FreeJoint>("free"));
  joint.connect("/ground", Vec3::Zero(), Vec3::Zero(), "/bodyset/block", Vec3::Zero(), Vec3::Zero());
  m.addContactGeometry(std::make_unique<model::ContactHalfSpace>("floor", "/ground", Vec3::Zero(),
                                                                 Vec3(0, 0, -M_PI / 2)));
  m.addContactGeometry(std::make_unique<model::ContactMesh>("cube", "/bodyset/block", kBlockMesh.string()));
  auto contact = std::make_unique<model::ElasticFoundationForce>("contact");
  contact->addContactParameters({"cube", "floor"}, material);
  m.addForce(std::move(contact));
  return m;
}

/// The block at rest at (x, y, z) = (0.2, half side - depth, -0.1).
sinew::State restingAt(model::Model& m, double depth) {
  sinew::State s = m.initSystem();
  m.getCoordinate(3).setValue(s, 0.2, false);
  m.getCoordinate(4).setValue(s, kHalfSide - depth, false);
  m.getCoordinate(5).setValue(s, -0.1, false);
  return s;
}

std::vector<double> recordOf(const model::Force& f, const sinew::State& s) {
  std::vector<double> values;
  f.getRecordValues(s, values);
  return values;
}

std::string errorOf(model::Model& m) {
  try {
    m.initSystem();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("model contact: a block pressed to depth d reports k A d up on the block and down on ground") {
  model::Model m = blockOnFloor();
  const double depth = 1e-3;
  const sinew::State s = restingAt(m, depth);
  const model::Force& contact = m.getForce("contact");
  const std::vector<std::string> labels = contact.getRecordLabels();
  std::vector<std::string> expected;
  for (const char* body : {"block", "ground"})
    for (const char* quantity : {"force", "torque"})
      for (const char* axis : {"X", "Y", "Z"}) expected.push_back(std::string("contact.") + body + "." + quantity + "." + axis);
  CHECK(labels == expected);
  const std::vector<double> v = recordOf(contact, s);
  REQUIRE(v.size() == 12);
  const double kAd = kStiffness * kFaceArea * depth;  // every spring of the bottom face at depth d
  CHECK(v[1] == doctest::Approx(kAd).epsilon(1e-12));
  CHECK(std::abs(v[0]) < 1e-9 * kAd);
  CHECK(std::abs(v[2]) < 1e-9 * kAd);
  // About the block's centre the springs' forces balance (the face is centred).
  for (int i = 3; i < 6; ++i) CHECK(std::abs(v[i]) < 1e-9 * kAd);
  // Ground: the opposite force, its moment about ground's origin r x F at (0.2, ., -0.1).
  CHECK(v[7] == -v[1]);
  CHECK(v[9] == doctest::Approx(0.1 * v[7]).epsilon(1e-12));   // tx = y Fz - z Fy = 0.1 Fy
  CHECK(v[11] == doctest::Approx(0.2 * v[7]).epsilon(1e-12));  // tz = x Fy
}

TEST_CASE("model contact: the block settles at depth m g / (k A) and ForceReporter records its points") {
  // Dissipation 10 s/m: about 0.7 of critical damping for the block on k A = 1e5 N/m.
  model::Model m = blockOnFloor({kStiffness, 10, 0, 0, 0});
  auto& reporter = m.addAnalysis(std::make_unique<model::ForceReporter>());
  reporter.setIncludeContactPoints(true);
  const double settled = kMass * 9.80665 / (kStiffness * kFaceArea);
  sinew::State s = restingAt(m, settled * 0.5);
  model::Manager manager(m);
  manager.setIntegratorAccuracy(1e-7);
  const sinew::State final = manager.integrate(s, 1.0);
  CHECK(kHalfSide - m.getCoordinate(4).getValue(final) == doctest::Approx(settled).epsilon(1e-4));
  const sinew::Storage& table = reporter.getForceStorage();
  const int last = table.getNumRows() - 1;
  CHECK(table.getValue(last, table.requireColumn("contact.block.force.Y")) ==
        doctest::Approx(kMass * 9.80665).epsilon(1e-4));
  // The contact point: under the block's centre, on the floor's surface.
  CHECK(table.getValue(last, table.requireColumn("contact.block.point.X")) == doctest::Approx(0.2).epsilon(1e-9));
  CHECK(std::abs(table.getValue(last, table.requireColumn("contact.block.point.Y"))) < 1e-12);
  CHECK(table.getValue(last, table.requireColumn("contact.block.point.Z")) == doctest::Approx(-0.1).epsilon(1e-9));
  CHECK(table.getValue(last, table.requireColumn("contact.ground.point.X")) ==
        table.getValue(last, table.requireColumn("contact.block.point.X")));
  // Before the block touches (the first row is in contact here), a lifted block has
  // no point: NaN, and no force.
  sinew::State lifted = restingAt(m, -0.01);
  const auto& contact = static_cast<const model::ContactForce&>(m.getForce("contact"));
  std::vector<double> points;
  contact.getContactPointValues(lifted, points);
  REQUIRE(points.size() == 6);
  for (double p : points) CHECK(std::isnan(p));
  for (double f : recordOf(contact, lifted)) CHECK(f == 0.0);
}

TEST_CASE("model contact: Hunt-Crossley sphere on a half-space follows (4/3) sqrt(R) k^(3/2) x^(3/2)") {
  model::Model m("ball");
  m.addBody(std::make_unique<model::Body>("ball", 1.0, Vec3::Zero(), sinew::Inertia(0.1, 0.1, 0.1)));
  auto& joint = m.addJoint(std::make_unique<model::SliderJoint>("drop"));
  joint.connect("/ground", Vec3::Zero(), Vec3(0, 0, M_PI / 2), "/bodyset/ball", Vec3::Zero(), Vec3(0, 0, M_PI / 2));
  const double radius = 0.5, stiffness = 1e6, depth = 2e-3;
  m.addContactGeometry(std::make_unique<model::ContactHalfSpace>("floor", "/ground", Vec3::Zero(), Vec3(0, 0, -M_PI / 2)));
  m.addContactGeometry(std::make_unique<model::ContactSphere>("sphere", "/bodyset/ball", radius));
  auto hc = std::make_unique<model::HuntCrossleyForce>("contact");
  hc->addContactParameters({"sphere", "floor"}, {stiffness, 0.5, 0, 0, 0});
  m.addForce(std::move(hc));
  sinew::State s = m.initSystem();
  m.getCoordinate(0).setValue(s, radius - depth);
  const std::vector<double> v = recordOf(m.getForce("contact"), s);
  REQUIRE(v.size() == 12);
  // Two equal materials in series: k = k^(2/3) / 2 in Simbody's units.
  const double k = std::pow(stiffness, 2.0 / 3.0) / 2;
  CHECK(v[1] == doctest::Approx(4.0 / 3.0 * std::sqrt(radius) * std::pow(k, 1.5) * std::pow(depth, 1.5)).epsilon(1e-12));
  CHECK(v[7] == -v[1]);
}

TEST_CASE("model contact: bad geometry and parameters are refused naming the component") {
  {
    model::Model m = blockOnFloor();
    static_cast<model::ContactForce&>(m.updForce(0)).updContactParameters(0).setGeometry({"cube", "flor"});
    const std::string error = errorOf(m);
    CHECK(error.find("ElasticFoundationForce 'contact'") != std::string::npos);
    CHECK(error.find("'flor' is not in the model's ContactGeometrySet (it has: floor, cube)") != std::string::npos);
  }
  {
    model::Model m = blockOnFloor();
    static_cast<model::ContactForce&>(m.updForce(0)).updContactParameters(0).setGeometry({"cube", "floor", "cube"});
    CHECK(errorOf(m).find("geometry 'cube' is listed twice") != std::string::npos);
  }
  {
    model::Model m = blockOnFloor({-1, 0, 0, 0, 0});
    const std::string error = errorOf(m);
    CHECK(error.find("ElasticFoundationForce::ContactParameters") != std::string::npos);
    CHECK(error.find("stiffness") != std::string::npos);
  }
  {
    model::Model m = blockOnFloor();
    static_cast<model::ContactMesh&>(m.updContactGeometry("cube")).setFilename("no_such_mesh.obj");
    const std::string error = errorOf(m);
    CHECK(error.find("ContactMesh 'cube'") != std::string::npos);
    CHECK(error.find("no_such_mesh.obj") != std::string::npos);
  }
  {
    // A unit cube without its top: not closed, refused naming the file and an open edge.
    const fs::path broken = fs::temp_directory_path() / "sinew_model_contact_open.obj";
    std::ofstream(broken) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                             "f 1 4 3\nf 1 3 2\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                             "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    model::Model m = blockOnFloor();
    static_cast<model::ContactMesh&>(m.updContactGeometry("cube")).setFilename(broken.string());
    const std::string error = errorOf(m);
    CAPTURE(error);
    CHECK(error.find("ContactMesh 'cube'") != std::string::npos);
    CHECK(error.find(broken.string()) != std::string::npos);
    CHECK(error.find("edge") != std::string::npos);
    fs::remove(broken);
  }
  {
    model::Model m = blockOnFloor();
    m.addContactGeometry(std::make_unique<model::ContactSphere>("ball", "/bodyset/block", 0.0));
    CHECK(errorOf(m).find("ContactSphere 'ball': property 'radius'") != std::string::npos);
  }
  {
    model::Model m = blockOnFloor();
    static_cast<model::ContactForce&>(m.updForce(0)).setTransitionVelocity(0);
    CHECK(errorOf(m).find("transition_velocity") != std::string::npos);
  }
  {
    model::Model m = blockOnFloor();
    m.addContactGeometry(std::make_unique<model::ContactHalfSpace>("wall", "/bodyset/nothing"));
    static_cast<model::ContactForce&>(m.updForce(0)).updContactParameters(0).addGeometry("wall");
    const std::string error = errorOf(m);
    CHECK(error.find("ContactHalfSpace 'wall'") != std::string::npos);
    CHECK(error.find("/bodyset/nothing") != std::string::npos);
  }
  // Labels need the build (they name the geometries' frames).
  model::Model unbuilt = blockOnFloor();
  CHECK_THROWS_WITH_AS(unbuilt.getForce("contact").getRecordLabels(), doctest::Contains("initSystem"), std::logic_error);
}

TEST_CASE("model contact: a mesh given in memory is used, and copies of the model share it") {
  model::Model m = blockOnFloor();
  auto mesh = sinew::ContactTriangleMesh::fromFile(kBlockMesh);
  auto& cube = static_cast<model::ContactMesh&>(m.updContactGeometry("cube"));
  cube.setFilename("only_a_label.obj");
  cube.setMesh(mesh);
  model::Model copy = m;
  const sinew::State s = restingAt(copy, 1e-3);
  CHECK(recordOf(copy.getForce("contact"), s)[1] == doctest::Approx(kStiffness * kFaceArea * 1e-3).epsilon(1e-12));
  CHECK(static_cast<const model::ContactMesh&>(copy.getContactGeometry("cube")).loadMesh() == mesh);
}
