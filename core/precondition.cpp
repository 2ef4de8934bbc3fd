#include "core/precondition.h"

namespace regrasp {

void precondition_failure(const char* function, const char* condition, const std::string& what) {
  throw PreconditionError(std::string(function) + ": precondition " + condition + " violated: " + what);
}

}  // namespace regrasp
