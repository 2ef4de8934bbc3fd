// Test helper: the strip/cone object, a ten-face hull whose pieces P_i^+ ∩ P_j^- meet an exact strip/cone
// tangency at delta = 0 and are interior or empty when F_j is moved by delta < 0 or delta > 0.
#pragma once
//
// The edge on the y axis of the face F_i (z = 0, x ≤ 0) has the strip plane x = z/5 at mu = 1/5; the face F_j
// (internal normal (−1, 2, −2)) has its corner b = (1 + delta, 0, 5) on it at delta = 0 and lies beyond it
// (x − z/5 > 0) elsewhere. P_i^+ ⊂ {x ≤ z/5} and P_j^- = F_j − K_j ⊂ {x ≥ z/5 + delta}, the plane tangent to
// b's cone along (11, −52, 55): the piece P_i^+ ∩ P_j^- is the segment of that line from b to y = −5, where
// it leaves the strip; delta = −10^-6 overlaps (interior), +10^-6 separates (empty). Ten faces with the
// combo {F_i, F_j, 6, 7} at mu = 1/5 (a random search picked the last point).

#include "core/convex_hull.h"

#include <vector>

namespace regrasp::testing {

inline Polyhedron strip_cone(const Rational& delta) {
  std::vector<Vec3q> pts{{0, -5, 0}, {0, 5, 0}, {-10, 5, 0}, {-10, -5, 0}, {1, 0, 5}, {3, 1, 5}, {3, -1, 3}, {-9, 6, 11}};
  for (std::size_t k = 4; k < 7; ++k) pts[k].x += delta;
  return convex_hull_polyhedron(pts);
}

}  // namespace regrasp::testing
