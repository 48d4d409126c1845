#pragma once
// Diagnostics of the .osim reader: warnings kept with the model, and the
// exception thrown for malformed files or inconsistent models.
//
// Every message names the file and the line, then the component or element,
// then what is wrong and what to do:
//   "arm26.osim, line 212, Body 'r_humerus': mass is -1; expected a positive
//    value; set <mass> to the body's mass in kg"
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sinew::io {

/// Something the reader skipped or repaired; the model loads anyway.
struct OsimWarning {
  std::string file;
  int line = 0;          // 0 when the line is unknown
  std::string where;     // the component or element, e.g. "Body 'r_humerus'"
  std::string message;   // what was skipped and why

  /// "<file>, line <line>, <where>: <message>"
  std::string toString() const;
};

using OsimWarnings = std::vector<OsimWarning>;

/// A file that cannot be read as a model: malformed XML, a bad value, or an
/// inconsistent model. what() gives the whole message.
class OsimError : public std::runtime_error {
 public:
  /// `problem` says what is wrong ("got X, expected Y"), `remedy` what to do.
  OsimError(std::string file, int line, std::string where, std::string_view problem,
            std::string_view remedy);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& where() const { return where_; }

 private:
  std::string file_;
  int line_;
  std::string where_;
};

/// "<file>, line <line>, <where>: " (parts left out when empty or 0).
std::string locationPrefix(std::string_view file, int line, std::string_view where);

}  // namespace sinew::io
