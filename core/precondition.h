// Checked preconditions, in the spirit of CGAL_precondition: a broken one is a bug in the caller, never
// bad input, so it throws PreconditionError (a std::logic_error) naming the function and the condition.
#pragma once

#include <stdexcept>
#include <string>

namespace regrasp {

struct PreconditionError : std::logic_error {
  using std::logic_error::logic_error;
};

// Throws PreconditionError("<function>: precondition <condition> violated: <what>").
[[noreturn]] void precondition_failure(const char* function, const char* condition, const std::string& what);

}  // namespace regrasp

// REGRASP_PRECONDITION(cond, what): `what` says in words what the caller must guarantee.
#define REGRASP_PRECONDITION(cond, what)                                                \
  do {                                                                                  \
    if (!(cond)) ::regrasp::precondition_failure(__func__, #cond, what);               \
  } while (false)
