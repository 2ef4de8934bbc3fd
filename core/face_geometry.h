// Exact geometry of one polygonal face: its Newell normal, primitive integer directions, and the
// predicate "is this closed polygon planar and strictly convex", answering with the defect found.
#pragma once

#include "core/vec3.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

// Whether all three components are zero.
bool is_zero(const Vec3q& v);

// Newell's vector sum_k p_k x p_{k+1}: for a planar polygon, twice its area times the unit normal
// on the side from which the polygon is seen counter-clockwise (the right-hand normal).
Vec3q newell_normal(const std::vector<Vec3q>& polygon);

// The primitive integer vector with the direction of v != 0 (components coprime, denominators 1).
Vec3q primitive_integer_vector(const Vec3q& v);

// Why the closed polygon (>= 3 pairwise distinct points) is not a planar, strictly convex polygon
// with positive area, or nullopt when it is one. `ids` names the points in the message (vertex ids).
// Strictly convex: every turn is a strict left turn about the Newell normal and the boundary winds
// once, so a vertex in the middle of a straight edge is a defect.
std::optional<std::string> convex_polygon_defect(const std::vector<Vec3q>& polygon,
                                                 const std::vector<std::size_t>& ids);

}  // namespace regrasp
