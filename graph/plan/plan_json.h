// Writes and reads a Plan as the JSON document `regrasp-plan/1` (papers/plans.md), rationals as "p/q"
// strings, fingers numbered 1 to 5, and renders it as readable text (--text).
#pragma once

#include "graph/plan/plan.h"

#include <iosfwd>
#include <string>

namespace regrasp {

inline constexpr const char* kPlanFormat = "regrasp-plan/1";

void write_plan(std::ostream& out, const Plan& plan);
// One line per state and move: "state 3  x0 (..)  1:F4 (..) ..." and "move 3: slide finger 2 on F7 ...".
void write_plan_text(std::ostream& out, const Plan& plan);

// Reads and checks the document's shape (format, keys, types, rationals, finger numbers, face ids < the
// object's face count); says nothing about geometry. InputError "<source>: <where>: <why>".
Plan read_plan(std::istream& in, const std::string& source);
Plan read_plan_file(const std::string& path);

}  // namespace regrasp
