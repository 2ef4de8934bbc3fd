// The inner faceted ladder: exact piece LPs over converging inner pyramids, the point checked exactly.
#include "quadric/certificates/inner_interior_point.h"

#include "core/union_volume.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/inscribed_pyramid.h"
#include "quadric/faceted/piece_lp.h"

#include <map>
#include <stdexcept>

namespace regrasp {

std::optional<InnerInteriorPoint> inner_interior_point(const Polyhedron& polyhedron, const Rational& mu,
                                                       const std::vector<PieceFace>& piece, std::size_t max_ring) {
  std::vector<UnionVolume> true_volumes;
  for (const PieceFace& f : piece) true_volumes.emplace_back(polyhedron, f.face, mu);
  auto strictly_inside = [&](const Vec3q& x) {
    for (std::size_t i = 0; i < piece.size(); ++i)
      if (true_volumes[i].locate(x, piece[i].side) != Location::inside) return false;
    return true;
  };
  for (std::size_t ring = 8; ring <= max_ring; ring *= 2) {
    std::map<std::size_t, FacetedPyramid> pyramids;  // per face: both sides share it
    std::vector<FacetedVolume> volumes;
    for (const PieceFace& f : piece) {
      auto it = pyramids.find(f.face);
      if (it == pyramids.end()) it = pyramids.emplace(f.face, inscribed_pyramid(polyhedron, f.face, mu, ring)).first;
      volumes.push_back(faceted_volume(polyhedron, f.face, f.side, it->second));
    }
    std::vector<const FacetedVolume*> rows;
    for (const FacetedVolume& v : volumes) rows.push_back(&v);
    const PieceSolution s = solve_piece(rows);
    if (s.status != PieceStatus::interior) continue;
    // t* > 0: x* is strictly inside every inner volume, whose interior lies in int P_i; locate proves it.
    if (!strictly_inside(s.point))
      throw std::logic_error("inner_interior_point: an inner faceted point is not strictly inside the true piece");
    return InnerInteriorPoint{s.point, ring};
  }
  return std::nullopt;
}

}  // namespace regrasp
