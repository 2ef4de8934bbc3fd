// The convex hull of exact points as a validated Polyhedron (CGAL's convex_hull_3, exact kernel);
// coplanar hull triangles are merged, so every face is one convex polygon of the hull.
#pragma once

#include "core/polyhedron.h"

#include <vector>

namespace regrasp {

// Inputs: points (exact rationals, repeats and interior points allowed).
// Output: the hull; its vertices are the extreme points in the order of their first occurrence
// in `points`, its faces sorted by their vertex lists (each list starting at its smallest index).
// Throws InputError when the points do not span a volume (fewer than four, or all coplanar).
Polyhedron convex_hull_polyhedron(const std::vector<Vec3q>& points);

}  // namespace regrasp
