// Merges edge-adjacent coplanar facets of a validated closed surface into one face wherever their
// union is a strictly convex polygon (papers/input-validation.md explains the rule).
#pragma once

#include "core/polyhedron.h"

#include <vector>

namespace regrasp {

// Inputs: vertices; facets of a closed, consistently oriented, edge-manifold surface, each strictly
// convex with its primitive internal normal and source_facets = {i}.
// Output: the faces in order of their first source facet. A maximal edge-connected group of facets
// with equal normals becomes one face when its union is a disk whose boundary, after removing each
// vertex where the boundary runs straight and only two faces meet, is strictly convex; otherwise the
// group's facets stay as they are. Vertices left unused are not removed here.
std::vector<Face> merge_coplanar_facets(const std::vector<Vec3q>& vertices, const std::vector<Face>& facets);

}  // namespace regrasp
