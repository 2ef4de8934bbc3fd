// A cheap, certified filter for "is this intersection of exact half-spaces empty?": a double LP on the
// rows relaxed outwards proposes, and an exact Farkas combination of its optimal basis proves emptiness.
#pragma once
//
// Used by the algebraic path's pruning (papers/exact-method.md §6.3), where a wrong "may be non-empty"
// only costs work (a system that could have been skipped is solved), so `nonempty_likely` may come from
// doubles; `empty` is always proved exactly; `unknown` means: ask the exact LP.

#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/lp_frame.h"

#include <vector>

namespace regrasp {

enum class HalfSpaceFilter {
  nonempty_likely,  // the rows relaxed by 10^-6 (frame units) have a robust interior point in doubles
  empty,            // proved: y >= 0 on four rows with sum y g = 0 and sum y b > 0
  unknown,
};

// Inputs: the object's LP frame, at least three half-spaces g·x >= b (g primitive integer vectors).
HalfSpaceFilter filter_halfspaces(const LpFrame& frame, const std::vector<HalfSpace>& halfspaces);

}  // namespace regrasp
