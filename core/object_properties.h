// Whole-object facts of a validated polyhedron: edge count, exact convexity.
// Used by `regrasp info` and by the tests of the bundled objects.
#pragma once

#include "core/polyhedron.h"

#include <cstddef>

namespace regrasp {

// Number of distinct undirected edges (each shared by exactly two faces in a valid polyhedron).
std::size_t edge_count(const Polyhedron& p);

// True iff every vertex lies on the inner side of, or on, every face plane (exact).
bool is_convex(const Polyhedron& p);

}  // namespace regrasp
