#pragma once
// The size check shared by the State's setters and the tree's operators:
// "<caller>: <what> has the wrong size; got N, expected M; <hint>".
#include <Eigen/Core>

namespace sinew {

[[noreturn]] void throwWrongSize(const char* caller, const char* what, Eigen::Index got,
                                 Eigen::Index expected, const char* hint);

/// Throws std::invalid_argument unless got == expected; `hint` says what to do.
inline void requireSize(const char* caller, const char* what, Eigen::Index got,
                        Eigen::Index expected, const char* hint) {
  if (got != expected) throwWrongSize(caller, what, got, expected, hint);
}

}  // namespace sinew
