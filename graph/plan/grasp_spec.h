// The text form of a start or goal grasp on the command line: four contacts or a combo.
#pragma once

#include "graph/plan/plan.h"

#include <string>

namespace regrasp {

// Parses "F:x,y,z F:x,y,z F:x,y,z F:x,y,z" (four contacts) or "a,b,c,d" (a combo). InputError naming `what`.
GraspSpec parse_grasp_spec(const std::string& text, const std::string& what);

}  // namespace regrasp
