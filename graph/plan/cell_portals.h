// Portals between the convex pieces of a focus cell (papers/plans.md §3): where pieces s and s' (face i's
// sign flipped) meet with room, a rational point x* in the relative interior of F_i strictly inside the
// other three factors P_j^{s_j}, and its two nudges x* ± ε N_i, one strictly inside each piece.
//
// The alignment x*- ↔ x*+ runs along N_i (steep), crossing the plane of F_i at x* ∈ R_i(x*±): so it joins
// the two pieces, and only pieces that share a point (one component of the cell). A double LP in the plane
// of F_i over inner faceted pyramids proposes x*; exact tests decide. Not finding one proves nothing.
#pragma once

#include "core/piece.h"
#include "core/polyhedron.h"
#include "graph/plan/plan_moves.h"
#include "quadric/faceted/double_piece_lp.h"
#include "quadric/faceted/lp_frame.h"

#include <cstddef>
#include <map>
#include <tuple>
#include <optional>
#include <utility>
#include <vector>

namespace regrasp {

struct Portal {
  std::size_t slot = 0;     // the face whose polygon is crossed
  Vec3q point;              // x*: h_slot = 0, in the open polygon, strictly inside the other factors
  Vec3q above, below;       // x* ± ε N_slot: strictly inside the pieces above and below F_slot
  PiecePattern above_pattern = 0;  // the piece of `above` (bit `slot` clear); `below` has the bit set
};

// The piece holding x in its interior: x strictly inside all four union volumes with non-zero heights;
// nullopt otherwise (x on a face plane or not interior to the cell).
std::optional<PiecePattern> strict_piece_pattern(const GraspVolumes& volumes, const Vec3q& x);

// Inputs: the four union volumes of a cell, a slot, a point x, and optionally an estimate of the room around
// x (default: the size of the polygon's first edge). The portal at x when x is exactly on the plane of
// F_slot, in its open polygon, and strictly inside the other three union volumes with non-zero heights;
// ε = 2^-k (N_slot as given, ε |N_slot|_1 at most `reach`) is halved until both nudges are strictly inside
// their pieces.
std::optional<Portal> portal_at(const GraspVolumes& volumes, std::size_t slot, const Vec3q& x,
                                std::optional<Rational> reach = std::nullopt);

// Proposes and checks portals of cells of one object, with the faceted rows of each face side cached.
class PortalFinder {
 public:
  // Inputs: the object and its friction coefficient (mu > 0); m-facet inner pyramids for the proposer.
  PortalFinder(const Polyhedron& polyhedron, const Rational& mu, std::size_t facets = 8);

  // The portal between the pieces `pattern` and `pattern ^ (1 << slot)` of the cell of `volumes` (bit
  // `slot` of pattern is ignored), or nullopt when the proposer finds none with room or it fails the check.
  std::optional<Portal> find(const GraspVolumes& volumes, PiecePattern pattern, std::size_t slot);

  // Every portal found for the cell: one per pair of pieces one sign apart (32 pairs).
  std::vector<Portal> portals(const GraspVolumes& volumes);

 private:
  const std::vector<LpRow>& rows(std::size_t face, Side side);
  // Some corner of `face` lies strictly on `side` of the plane of `other` (cached per pair).
  bool reaches(const UnionVolume& face, const UnionVolume& other, Side side);

  const Polyhedron& polyhedron_;
  double mu_;
  std::size_t facets_;
  LpFrame frame_;
  std::map<std::pair<std::size_t, int>, std::vector<LpRow>> rows_;
  std::map<std::tuple<std::size_t, std::size_t, int>, bool> reaches_;
};

}  // namespace regrasp
