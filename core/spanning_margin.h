// Certified rational bounds on how well four normals span: sigma, the smallest facet distance of the
// tetrahedron of their unit vectors (theta-spanning iff sigma > sin theta), and the largest mu of an object.
#pragma once

#include "core/vec3.h"

#include <array>
#include <optional>
#include <vector>

namespace regrasp {

struct RationalBounds {
  Rational lo, hi;  // lo <= value <= hi, from outward-rounded interval arithmetic
};

// sigma of four positively spanning normals (std::invalid_argument otherwise).
// hi - lo is a few units in the last place of a double times sigma for moderate coordinates.
RationalBounds facet_distance_bounds(const std::array<Vec3q, 4>& normals);

// Bounds on mu* = max over positively spanning quadruples of tan(asin sigma): the object has a combo
// for mu iff mu < mu*. nullopt when no four normals positively span (no combo for any mu).
// Cost: the range search of enumerate_combos at mu = 0.
std::optional<RationalBounds> largest_mu_bounds(const std::vector<Vec3q>& normals);

}  // namespace regrasp
