// Whether a closed polyhedral surface meets itself: two faces meeting anywhere but in the vertex or
// edge they share. Decided exactly; CGAL's box intersection on outward-rounded boxes picks the pairs.
#pragma once

#include "core/polyhedron.h"

#include <optional>
#include <utility>
#include <vector>

namespace regrasp {

// Inputs: vertices; strictly convex faces with their normals (any non-zero multiple), no two
// edge-adjacent faces coplanar with opposite normals.
// Output: a pair (i < j) of faces meeting improperly, the smallest j first, or nullopt.
std::optional<std::pair<std::size_t, std::size_t>> first_face_crossing(const std::vector<Vec3q>& vertices,
                                                                       const std::vector<Face>& faces);

// The predicate for one pair: true iff faces a and b intersect in more than the convex hull of their
// common vertices, when these are none, one vertex, or one edge of both faces (any other sharing is
// improper by itself).
bool faces_cross(const std::vector<Vec3q>& vertices, const Face& a, const Face& b);

}  // namespace regrasp
