#pragma once
// Consistency checks of a model in the 4.x element shape (after the legacy
// upgrade), done on the XML so that every message has its line:
//   - every frame a joint, an offset frame, a marker or a constraint names
//     exists (/ground, /bodyset/<b>, a joint's own <frames>, the model's
//     <components>, /jointset/<j>/<frame>), and offset-frame chains end on a body;
//   - the joints form no cycle (each joint joins two bodies not yet joined),
//     and no joint joins a body to itself;
//   - each body has a finite, non-negative <mass>; <inertia> has six finite
//     numbers with a non-negative diagonal (errors). A mass of 0 with a
//     non-zero inertia, and a diagonal that breaks the triangle inequality
//     (Ixx + Iyy >= Izz, ...), are warnings: released models such as
//     leg6dof9musc have them and OpenSim loads them;
//   - coordinates named by CoordinateActuator, CoordinateLimitForce,
//     SpringGeneralizedForce, CoordinateCouplerConstraint and TransformAxis
//     (the joint's own coordinates) exist.
// Errors throw OsimError; warnings are appended.
#include "io/osim/OsimDiagnostics.h"
#include "io/osim/XmlTree.h"

namespace sinew::io {

void checkOsimModel(const XmlElement& model, const std::string& file, OsimWarnings& warnings);

}  // namespace sinew::io
