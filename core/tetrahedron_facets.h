// The four facets of a tetrahedron of vertices 0..3: facet k omits vertex k (increasing order).
// Shared by the spanning predicate and its certified margins so both walk the facets alike.
#pragma once

#include <array>

namespace regrasp {

inline constexpr std::array<std::array<int, 3>, 4> kTetrahedronFacets{
    {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};

}  // namespace regrasp
