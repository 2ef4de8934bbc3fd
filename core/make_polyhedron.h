// Builds a validated Polyhedron from vertices and facets (vertex-index lists, CCW seen from outside).
// Every defect of SPEC §1 is an InputError "<source>: face <i>: <reason>"; nothing is silently fixed.
#pragma once

#include "core/polyhedron.h"

#include <cstddef>
#include <string>
#include <vector>

namespace regrasp {

struct PolyhedronOptions {
  // Merge edge-adjacent coplanar facets into one convex face (Face::source_facets keeps the mapping).
  bool merge_coplanar = false;
};

// Inputs: vertices (exact), facets (indices into vertices, CCW from outside), source (file name for messages).
// Output: faces in input-facet order (merged faces take the place of their first facet); vertices no
// face uses are dropped, the others keep their order. Checks and merging: papers/input-validation.md.
Polyhedron make_polyhedron(std::vector<Vec3q> vertices, const std::vector<std::vector<std::size_t>>& facets,
                           const std::string& source, const PolyhedronOptions& options = {});

}  // namespace regrasp
