#include "io/osim/OsimDiagnostics.h"

namespace sinew::io {

std::string locationPrefix(std::string_view file, int line, std::string_view where) {
  std::string out(file);
  if (line > 0) {
    if (!out.empty()) out += ", ";
    out += "line " + std::to_string(line);
  }
  if (!where.empty()) {
    if (!out.empty()) out += ", ";
    out += where;
  }
  if (!out.empty()) out += ": ";
  return out;
}

std::string OsimWarning::toString() const { return locationPrefix(file, line, where) + message; }

namespace {
std::string composeMessage(std::string_view file, int line, std::string_view where,
                           std::string_view problem, std::string_view remedy) {
  std::string out = locationPrefix(file, line, where);
  out += problem;
  if (!remedy.empty()) {
    out += "; ";
    out += remedy;
  }
  return out;
}
}  // namespace

OsimError::OsimError(std::string file, int line, std::string where, std::string_view problem,
                     std::string_view remedy)
    : std::runtime_error(composeMessage(file, line, where, problem, remedy)),
      file_(std::move(file)),
      line_(line),
      where_(std::move(where)) {}

}  // namespace sinew::io
