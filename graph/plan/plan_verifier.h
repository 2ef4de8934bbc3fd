// An independent check of a regrasp plan (SPEC §6), sharing only the parsers with the planner: every state
// satisfies Proposition 1 with its x0, every slide keeps it along the whole segment, every move changes one
// finger; and a physical second opinion, force closure with inscribed m-facet pyramids (exact LP) and the
// Ferrari-Canny quality (floating point, reported only). Papers/plans.md §5 derives each check.
#pragma once

#include "core/polyhedron.h"
#include "graph/plan/plan.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace regrasp {

struct StateVerdict {
  bool proposition1 = false;     // the exact contract
  double spanning_margin = 0;    // smallest facet distance of the unit-normal tetrahedron minus sin(theta)
  double region_margin = 0;      // smallest theta - angle(x0 - p, ±n) over the grasp's contacts (radians)
  bool pyramid_closure = false;  // force closure with inner pyramids (exact LP)
  double pyramid_t = 0;          // the LP optimum (> 0 with full rank iff closure)
  double quality = 0;            // Ferrari-Canny epsilon of the pyramid wrenches (estimate, see papers/plans.md)
  bool disagree() const { return proposition1 != pyramid_closure; }
};

struct PlanVerdict {
  std::vector<std::string> errors;  // each names the state or move and the condition that fails
  std::vector<StateVerdict> states;
  bool ok() const { return errors.empty(); }
};

struct VerifyOptions {
  std::size_t pyramid_facets = 8;
  bool physical = true;  // run the pyramid LP and the quality
};

// Inputs: the object (its geometry hash must match the plan's) and the plan.
PlanVerdict verify_plan(const Polyhedron& polyhedron, const Plan& plan, const VerifyOptions& options = {});

// SPEC §2 as the verifier decides it, by its own arithmetic (exact square roots, CORE::Expr): one of the
// three independent implementations of the predicate, exposed so tests hold them to one another
// (papers/decisions.md, "The trusted base").
bool verifier_theta_positively_spans(const std::array<Vec3q, 4>& normals, const Rational& mu);

}  // namespace regrasp
