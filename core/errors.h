// The error types a run can end with; the command-line tool maps each to one line and an exit status.
#pragma once
//
// InputError: bad input (file, face, option); its message names what and why. Exit 1.
// OutputError: an output that cannot be written (path, and the system's reason). Exit 1.
// DecisionFailure: a valid input on which an exact decision could not be reached; names the piece and
// the reason, never guesses. Exit 3 (reported as an internal error: the decider's gap, not the input's).
// Broken preconditions are PreconditionError (core/precondition.h), a bug: exit 3.

#include <stdexcept>
#include <string>

namespace regrasp {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DecisionFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace regrasp
