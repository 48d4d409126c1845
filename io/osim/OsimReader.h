#pragma once
// Reading an OpenSim model file (.osim, any version from 1.x to 4.6) into a
// sinew::model::Model, generically through the components' reflective
// properties (model/Property.h) and a ComponentRegistry.
//
// Steps: parse with tinyxml2 into an XmlTree keeping line numbers; upgrade to
// the 40600 element shape (LegacyUpgrader.h); check the model's consistency
// on the XML, where lines are known (OsimModelChecker.h); build the components.
//
// What becomes what:
//   - a child element named like a property fills it (value text, an object,
//     a list, a Set <XxxSet name=..><objects>..</objects><groups/></XxxSet>,
//     an inline object <Appearance>, a named object <LinearFunction name="function">);
//   - an object of a type the registry lacks is *pending*: it is left out of
//     the model, listed in ModelReadResult::pending (type, name, line, reason)
//     and kept as XML text for the round trip (in the owning list property's
//     updExtraXml(), or the owner's updExtraXml()); so are the members of the
//     containers the model does not have yet (a Body's WrapObjectSet and a
//     frame's <components>; the model's ContactGeometrySet, ProbeSet), whose
//     whole XML is kept in the owner's updExtraXml();
//   - a controller whose actuator is pending (or that controls ALL actuators
//     while some forces are pending) is pending too, kept in the ControllerSet;
//     the others get their controls_file read (a ControlSet .xml, a .sto),
//     relative to the model file's folder (else as given);
//   - any other unknown element gives a warning with file and line and is left
//     out; a Set's <groups> is kept verbatim.
// Errors (OsimError, message "<file>, line <n>, <component>: <what>; <what to
// do>"): unreadable file, malformed XML, no <Model>, a value that does not
// parse or is NaN, an object of the wrong kind in a property, and the
// inconsistencies listed in OsimModelChecker.h. The XML of pending components
// is kept as it is, unchecked.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/osim/OsimDiagnostics.h"
#include "io/osim/XmlTree.h"
#include "model/ComponentRegistry.h"
#include "model/Model.h"

namespace sinew::io {

/// A component the model was loaded without (its type belongs to a later part
/// of Sinew, or is a plug-in the registry does not know).
struct PendingComponent {
  std::string type;    // the XML tag, e.g. "Thelen2003Muscle"
  std::string name;
  std::string file;
  int line = 0;
  std::string reason;  // "not implemented yet" or "not in the registry"
};

struct ModelReadResult {
  std::unique_ptr<model::Model> model;
  OsimWarnings warnings;
  std::vector<PendingComponent> pending;
  int fileVersion = 0;  // the OpenSimDocument Version as read
};

ModelReadResult readOsim(const std::filesystem::path& path,
                         const model::ComponentRegistry& registry);
/// The same from text in memory; `source` names it in messages.
ModelReadResult parseOsim(std::string_view text, std::string source,
                          const model::ComponentRegistry& registry);

/// Fills `component` from element `e` (its name attribute and its property
/// elements), as the model reader does; warnings and pending items go to
/// `diagnostics` (its model stays null). For other documents that hold
/// components, e.g. ExternalLoads (io/osim/ExternalLoads.h).
void fillComponent(const XmlElement& e, model::Component& component,
                   const model::ComponentRegistry& registry, const std::string& file,
                   ModelReadResult& diagnostics);

/// True for the component types that later parts of Sinew implement (muscles,
/// path actuators and ligaments, wrap objects, contact geometry and contact
/// forces, controllers, probes, ...): pending, without a warning.
bool isLaterComponentType(std::string_view type);

}  // namespace sinew::io
