// Why the search found no plan: the start or goal is not a valid grasp, or the goal is not reachable.
// A result of the search, not a broken contract; the command line reports it like bad input (exit 1).
#pragma once

#include "graph/plan/grasp_validity.h"

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace regrasp {

// Carries the connected components (Boost connected_components on the cell graph) of the start and goal
// cells when they exist.
struct PlanFailure : std::runtime_error {
  enum class Kind { invalid_start, invalid_goal, unreachable } kind;
  GraspDefect defect = GraspDefect::none;
  std::optional<std::size_t> start_component, goal_component;
  PlanFailure(Kind k, const std::string& message) : std::runtime_error(message), kind(k) {}
};

}  // namespace regrasp
