// The paper's candidate search for combos (§III-D): normals sorted by (beta, alpha); for each triple,
// the spherical triangle of the inverted normals boxed in (alpha, beta) and searched in a range tree.
// Every positively spanning quadruple is reported exactly once (with some others: the box is
// conservative, never missing one; proof in papers/enumeration.md). Face ids come in any order.
#pragma once

#include "core/vec3.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace regrasp {

using CandidateVisitor = std::function<void(std::size_t, std::size_t, std::size_t, std::size_t)>;

void for_each_range_candidate(const std::vector<Vec3q>& normals, const CandidateVisitor& report);

}  // namespace regrasp
