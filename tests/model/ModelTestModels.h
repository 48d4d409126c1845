#pragma once
// Chapter-2 style models built in C++ through the modeling layer, shared by the
// model tests.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "model/Model.h"

namespace sinew::model::testing {

inline constexpr double kG = 9.80665;

/// Integrates from s to time t (error-controlled, tight accuracy).
inline sinew::State integrate(const Model& m, const sinew::State& s, double t,
                              double accuracy = 1e-10) {
  sinew::RungeKuttaMersonIntegrator integrator(m.getSystem());
  integrator.setAccuracy(accuracy);
  integrator.initialize(s);
  return integrator.stepTo(t, t);
}

/// A fresh empty directory "sinew_<suite>_<name>_<pid>" under the system's temp directory.
inline std::filesystem::path freshDirectory(const std::string& suite, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sinew_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A pendulum: a body of `mass` whose mass center hangs `length` below a pin at
/// the ground origin (the pin's child frame sits `length` above the mass center),
/// central inertia Izz = `centralInertia`. Coordinate "theta" (about Z).
inline Model pendulum(double mass = 2.0, double length = 0.7, double centralInertia = 0.05) {
  Model m("pendulum");
  m.addBody(std::make_unique<Body>("bob", mass, Vec3::Zero(),
                                   Inertia(centralInertia, centralInertia, centralInertia)));
  auto& pin = m.addJoint(std::make_unique<PinJoint>("pin"));
  pin.connect("/ground", Vec3::Zero(), Vec3::Zero(), "/bodyset/bob", Vec3(0, length, 0), Vec3::Zero());
  pin.updCoordinate(0).setName("theta");
  return m;
}

/// Two bodies hanging from pins (each a point-like mass at the end of a link).
inline Model doublePendulum(double m1 = 1.0, double m2 = 0.5, double l1 = 1.0, double l2 = 0.8) {
  Model m("double_pendulum");
  const Inertia small(1e-6, 1e-6, 1e-6);
  m.addBody(std::make_unique<Body>("link1", m1, Vec3::Zero(), small));
  m.addBody(std::make_unique<Body>("link2", m2, Vec3::Zero(), small));
  auto& j1 = m.addJoint(std::make_unique<PinJoint>("shoulder"));
  j1.connect("/ground", Vec3::Zero(), Vec3::Zero(), "/bodyset/link1", Vec3(0, l1, 0), Vec3::Zero());
  j1.updCoordinate(0).setName("q1");
  auto& j2 = m.addJoint(std::make_unique<PinJoint>("elbow"));
  j2.connect("/bodyset/link1", Vec3::Zero(), Vec3::Zero(), "/bodyset/link2", Vec3(0, l2, 0), Vec3::Zero());
  j2.updCoordinate(0).setName("q2");
  return m;
}

/// A block of `mass` on a vertical slider (the slider's X axis turned to ground's
/// Y by the parent frame's orientation), coordinate "height".
inline Model blockOnSlider(double mass = 3.0) {
  Model m("block_on_slider");
  m.addBody(std::make_unique<Body>("block", mass, Vec3::Zero(), Inertia(0.01, 0.01, 0.01)));
  auto& slider = m.addJoint(std::make_unique<SliderJoint>("slide"));
  slider.connect("/ground", Vec3::Zero(), Vec3(0, 0, M_PI / 2), "/bodyset/block", Vec3::Zero(),
                 Vec3(0, 0, M_PI / 2));
  slider.updCoordinate(0).setName("height");
  return m;
}

/// The tug-of-war's skeleton without muscles (guide chapter 2): a 20 kg block on
/// a FreeJoint above ground, half-side 0.05, display meshes kept.
inline Model tugOfWarSkeleton() {
  const double blockMass = 20.0, side = 0.1;
  Model m("tugOfWar");
  m.setCredits("Sinew test model after the OpenSim developer's guide, chapter 2");
  m.updGround().addMesh("ground.vtp");
  m.updGround().addMesh("anchor1.vtp");
  m.updGround().addMesh("anchor2.vtp");
  auto& block = m.addBody(std::make_unique<Body>(
      "block", blockMass, Vec3::Zero(), Inertia::solidBox(blockMass, Vec3(side / 2, side / 2, side / 2))));
  block.addMesh("block.vtp");
  auto& free = m.addJoint(std::make_unique<FreeJoint>("blockToGround"));
  free.connect("/ground", Vec3(0, side / 2, 0), Vec3::Zero(), "/bodyset/block", Vec3::Zero(), Vec3::Zero());
  const char* names[6] = {"xRotation", "yRotation", "zRotation", "xTranslation", "yTranslation", "zTranslation"};
  for (int i = 0; i < 6; ++i) {
    Coordinate& c = free.updCoordinate(i);
    c.setName(std::string("blockToGround_") + names[i]);
    if (i < 3) c.setRange(-M_PI / 2, M_PI / 2);
    else c.setRange(-1, 1);
  }
  m.setGravity(Vec3(0, -kG, 0));
  return m;
}

}  // namespace sinew::model::testing
