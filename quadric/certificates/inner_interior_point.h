// A rational point strictly inside every factor of a convex piece S = ∩ P_i^{s_i}, from the inner faceted
// piece with ring = 8, 16, 32, … generators (inscribed_pyramid) up to a cap: complete for int S ≠ ∅.
//
// Inputs: polyhedron, mu > 0, the piece (a face may be listed on both sides), the largest ring tried.
// Output: the exact LP point of the first inner faceted piece with t* > 0, returned only after
// UnionVolume::locate finds it strictly inside every factor; nothing when no ring up to the cap has one
// (always so for touching and empty S). Proof that some ring succeeds when int S ≠ ∅: exact-method.md §6.4.
#pragma once

#include "core/polyhedron.h"
#include "quadric/certificates/certificate_check.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace regrasp {

// The largest ring of the decider's fallback (cost: papers/exact-method.md §6.4).
inline constexpr std::size_t kInnerLadderCap = 1024;

struct InnerInteriorPoint {
  Vec3q point;       // strictly inside every factor
  std::size_t ring;  // the ring size that found it
};

std::optional<InnerInteriorPoint> inner_interior_point(const Polyhedron& polyhedron, const Rational& mu,
                                                       const std::vector<PieceFace>& piece,
                                                       std::size_t max_ring = kInnerLadderCap);

}  // namespace regrasp
