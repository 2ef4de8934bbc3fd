// Faceted cells and links: piece LPs over sign patterns, with pruning and witness reuse for links.
#include "graph/faceted_builder.h"

#include "core/stopwatch.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/piece_lp.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <map>
#include <optional>

namespace regrasp {
namespace {

// A decided cell or link, with what the link pass needs: each piece's status once solved.
struct Decision {
  PieceStatus status = PieceStatus::empty;
  std::optional<Vec3q> witness;
  unsigned witness_pattern = 0;
  std::vector<std::optional<PieceStatus>> pieces;  // by sign pattern; unset: not solved (early exit)
  std::uint64_t lps = 0;
};

// Solves the pieces of `faces` in pattern order, stopping at the first interior one. `skip(pattern)` says
// a piece is known to be empty.
template <std::size_t K, class Skip>
Decision decide(const FacetedUnionVolumes& volumes, const std::array<std::size_t, K>& faces, Skip skip) {
  Decision d;
  d.pieces.resize(1u << K);
  for (unsigned pattern = 0; pattern < (1u << K); ++pattern) {
    if (skip(pattern)) continue;
    std::vector<const FacetedVolume*> piece;
    for (std::size_t k = 0; k < K; ++k) piece.push_back(&volumes.volume(faces[k], side_of(pattern, k)));
    const PieceSolution s = solve_piece(piece);
    ++d.lps;
    d.pieces[pattern] = s.status;
    const bool better = !d.witness || (s.status == PieceStatus::interior && d.status != PieceStatus::interior);
    if (s.status != PieceStatus::empty && better) {
      d.status = s.status;
      d.witness = s.point;
      d.witness_pattern = pattern;
    }
    if (d.status == PieceStatus::interior) break;
  }
  return d;
}

// The pattern of a piece whose faceted volumes all hold `x` strictly (bit k set: face k below), if any.
template <std::size_t K>
std::optional<unsigned> strict_pattern(const FacetedUnionVolumes& volumes, const std::array<std::size_t, K>& faces,
                                       const Vec3q& x) {
  unsigned pattern = 0;
  for (std::size_t k = 0; k < K; ++k) {
    if (locate(volumes.volume(faces[k], Side::above), x) == Location::inside) continue;
    if (locate(volumes.volume(faces[k], Side::below), x) != Location::inside) return std::nullopt;
    pattern |= 1u << k;
  }
  return pattern;
}

// What the hint graphs settle for one element (`status_in(g)`: its status in g, or none if not listed).
// Empty in the containing graph: empty. A hint point strictly inside one of its pieces: interior.
template <std::size_t K, class StatusIn, class WitnessIn>
std::optional<Decision> from_hints(const FacetedUnionVolumes& volumes, const FacetedOptions& o,
                                   const std::array<std::size_t, K>& faces, StatusIn status_in, WitnessIn witness_in) {
  if (o.containing && status_in(*o.containing) == std::optional<CellStatus>(CellStatus::empty)) {
    Decision d;
    d.pieces.assign(1u << K, PieceStatus::empty);
    return d;
  }
  if (o.points) {
    if (const std::optional<Vec3q> x = witness_in(*o.points))
      if (const std::optional<unsigned> pattern = strict_pattern(volumes, faces, *x)) {
        Decision d;
        d.status = PieceStatus::interior;
        d.witness = x;
        d.witness_pattern = *pattern;
        d.pieces.resize(1u << K);
        return d;
      }
  }
  return std::nullopt;
}

}  // namespace

SwitchingGraph build_faceted(const Polyhedron& polyhedron, const Rational& mu, std::vector<Combo> combos,
                             const FacetedOptions& options) {
  SwitchingGraph g;
  g.mu = mu;
  g.method.name = "faceted";
  g.method.parameters["facets"] = static_cast<std::uint64_t>(options.facets);
  g.method.parameters["side"] = std::string(to_string(options.side));
  Stopwatch start;
  const FacetedUnionVolumes volumes(polyhedron, mu, options.facets, options.side);

  std::vector<Decision> cells(combos.size());
  std::atomic<std::uint64_t> hinted{0};
  tbb::parallel_for(std::size_t{0}, combos.size(), [&](std::size_t i) {
    const auto status_in = [&](const SwitchingGraph& h) -> std::optional<CellStatus> {
      const Cell* c = find_cell(h, combos[i]);
      return c ? std::optional<CellStatus>(c->status) : std::nullopt;
    };
    const auto witness_in = [&](const SwitchingGraph& h) -> std::optional<Vec3q> {
      const Cell* c = find_cell(h, combos[i]);
      return c && c->status == CellStatus::interior ? c->witness : std::nullopt;
    };
    if (std::optional<Decision> d = from_hints(volumes, options, combos[i], status_in, witness_in)) {
      cells[i] = std::move(*d);
      ++hinted;
    } else {
      cells[i] = decide(volumes, combos[i], [](unsigned) { return false; });
    }
    if (options.progress) options.progress->advance(1);
  });
  std::uint64_t lps = 0;
  for (std::size_t i = 0; i < combos.size(); ++i) {
    Cell& c = g.cells[combos[i]];
    c.status = cells[i].status;
    c.witness = cells[i].witness;
    lps += cells[i].lps;
  }
  g.timing["cells"] = start.seconds();

  // Candidate links: pairs of non-empty cells sharing three faces, found through their shared triples.
  start.restart();
  std::vector<bool> keep(combos.size());
  for (std::size_t i = 0; i < combos.size(); ++i) keep[i] = cells[i].status != PieceStatus::empty;
  const std::vector<std::pair<std::size_t, std::size_t>> candidates = three_face_pairs(combos, keep);

  std::vector<Decision> links(candidates.size());
  std::atomic<std::uint64_t> reused{0};
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t l) {
    const auto [a, b] = candidates[l];
    const std::array<std::size_t, 5> faces = link_faces(make_link_key(combos[a], combos[b]));
    const auto status_in = [&](const SwitchingGraph& h) -> std::optional<CellStatus> {
      const Link* link = find_link(h, combos[a], combos[b]);
      return link ? std::optional<CellStatus>(link->status) : std::nullopt;
    };
    const auto witness_in = [&](const SwitchingGraph& h) -> std::optional<Vec3q> {
      const Link* link = find_link(h, combos[a], combos[b]);
      return link && link->status == CellStatus::interior ? link->witness : std::nullopt;
    };
    if (std::optional<Decision> d = from_hints(volumes, options, faces, status_in, witness_in)) {
      links[l] = std::move(*d);
      ++hinted;
      if (options.progress) options.progress->advance(1);
      return;
    }
    // Reuse: a cell's interior witness strictly inside the fifth face's faceted volume is a link witness.
    for (std::size_t end : {a, b}) {
      const Decision& cell = cells[end];
      if (cell.status != PieceStatus::interior) continue;
      const std::size_t other = end == a ? b : a;
      const std::size_t fifth = *std::find_if(combos[other].begin(), combos[other].end(), [&](std::size_t f) {
        return std::find(combos[end].begin(), combos[end].end(), f) == combos[end].end();
      });
      for (Side side : {Side::above, Side::below})
        if (locate(volumes.volume(fifth, side), *cell.witness) == Location::inside) {
          links[l].status = PieceStatus::interior;
          links[l].witness = cell.witness;
          ++reused;
          if (options.progress) options.progress->advance(1);
          return;
        }
    }
    links[l] = decide(volumes, faces, [&](unsigned pattern) {
      for (std::size_t end : {a, b}) {
        const std::optional<PieceStatus>& sub = cells[end].pieces[sub_pattern(pattern, faces, combos[end])];
        if (sub && *sub == PieceStatus::empty) return true;
      }
      return false;
    });
    if (options.progress) options.progress->advance(1);
  });
  for (std::size_t l = 0; l < candidates.size(); ++l) {
    Link& link = g.links[make_link_key(combos[candidates[l].first], combos[candidates[l].second])];
    link.status = links[l].status;
    link.witness = links[l].witness;
    lps += links[l].lps;
  }
  g.timing["links"] = start.seconds();

  g.combos = std::move(combos);
  update_counts(g);
  g.stats["pieces_solved"] = lps;
  g.stats["link_candidates"] = candidates.size();
  g.stats["links_by_reuse"] = reused.load();
  if (options.containing || options.points) g.stats["settled_by_hints"] = hinted.load();
  return g;
}

}  // namespace regrasp
