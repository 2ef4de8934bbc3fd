// The one error type for bad input: its message names what (file, face, option) and why.
// The command-line tool prints it on one line and exits with status 1.
#pragma once

#include <stdexcept>
#include <string>

namespace regrasp {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace regrasp
