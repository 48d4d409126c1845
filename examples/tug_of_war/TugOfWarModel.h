#pragma once
// The tug-of-war of the OpenSim Developer's Guide, chapter 2, built in steps:
// the program of exercise N calls the builders of exercises 1..N in order, and
// buildExerciseModel(N) does the same for the tests.
//
//   exercise 1  createModel()          an empty model named "tugOfWar" (guide 2.2)
//   exercise 2  addGroundGeometry()    display meshes on ground (2.3)
//   exercise 3  addBlock()             a 20 kg block on a FreeJoint (2.5-2.7)
//   exercise 4  defineGravity()        gravity along -y (2.8)
//   exercise 5  addMuscles()           two Thelen2003Muscles and their controller (2.14-2.16)
//   exercise 7  addPrescribedForce()   a force pushing the block along x (2.18)
// Exercise 6 (contact) and 8 (the constraint) are not built yet: without contact
// the block falls through the floor, as in the guide's exercises 4 and 5.
//
// Parameters: where the guide (OpenSim 2.0) and OpenSim 4.5's TugOfWar_Complete
// differ, the values are 4.5's (the model OpenSim 4.5.2 prints); each such value
// says what the guide had.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "model/Model.h"
#include "model/Muscles.h"

namespace sinew::examples::tug_of_war {

namespace model = sinew::model;

inline constexpr double kGravity = 9.80665;        // m/s^2, along -y (guide 2.8)
inline constexpr double kBlockMass = 20.0;         // kg
inline constexpr double kBlockSideLength = 0.1;    // m
inline constexpr double kFinalTime = 3.0;          // s (4.5; the guide's code ran 4 s)
inline constexpr double kIntegratorAccuracy = 1e-4;  // Runge-Kutta-Merson (guide 2.11)

// The block's default position, x and y translations of the FreeJoint (4.5; the
// guide set x = 0.1 with x-speed 0.1 and y = 0.06 in the state). 4.5's y is the
// block resting on its contact floor, 1.96 mm deep; kept though contact is absent.
inline constexpr double kDefaultX = 0.2;
inline constexpr double kDefaultY = -0.0019613299999999998;

// Muscles (4.5; the guide had optimal fiber length 0.1, tendon slack length 0.2,
// activation/deactivation time constants 0.0001/1 and default fiber length 0.1;
// 4.5 keeps the Thelen2003Muscle defaults 0.015/0.05).
inline constexpr double kMaxIsometricForce = 1000.0;  // N
inline constexpr double kOptimalFiberLength = 0.25;   // m, also the default fiber length
inline constexpr double kTendonSlackLength = 0.1;     // m
inline constexpr double kPennationAngle = 0.0;        // rad

/// The excitations (guide 2.15): muscle1 ramps 1 -> 0 and muscle2 0.05 -> 1 over
/// the run (4.5; the guide's muscle2 ramped with slope 1/T to 1.05).
inline constexpr double kExcitation1Start = 1.0, kExcitation1Slope = -1.0 / kFinalTime;
inline constexpr double kExcitation2Start = 0.05, kExcitation2Slope = 0.95 / kFinalTime;

/// The prescribed force's x component ramps 0 -> 3 m g over the run, expressed in
/// ground, applied at the block's origin (4.5; the guide pushed with -3 m g and
/// moved the point of application from 0 to 0.1 along the block's x).
inline constexpr double kPushAtFinalTime = 3.0 * kBlockMass * kGravity;  // N

inline const char* const kBlockJointName = "blockToGround";
/// The FreeJoint's coordinates in its order (three rotations, three translations).
inline const char* const kCoordinateNames[6] = {
    "blockToGround_xRotation",    "blockToGround_yRotation",    "blockToGround_zRotation",
    "blockToGround_xTranslation", "blockToGround_yTranslation", "blockToGround_zTranslation"};

/// Exercise 1 (guide 2.2): the model and its name.
inline model::Model createModel() { return model::Model("tugOfWar"); }

/// Exercise 2 (guide 2.3): display geometry on ground (the meshes are not shipped;
/// they only name what a viewer would draw).
inline void addGroundGeometry(model::Model& m) {
  m.updGround().addMesh("ground.vtp");
  m.updGround().addMesh("anchor1.vtp");
  m.updGround().addMesh("anchor2.vtp");
}

/// Exercise 3 (guide 2.5-2.7): the block, a FreeJoint half a side above ground's
/// origin, its coordinates named, with the guide's ranges and 4.5's defaults.
inline void addBlock(model::Model& m) {
  // As 4.5's example: Inertia::brick of the side lengths (which it reads as half
  // lengths), i.e. 0.1333 kg m^2 about each axis, the inertia of a 0.2 m cube.
  const double side = kBlockSideLength;
  auto& block = m.addBody(std::make_unique<model::Body>(
      "block", kBlockMass, Vec3::Zero(), Inertia::solidBox(kBlockMass, Vec3(side, side, side))));
  block.addMesh("block.vtp");
  auto& joint = m.addJoint(std::make_unique<model::FreeJoint>(kBlockJointName));
  joint.connect("/ground", Vec3(0, side / 2, 0), Vec3::Zero(), "/bodyset/block", Vec3::Zero(), Vec3::Zero());
  for (int i = 0; i < 6; ++i) {
    model::Coordinate& c = joint.updCoordinate(i);
    c.setName(kCoordinateNames[i]);
    if (i < 3) c.setRange(-M_PI / 2, M_PI / 2);
    else c.setRange(-1, 1);
  }
  joint.updCoordinate(3).setDefaultValue(kDefaultX);
  joint.updCoordinate(4).setDefaultValue(kDefaultY);
}

/// Exercise 4 (guide 2.8): gravity along -y.
inline void defineGravity(model::Model& m) { m.setGravity(Vec3(0, -kGravity, 0)); }

/// Exercise 5 (guide 2.14-2.16): two opposing muscles from anchors on ground to the
/// block's faces, and a PrescribedController ramping their excitations; each
/// muscle's default activation is its excitation at t = 0.
inline void addMuscles(model::Model& m) {
  struct Side {
    const char* name;
    double z, excitationStart, excitationSlope;
  };
  for (const Side side : {Side{"muscle1", -1.0, kExcitation1Start, kExcitation1Slope},
                          Side{"muscle2", +1.0, kExcitation2Start, kExcitation2Slope}}) {
    auto muscle = std::make_unique<model::Thelen2003Muscle>(side.name, kMaxIsometricForce, kOptimalFiberLength,
                                                            kTendonSlackLength, kPennationAngle);
    const std::string name = side.name;
    muscle->updGeometryPath().appendNewPathPoint(name + "-point1", "/ground", Vec3(0, 0.05, 0.35 * side.z));
    muscle->updGeometryPath().appendNewPathPoint(name + "-point2", "/bodyset/block", Vec3(0, 0, 0.05 * side.z));
    muscle->setDefaultActivation(side.excitationStart);
    muscle->setDefaultFiberLength(kOptimalFiberLength);
    m.addForce(std::move(muscle));
  }
  auto controller = std::make_unique<model::PrescribedController>("prescribedcontroller");
  controller->setActuators(m.getActuators());
  controller->prescribeControlForActuator(
      "muscle1", std::make_unique<model::LinearFunction>(kExcitation1Slope, kExcitation1Start));
  controller->prescribeControlForActuator(
      "muscle2", std::make_unique<model::LinearFunction>(kExcitation2Slope, kExcitation2Start));
  m.addController(std::move(controller));
}

/// Exercise 7 (guide 2.18): a PrescribedForce on the block, fx ramping linearly
/// from 0 at t = 0 to kPushAtFinalTime at kFinalTime, in ground.
inline void addPrescribedForce(model::Model& m) {
  auto push = std::make_unique<model::PrescribedForce>("prescribedForce", "/bodyset/block");
  push->setForceIsGlobal(true);
  push->setForceFunctions(std::make_unique<model::PiecewiseLinearFunction>(std::vector<double>{0, kFinalTime},
                                                                           std::vector<double>{0, kPushAtFinalTime}),
                          std::make_unique<model::Constant>(0.0), std::make_unique<model::Constant>(0.0));
  push->setPointFunctions(std::make_unique<model::Constant>(0.0), std::make_unique<model::Constant>(0.0),
                          std::make_unique<model::Constant>(0.0));
  m.addForce(std::move(push));
}

/// The model of exercise 1, 2, 3, 4, 5 or 7 (the builders of every exercise up to it).
inline model::Model buildExerciseModel(int exercise) {
  if (exercise < 1 || exercise > 7 || exercise == 6)
    throw std::invalid_argument("tug-of-war: no exercise " + std::to_string(exercise) +
                                "; expected 1, 2, 3, 4, 5 or 7 (6, contact, is not built yet)");
  model::Model m = createModel();
  if (exercise >= 2) addGroundGeometry(m);
  if (exercise >= 3) addBlock(m);
  if (exercise >= 4) defineGravity(m);
  if (exercise >= 5) addMuscles(m);
  if (exercise >= 7) addPrescribedForce(m);
  return m;
}

}  // namespace sinew::examples::tug_of_war
