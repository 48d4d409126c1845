#pragma once
// OpenSim's ExternalLoads file: a set of ExternalForce components and the data
// file (.mot/.sto) their force, point and torque columns come from.
//
//   <OpenSimDocument Version="40000">
//     <ExternalLoads name="WalkingGRF">
//       <objects> <ExternalForce name="right"> ... </ExternalForce> ... </objects>
//       <datafile>subject01_walk_grf.mot</datafile>
//     </ExternalLoads>
//   </OpenSimDocument>
//
// The data file is found relative to the ExternalLoads file's folder (as
// OpenSim does); every ExternalForce gets its table. Add the forces to a model
// with Model::addForce before initSystem().
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/osim/OsimDiagnostics.h"
#include "model/ComponentRegistry.h"
#include "model/Forces.h"

namespace sinew::io {

struct ExternalLoads {
  std::string name;
  std::filesystem::path dataFile;  ///< resolved path of <datafile>
  std::vector<std::unique_ptr<model::ExternalForce>> forces;
  OsimWarnings warnings;
};

/// Throws OsimError naming the file and line: malformed XML, no <ExternalLoads>,
/// a member that is not an ExternalForce, no <datafile>, or (std::runtime_error
/// from io/Storage) an unreadable data file.
ExternalLoads readExternalLoads(const std::filesystem::path& path,
                                const model::ComponentRegistry& registry);

}  // namespace sinew::io
