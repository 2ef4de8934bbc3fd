// Test helpers: a bundled object by file name, and the convex piece of a combo for a sign pattern
// (bit k set: face k below, P^-), as the deciders and the exact builder number them.
#pragma once

#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "quadric/certificates/certificate_check.h"

#include <string>
#include <vector>

namespace regrasp::testing {

inline Polyhedron bundled_object(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

inline std::vector<PieceFace> combo_piece(const Combo& c, unsigned pattern) {
  std::vector<PieceFace> piece;
  for (std::size_t k = 0; k < 4; ++k) piece.push_back({c[k], (pattern >> k) & 1u ? Side::below : Side::above});
  return piece;
}

}  // namespace regrasp::testing
