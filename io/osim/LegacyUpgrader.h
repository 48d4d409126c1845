#pragma once
// Rewrites an .osim document of any version (1.x, 2.x, 3.x, 4.0 development,
// 4.x) into the element shape of the latest format (40600), in memory and in
// place, the way OpenSim's updateFromXMLNode chain does (osim-format.md
// sections 1 and 3). Created elements take the line of the element they came
// from, so later messages point into the original file.
//
// Done for every version:
//   - the model's <defaults> block: each `<Type name="default">` is the
//     prototype of Type for this document only; an object of that type gets a
//     copy of every property element the prototype has and it lacks; the block
//     is then removed;
//   - type renames: Schutte1993Muscle, Delp1990Muscle -> *_Deprecated;
//   - shape-based rewrites of layouts that older files carry whatever their
//     stated version (nested joints, MusclePointSet, <function> wrappers).
// Version-gated (the version where OpenSim changed the format):
//   < 20000 ActuatorSet -> ForceSet, GeneralizedForce -> CoordinateActuator,
//           Force -> PointActuator, Torque -> TorqueActuator
//   < 20302 pennation_angle -> pennation_angle_at_optimal
//   < 30500 names: whitespace stripped; unnamed objects get the lower-case
//           type name, duplicates in a set get _1, _2 ...;
//           inertia_xx..inertia_yz -> inertia (missing diagonal 1, product 0);
//           joints nested in bodies -> JointSet, location/orientation ->
//           location_in_child/orientation_in_child;
//           constraint/bushing body names -> sockets (TwoFrameLinkers get
//           PhysicalOffsetFrames in <frames>)
//   < 30502 VisibleObject -> attached_geometry Mesh (bodies, ground), without
//           the display transforms (a warning each); dropped elsewhere (visual only)
//   < 30503 Body "ground" -> <Ground name="ground">
//   < 30505 joint offsets -> two PhysicalOffsetFrames <parent>_offset and
//           <child>_offset; path point, marker, contact geometry and
//           PrescribedForce, PointToPointSpring body names -> socket paths (/ground, /bodyset/b,
//           /jointset/j/c for coordinates)
//   < 30507 Joint CoordinateSet -> <coordinates>
//   < 30509 isDisabled -> appliesForce (forces), isEnforced (constraints),
//           enabled (controllers, probes), inverted
//   < 30512 FrameSet -> <components>; any version: the deprecated (3.x)
//           ComponentSet -> <components>, 305xx geometry input_transform dropped
//   < 30513 muscle min_control 0 and max_control 1 removed (class defaults)
//   < 30514 Joint reverse=true swaps parent and child frames; reverse,
//           motion_type, initial_value, use_euler_angles removed
//   < 30517 connectors / *_connectee_name -> socket_<name>
//   < 40500 GeometryPath of a force named "path"
//   < 40600 Controller actuator_list (names) -> socket_actuators (paths)
//           unless it says ALL
#include "io/osim/OsimDiagnostics.h"
#include "io/osim/XmlTree.h"

namespace sinew::io {

inline constexpr int kLatestOsimVersion = 40600;

/// The <Model> element of a document (the root's child, or the root itself for
/// files without an OpenSimDocument root), or nullptr for setup files.
XmlElement* findModelElement(XmlDocument& doc);
const XmlElement* findModelElement(const XmlDocument& doc);

/// Upgrades `doc` to kLatestOsimVersion (doc.version and the root's Version
/// attribute; doc.originalVersion keeps the version read). What it drops with
/// a loss (a VisibleObject transform) goes to `warnings`; names given to
/// unnamed components are silent, as in OpenSim. Documents without a <Model>
/// are left as they are.
void upgradeOsimDocument(XmlDocument& doc, OsimWarnings& warnings);

}  // namespace sinew::io
