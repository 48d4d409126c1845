#pragma once
// Reading OpenSim .sto/.mot files into a Storage.
//
// Accepted layouts (osim-format.md section 4):
//   - version-1 Storage headers: name line, version=1, nRows=, nColumns=,
//     inDegrees=yes|no, free text, endheader;
//   - legacy SIMM .mot headers: `name X`, `datacolumns N`, `datarows M`,
//     `range a b`, `otherdata 1` (no version line);
//   - 4.x STOFileAdapter headers: key=value lines, DataType=double,
//     version=3, OpenSimVersion=... (other DataTypes are rejected).
// Header keys run to the first space, tab or '='; trailing whitespace (the
// trailing tabs of spreadsheet-edited files) and CR before LF are ignored; blank
// lines are skipped anywhere. Labels are split on tabs (a label row without tabs
// is split on spaces); values on tabs and spaces. A first label other than
// `time` (case-insensitive) means the file has no time column and time is the
// row index, as in OpenSim. nRows/nColumns/datarows/datacolumns are kept as
// header entries but not enforced: the label row and the data decide.
//
// Units: an explicit inDegrees= wins. Without it, a file with no version line
// follows the SIMM convention: a line reading exactly `Angles are in degrees.`
// or `Angles are in radians.` decides, else a .mot file is in degrees and any
// other file in radians. Files with a version line and no inDegrees= are in
// radians.
//
// Errors are std::runtime_error with the path and line: unreadable file, no
// endheader, no label row, a bad value for version/nRows/nColumns/datarows/
// datacolumns/inDegrees/DataType, a value that is not a number (with its
// column label), a row with the wrong number of values, decreasing time.
#include <filesystem>
#include <string>
#include <string_view>

#include "io/Storage.h"

namespace sinew {

Storage readStorage(const std::filesystem::path& path);

/// Parses file contents already in memory. `source` names the file in error
/// messages; `isMotFile` applies the SIMM degrees default (see above).
Storage parseStorage(std::string_view text, const std::string& source, bool isMotFile);

}  // namespace sinew
