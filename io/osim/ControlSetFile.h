#pragma once
// OpenSim's ControlSet file (.xml), the `controls_file` of a ControlSetController
// and of ForwardTool, as model::ControlSet (model/ControlSet.h):
//
//   <OpenSimDocument Version="30000">           (optional; any version)
//     <ControlSet name="Control Set">
//       <objects>
//         <ControlLinear name="TRIlong.excitation">
//           <is_model_control>true</is_model_control> ... <use_steps>false</use_steps>
//           <x_nodes> <ControlLinearNode> <t>0</t> <value>0.1</value> </ControlLinearNode> ..
//           </x_nodes> <min_nodes/> <max_nodes/> <kp>100</kp> <kv>20</kv>
//         </ControlLinear> ...
//       </objects>
//       <groups/>
//     </ControlSet>
//   </OpenSimDocument>
//
// Reading: members of other Control types (ControlConstant, ...) and unknown
// elements are skipped with a warning naming file and line; <groups> and
// <defaults> are ignored. Errors (OsimError, "<file>, line <n>, <where>: ..."):
// unreadable file, malformed XML, no <ControlSet>, a value that does not parse,
// a node time that is not after the previous node's, non-finite values.
// Writing: OpenSimDocument Version 40600, every property of every control.
#include <filesystem>
#include <string>
#include <string_view>

#include "io/WriteMode.h"
#include "io/osim/OsimDiagnostics.h"
#include "model/ControlSet.h"

namespace sinew::io {

struct ControlSetReadResult {
  model::ControlSet controls;
  OsimWarnings warnings;
};

ControlSetReadResult readControlSetFile(const std::filesystem::path& path);
/// The same from text in memory; `source` names it in messages.
ControlSetReadResult parseControlSet(std::string_view text, std::string source);

/// The whole document text.
std::string formatControlSet(const model::ControlSet& controls);
/// Writes formatControlSet(controls). With WriteMode::RefuseExisting (the
/// default) an existing file is left alone and std::runtime_error names it.
void writeControlSetFile(const model::ControlSet& controls, const std::filesystem::path& path,
                         WriteMode mode = WriteMode::RefuseExisting);

}  // namespace sinew::io
