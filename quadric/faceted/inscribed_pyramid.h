// Inner pyramids of a face's friction cone K that converge to K as the ring grows: `ring` generators
// exactly on an ellipse within relative 2^-b of K's circle, plus the cone generators of the face's strips.
//
// faceted_pyramid's inner pyramids stay a relative ~2^-20 inside K for every m (a fixed margin and a
// 2^-24 grid); these do not (papers/exact-method.md §6.4, which proves the bound used here):
//   every k in K is within delta mu |k| of the pyramid, delta = 1 - (1 - 2^-b) cos(pi / ring + 2^(1-b)),
//   b = 2 ceil(log2 ring) + 8,
// and a strip of an edge with rational length |e| is bounded by the very plane of the true strip.
#pragma once

#include "core/polyhedron.h"
#include "quadric/faceted/faceted_pyramid.h"

#include <cstddef>

namespace regrasp {

// The bits b of the ring's precision for `ring` generators.
int inscribed_pyramid_bits(std::size_t ring);

// Inputs: polyhedron, face, mu > 0, ring >= 4 (the generators at angles about 2 pi j / ring).
// Output: an inner pyramid about the face's normal that passes verify_pyramid, its generators the
// extreme ones of the ring and of the strip generators N ± (mu / hi)(e × N), hi >= |e| (= when rational).
FacetedPyramid inscribed_pyramid(const Polyhedron& polyhedron, std::size_t face, const Rational& mu,
                                 std::size_t ring);

}  // namespace regrasp
