// Axis-aligned boxes with exact rational corners, and the regions where the sampling builder draws its
// points: the paper's ad hoc cube (§III-D) and a guaranteed box that provably holds every focus cell.
#pragma once

#include "core/polyhedron.h"
#include "core/rational.h"
#include "core/vec3.h"

namespace regrasp {

// The closed box [lo.x, hi.x] × [lo.y, hi.y] × [lo.z, hi.z]; lo <= hi componentwise.
struct Box {
  Vec3q lo, hi;
  friend bool operator==(const Box&, const Box&) = default;
};

// x in the closed box, decided exactly.
bool contains(const Box& box, const Vec3q& x);
// `inner` lies in the closed box `outer`.
bool contains(const Box& outer, const Box& inner);

// The centre (lo + hi) / 2 and the largest side max_k (hi_k - lo_k).
Vec3q centre(const Box& box);
Rational largest_extent(const Box& box);

// The smallest axis-aligned box holding every vertex of every face.
// Throws InputError for a polyhedron without faces.
Box bounding_box(const Polyhedron& polyhedron);

// The paper's region: the smallest axis-aligned cube holding the object (side = the bounding box's
// largest extent, centred at the bounding box's centre), scaled by `factor` (> 0) about its centre.
Box paper_sampling_region(const Polyhedron& polyhedron, const Rational& factor = 4);

}  // namespace regrasp
