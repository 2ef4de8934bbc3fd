// Axis-aligned boxes with exact rational corners, and the regions where the sampling builder draws its
// points: the paper's ad hoc cube (§III-D) and a guaranteed box that provably holds every focus cell.
#pragma once

#include "core/combos.h"
#include "core/polyhedron.h"
#include "core/rational.h"
#include "core/vec3.h"

#include <optional>
#include <vector>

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

// The guaranteed regions (papers/sampling-region.md). Each throws InputError for mu <= 0, a face id out
// of range, or four faces that are not theta-spanning at mu.

// Theorem 1, the margin bound: every point x of the focus cell of `combo` has |x - c| <= R r(sigma, mu),
// r = sqrt(1 + mu^2) / (sigma - mu sqrt(1 - sigma^2)), c the centre of the bounding box of the four
// faces, R the largest distance from c to their vertices, sigma the spanning margin of SPEC §2.
// Returned as the cube c ± (a rational upper bound of R r, from a certified lower bound of sigma).
Box focus_cell_margin_box(const Polyhedron& polyhedron, const Combo& combo, const Rational& mu);

// Theorem 2, the certificate box: a box holding the focus cell of `combo`, from exact dual certificates
// (one per sign pattern and axis direction), each side no wider than focus_cell_margin_box's;
// nullopt when every piece of the cell is certified empty.
std::optional<Box> focus_cell_box(const Polyhedron& polyhedron, const Combo& combo, const Rational& mu);

// One box holding the focus cells of all `combos`: the bounding box of their focus_cell_box
// (the object's bounding box when no cell can be non-empty, so that the region is never void).
Box guaranteed_sampling_region(const Polyhedron& polyhedron, const std::vector<Combo>& combos, const Rational& mu);

}  // namespace regrasp
