// Whether four contacts form a grasp of Proposition 1 and, if so, a concurrency point x0 strictly inside
// all four double friction cones at the contacts (so every R_i(x0) holds its contact with room to align).
//
// x0 exists iff the cones p_i + s_i K_i (s_i = ±1, K_i the friction cone about the internal normal) meet.
// Decided exactly with linear programs over verified pyramids (papers/plans.md §2): an inner pyramid point
// with positive slack is a concurrency point; all 16 outer-pyramid LPs empty prove there is none.
#pragma once

#include "core/polyhedron.h"
#include "core/rational.h"
#include "graph/plan/plan.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

enum class GraspDefect { none, contact_outside_face, repeated_face, not_theta_spanning, no_concurrency_point, undecided };
const char* to_string(GraspDefect defect);

struct GraspValidity {
  GraspDefect defect = GraspDefect::none;
  std::string message;       // names the failing condition (and the contact) when defect != none
  std::optional<Vec3q> x0;   // defect == none: strictly inside every cone, heights non-zero
};

// Inputs: polyhedron, mu > 0, four contacts, candidate concurrency points tried before the LPs (e.g. a
// cell witness). Candidates and LP points are accepted only strictly inside all four double cones.
GraspValidity check_grasp(const Polyhedron& polyhedron, const Rational& mu, const std::array<FingerContact, 4>& contacts,
                       const std::vector<Vec3q>& candidates = {});

}  // namespace regrasp
