// Inner point, outer dual certificate, exact verification, refinement of the facet count.
#include "quadric/certificate_search.h"

#include "quadric/certificates/dual_certificate.h"
#include "quadric/faceted/piece_lp.h"

namespace regrasp {
namespace {

std::vector<const FacetedVolume*> faceted_piece(const FacetedUnionVolumes& v, const std::vector<PieceFace>& piece) {
  std::vector<const FacetedVolume*> out;
  for (const PieceFace& p : piece) out.push_back(&v.volume(p.face, p.side));
  return out;
}

}  // namespace

FacetedLadder::FacetedLadder(const Polyhedron& polyhedron, const Rational& mu, std::vector<std::size_t> facet_counts) {
  for (std::size_t m : facet_counts) {
    inner_.emplace_back(polyhedron, mu, m, PyramidKind::inner);
    outer_.emplace_back(polyhedron, mu, m, PyramidKind::outer);
  }
}

PieceVerdict certify_piece(const Polyhedron& polyhedron, const Rational& mu, const std::vector<UnionVolume>& volumes,
                           const FacetedLadder& ladder, const std::vector<PieceFace>& piece) {
  for (std::size_t level = 0; level < ladder.levels(); ++level) {
    const PieceSolution in = solve_piece(faceted_piece(ladder.inner(level), piece));
    if (in.status == PieceStatus::interior) {
      bool inside = true;  // inner ⊆ true, but the exact test decides, not the LP
      for (const PieceFace& p : piece)
        inside = inside && volumes[p.face].locate(in.point, p.side) == Location::inside;
      if (inside) return {PieceVerdict::Kind::interior, in.point, std::nullopt, ladder.inner(level).facets()};
    }
    const std::vector<const FacetedVolume*> outer = faceted_piece(ladder.outer(level), piece);
    const PieceSolution out = solve_piece(outer);
    if (out.status == PieceStatus::empty) {
      DualCertificate c = dual_certificate(outer, out.multipliers);
      if (check_dual_certificate(polyhedron, mu, piece, c) == DualCheck::proves_empty)
        return {PieceVerdict::Kind::empty, std::nullopt, std::move(c), ladder.outer(level).facets()};
    }
  }
  return {};
}

}  // namespace regrasp
