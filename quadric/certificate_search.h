// The certificate fast path for a convex piece of the TRUE union volumes (issue 4 item 2): the
// inner faceted piece proposes an interior point, the outer one a dual certificate; both are then
// verified exactly (UnionVolume::locate, check_dual_certificate) and the facet count is refined
// 8 -> 16 -> 32 -> 64 until one of them settles the piece. What stays undecided is left to the exact
// algebraic path; nothing is guessed.
#pragma once

#include "quadric/certificates/certificate_check.h"
#include "quadric/faceted/faceted_volume.h"

#include <optional>
#include <vector>

namespace regrasp {

// Inner and outer faceted volumes of every face at each facet count of the refinement.
class FacetedLadder {
 public:
  FacetedLadder(const Polyhedron& polyhedron, const Rational& mu, std::vector<std::size_t> facet_counts = {8, 16, 32, 64});
  std::size_t levels() const { return inner_.size(); }
  const FacetedUnionVolumes& inner(std::size_t level) const { return inner_[level]; }
  const FacetedUnionVolumes& outer(std::size_t level) const { return outer_[level]; }

 private:
  std::vector<FacetedUnionVolumes> inner_, outer_;
};

struct PieceVerdict {
  enum class Kind { interior, empty, undecided } kind = Kind::undecided;
  std::optional<Vec3q> point;                 // interior: strictly inside every true P_i^{s_i}
  std::optional<DualCertificate> certificate; // empty: passes check_dual_certificate as proves_empty
  std::size_t facets = 0;                     // the facet count that settled it (0: undecided)
};

// Inputs: the polyhedron, mu, its true union volumes (one per face), the ladder, the piece.
PieceVerdict certify_piece(const Polyhedron& polyhedron, const Rational& mu, const std::vector<UnionVolume>& volumes,
                           const FacetedLadder& ladder, const std::vector<PieceFace>& piece);

}  // namespace regrasp
