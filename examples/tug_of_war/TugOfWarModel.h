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
//   exercise 6  addContact()           a contact floor, the block's contact mesh and an
//                                      elastic foundation between them (2.17)
//   exercise 7  addPrescribedForce()   a force pushing the block along x (2.18)
//   exercise 8  addConstraint()        the block held 0.2 m from a point above ground's
//                                      origin (2.20): the complete program, `tug_of_war`
// Without contact (exercises 4 and 5) the block falls through the floor, as in the guide.
//
// Parameters: where the guide (OpenSim 2.0) and OpenSim 4.5's TugOfWar_Complete
// differ, the default values are 4.5's (the model OpenSim 4.5.2 prints), so that the
// complete program's files compare with OpenSim's references column by column; each
// such value says what the guide had. Variant::Guide builds the guide's text instead:
// its muscle parameters and excitations, blockRemesh192.obj with its contact
// parameters, its prescribed force in the block's frame with a moving point, and a
// PointOnLineConstraint in place of the ConstantDistanceConstraint.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "contact/ContactTriangleMesh.h"
#include "io/mesh/MeshReader.h"
#include "model/Model.h"
#include "model/Muscles.h"
#include "BlockMeshData.h"  // generated: kBlockMeshObj, the text of blockMesh.obj

namespace sinew::examples::tug_of_war {

namespace model = sinew::model;

/// Which text the model follows: OpenSim 4.5's TugOfWar_Complete (the default)
/// or the guide's (OpenSim 2.0).
enum class Variant { OpenSim45, Guide };

inline constexpr double kGravity = 9.80665;        // m/s^2, along -y (guide 2.8)
inline constexpr double kBlockMass = 20.0;         // kg
inline constexpr double kBlockSideLength = 0.1;    // m
inline constexpr double kFinalTime = 3.0;          // s (4.5; the guide's code ran 4 s)
inline constexpr double kIntegratorAccuracy = 1e-4;  // Runge-Kutta-Merson (guide 2.11)
/// The complete program's accuracy: OpenSim's references were run with it.
inline constexpr double kCompleteAccuracy = 1e-6;

// The block's default position, x and y translations of the FreeJoint (4.5; the
// guide set x = 0.1 with x-speed 0.1 and y = 0.06 in the state). 4.5's y is the
// block resting on its contact floor (exercise 6), m g / (k A) = 1.96 mm deep.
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
/// Variant::Guide: the guide's 2.14 values (optimal fiber length 0.1, tendon slack
/// 0.2, activation and deactivation time constants 0.0001 and 1) and 2.15's
/// excitation of muscle2 (slope 1/T from 0.05; clamped to max_control 1).
inline void addMuscles(model::Model& m, Variant variant = Variant::OpenSim45) {
  struct Side {
    const char* name;
    double z, excitationStart, excitationSlope;
  };
  const bool guide = variant == Variant::Guide;
  const double optimalFiberLength = guide ? 0.1 : kOptimalFiberLength;
  const double tendonSlackLength = guide ? 0.2 : kTendonSlackLength;
  const double excitation2Slope = guide ? 1.0 / kFinalTime : kExcitation2Slope;
  for (const Side side : {Side{"muscle1", -1.0, kExcitation1Start, kExcitation1Slope},
                          Side{"muscle2", +1.0, kExcitation2Start, excitation2Slope}}) {
    auto muscle = std::make_unique<model::Thelen2003Muscle>(side.name, kMaxIsometricForce, optimalFiberLength,
                                                            tendonSlackLength, kPennationAngle);
    const std::string name = side.name;
    muscle->updGeometryPath().appendNewPathPoint(name + "-point1", "/ground", Vec3(0, 0.05, 0.35 * side.z));
    muscle->updGeometryPath().appendNewPathPoint(name + "-point2", "/bodyset/block", Vec3(0, 0, 0.05 * side.z));
    muscle->setDefaultActivation(side.excitationStart);
    muscle->setDefaultFiberLength(optimalFiberLength);
    if (guide) {
      muscle->setActivationTimeConstant(0.0001);
      muscle->setDeactivationTimeConstant(1.0);
    }
    m.addForce(std::move(muscle));
  }
  auto controller = std::make_unique<model::PrescribedController>("prescribedcontroller");
  controller->setActuators(m.getActuators());
  controller->prescribeControlForActuator(
      "muscle1", std::make_unique<model::LinearFunction>(kExcitation1Slope, kExcitation1Start));
  controller->prescribeControlForActuator(
      "muscle2", std::make_unique<model::LinearFunction>(excitation2Slope, kExcitation2Start));
  m.addController(std::move(controller));
}

/// The block's contact mesh (blockMesh.obj, compiled in; the guide's
/// blockRemesh192.obj has the same bytes): a 0.1 m cube of 192 triangles.
inline const char* const kBlockMeshFile = "blockMesh.obj";
inline const char* const kGuideBlockMeshFile = "blockRemesh192.obj";
inline std::shared_ptr<const ContactTriangleMesh> blockContactMesh() {
  return std::make_shared<const ContactTriangleMesh>(io::parseObjMesh(kBlockMeshObj, kBlockMeshFile),
                                                     kBlockMeshFile);
}

/// The elastic foundation's parameters (4.5; the guide had stiffness 1e8, dissipation
/// 0.01, dynamic friction 0.25, no static or viscous friction).
inline ContactMaterial contactMaterial(Variant variant) {
  if (variant == Variant::Guide) return {1.0e8, 0.01, 0.0, 0.25, 0.0};
  return {1.0e7, 0.1, 0.2, 0.2, 0.01};
}

/// Exercise 6 (guide 2.17): the floor, a half-space on ground whose inside (x > 0 of
/// its own frame) is turned to -y; the block's contact mesh; an elastic foundation.
inline void addContact(model::Model& m, Variant variant = Variant::OpenSim45) {
  m.addContactGeometry(std::make_unique<model::ContactHalfSpace>("floor", "/ground", Vec3::Zero(),
                                                                 Vec3(0, 0, -0.5 * M_PI)));
  auto& cube = m.addContactGeometry(std::make_unique<model::ContactMesh>(
      "cube", "/bodyset/block", variant == Variant::Guide ? kGuideBlockMeshFile : kBlockMeshFile));
  cube.setMesh(blockContactMesh());
  auto contact = std::make_unique<model::ElasticFoundationForce>("contactForce");
  contact->addContactParameters({"cube", "floor"}, contactMaterial(variant));
  m.addForce(std::move(contact));
}

/// Exercise 7 (guide 2.18): a PrescribedForce on the block, fx ramping linearly
/// from 0 at t = 0 to kPushAtFinalTime at kFinalTime, in ground.
/// Variant::Guide: -3 m g along the block's own x, the point moving from the block's
/// origin to (0.1, 0, 0) in the block.
inline void addPrescribedForce(model::Model& m, Variant variant = Variant::OpenSim45) {
  const bool guide = variant == Variant::Guide;
  auto ramp = [](double to) {
    return std::make_unique<model::PiecewiseLinearFunction>(std::vector<double>{0, kFinalTime},
                                                            std::vector<double>{0, to});
  };
  auto push = std::make_unique<model::PrescribedForce>("prescribedForce", "/bodyset/block");
  push->setForceIsGlobal(!guide);
  push->setForceFunctions(ramp(guide ? -kPushAtFinalTime : kPushAtFinalTime), std::make_unique<model::Constant>(0.0),
                          std::make_unique<model::Constant>(0.0));
  std::unique_ptr<model::FunctionComponent> pointX = guide ? std::unique_ptr<model::FunctionComponent>(ramp(0.1))
                                                           : std::make_unique<model::Constant>(0.0);
  push->setPointFunctions(std::move(pointX), std::make_unique<model::Constant>(0.0),
                          std::make_unique<model::Constant>(0.0));
  m.addForce(std::move(push));
}

/// Exercise 8 (guide 2.20): 4.5 keeps the block's origin 0.2 m from the point 0.05 m
/// above ground's origin (a ConstantDistanceConstraint). Variant::Guide: the guide's
/// PointOnLineConstraint, the block's point (0, -0.05, 0) on the line through
/// (1, 0, -1) along (1, 0, -1) in ground.
inline void addConstraint(model::Model& m, Variant variant = Variant::OpenSim45) {
  if (variant == Variant::Guide) {
    m.addConstraint(std::make_unique<model::PointOnLineConstraint>(
        "lineConstraint", "/ground", Vec3(1, 0, -1), Vec3(1, 0, -1), "/bodyset/block", Vec3(0, -0.05, 0)));
    return;
  }
  m.addConstraint(std::make_unique<model::ConstantDistanceConstraint>(
      "constantdistanceconstraint", "/ground", Vec3(0, kBlockSideLength / 2, 0), "/bodyset/block", Vec3::Zero(),
      0.2));
}

/// The model of exercise 1 to 8 (the builders of every exercise up to it).
inline model::Model buildExerciseModel(int exercise, Variant variant = Variant::OpenSim45) {
  if (exercise < 1 || exercise > 8)
    throw std::invalid_argument("tug-of-war: no exercise " + std::to_string(exercise) + "; expected 1 to 8");
  model::Model m = createModel();
  if (exercise >= 2) addGroundGeometry(m);
  if (exercise >= 3) addBlock(m);
  if (exercise >= 4) defineGravity(m);
  if (exercise >= 5) addMuscles(m, variant);
  if (exercise >= 6) addContact(m, variant);
  if (exercise >= 7) addPrescribedForce(m, variant);
  if (exercise >= 8) addConstraint(m, variant);
  return m;
}

}  // namespace sinew::examples::tug_of_war
