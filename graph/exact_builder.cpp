// Exact cells (16 pieces, components by face-polygon pieces) and links (witness reuse, then 32 pieces with
// pruning by empty sub-pieces), in parallel, written by index.
#include "graph/exact_builder.h"

#include "core/progress.h"
#include "core/stopwatch.h"
#include "core/union_volume.h"
#include "quadric/certificates/pair_certificate.h"
#include "quadric/decision/cell_geometry.h"
#include "quadric/decision/piece_decision.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>

namespace regrasp {
namespace {

// Piece decisions made, by what kind of piece and by the path that settled them.
struct Counts {
  std::uint64_t fast = 0, algebraic = 0, cell_pieces = 0, face_pieces = 0, link_pieces = 0, pruned = 0, separated = 0;
  void add(const Counts& o) {
    fast += o.fast, algebraic += o.algebraic, cell_pieces += o.cell_pieces, face_pieces += o.face_pieces;
    link_pieces += o.link_pieces, pruned += o.pruned, separated += o.separated;
  }
  void path(const PieceDecision& d) { ++(d.path == PiecePath::fast ? fast : algebraic); }
};


// Separating directions (quadric/certificates/pair_certificate.h) of pairs of factors of two different faces, each
// found on first use (a graph over a few combos of a large object needs few of the n² pairs).
class PairSeparations {
 public:
  PairSeparations(const Polyhedron& polyhedron, const Rational& mu)
      : polyhedron_(polyhedron), mu_(mu), factors_(2 * polyhedron.faces.size()),
        entries_(std::make_unique<Entry[]>(factors_ * factors_)) {}
  // For factors of different faces: w with (w, -w) proving P_a ∩ P_b empty, if one was found.
  const std::optional<Vec3q>& get(PieceFace a, PieceFace b) const {
    Entry& e = entries_[index(a) * factors_ + index(b)];
    std::call_once(e.once, [&] { e.w = separating_direction(polyhedron_, mu_, a, b); });
    return e.w;
  }

  // The first pair (k < l in piece order) of a piece's factors that is separated, with its direction.
  struct Hit {
    std::size_t k, l;
    Vec3q w;
  };
  std::optional<Hit> find(const std::vector<PieceFace>& piece) const {
    for (std::size_t k = 0; k < piece.size(); ++k)
      for (std::size_t l = k + 1; l < piece.size(); ++l)
        if (piece[k].face != piece[l].face)
          if (const std::optional<Vec3q>& w = get(piece[k], piece[l])) return Hit{k, l, *w};
    return std::nullopt;
  }

 private:
  struct Entry {
    std::once_flag once;
    std::optional<Vec3q> w;
  };
  static std::size_t index(PieceFace f) { return 2 * f.face + (f.side == Side::below); }

  const Polyhedron& polyhedron_;
  Rational mu_;
  std::size_t factors_;
  std::unique_ptr<Entry[]> entries_;
};

// A piece proved empty by a separated pair of its factors: w, -w on them and 0 elsewhere is its certificate.
PieceDecision separated_piece(const PairSeparations::Hit& hit, std::size_t factors) {
  PieceDecision d;
  d.status = PieceStatus::empty;
  d.path = PiecePath::fast;
  DualCertificate c{std::vector<Vec3q>(factors)};
  c.w[hit.k] = hit.w;
  c.w[hit.l] = -hit.w;
  d.certificate = std::move(c);
  return d;
}

// A point known to be strictly inside a piece, with its double form when every coordinate is exactly a
// double (the fast path's points are): then UnionVolume's certified filter can test it without rationals.
struct KnownPoint {
  Vec3q exact;
  std::optional<Vec3d> as_double;
  explicit KnownPoint(const Vec3q& x) : exact(x) {
    const Vec3d d{x.x.get_d(), x.y.get_d(), x.z.get_d()};
    if (rational_from_double(d.x) == x.x && rational_from_double(d.y) == x.y && rational_from_double(d.z) == x.z)
      as_double = d;
  }
};

// x strictly inside U. The filter's `inside` certifies every clause of U's inequality with a margin, so x
// is interior (papers/union-volume.md §3); `outside` certifies x not in U; else the exact locate decides.
bool strictly_inside(const UnionVolume& u, const KnownPoint& x) {
  if (x.as_double) {
    const FilterVerdict v = u.filter()(*x.as_double);
    if (v != FilterVerdict::uncertain) return v == FilterVerdict::inside;
  }
  return u.locate(x.exact) == Location::inside;
}

// A decided cell, with what the link pass needs.
struct CellResult {
  PieceStatus status = PieceStatus::empty;
  std::array<PieceStatus, 16> pieces{};  // by sign pattern
  std::vector<KnownPoint> interior_points;  // the points of its interior pieces, in pattern order
  std::optional<Vec3q> witness;
  std::size_t components = 0;
  std::vector<PieceDecision> decisions;  // all 16, kept with --certificates (pruned link pieces extend them)
  Counts counts;
};

// Connected components of the union of the non-empty pieces. Pieces one sign apart (face k) meet iff the
// piece listing face k on both sides (F_k within the other three factors) is non-empty; pieces further
// apart meet only on F_i ∩ F_j ∩ ..., which lies in the single-flip pieces between them too, so these
// edges give the components (papers/exact-graph.md §2).
std::size_t count_components(const PieceDecider& decider, const Combo& combo, const std::array<PieceStatus, 16>& pieces,
                             Counts& counts) {
  std::array<unsigned, 16> parent;
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](unsigned p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];
    return p;
  };
  for (unsigned p = 0; p < 16; ++p)
    for (std::size_t k = 0; k < 4; ++k) {
      const unsigned q = p | (1u << k);
      if (q == p || pieces[p] == PieceStatus::empty || pieces[q] == PieceStatus::empty) continue;
      if (find(p) == find(q)) continue;
      std::vector<PieceFace> piece;
      for (std::size_t j = 0; j < 4; ++j) {
        if (j == k) {
          piece.push_back({combo[j], Side::above});
          piece.push_back({combo[j], Side::below});
        } else {
          piece.push_back({combo[j], side_of(p, j)});
        }
      }
      const PieceDecision d = decider.decide(piece);
      counts.path(d);
      ++counts.face_pieces;
      if (d.status != PieceStatus::empty) parent[find(p)] = find(q);
    }
  std::size_t components = 0;
  for (unsigned p = 0; p < 16; ++p) components += pieces[p] != PieceStatus::empty && find(p) == p;
  return components;
}

// Decides a piece, unless a separated pair of its factors proves it empty.
PieceDecision decide_piece(const PieceDecider& decider, const PairSeparations& separations,
                           const std::vector<PieceFace>& piece, std::uint64_t& decided, Counts& counts) {
  if (const auto hit = separations.find(piece)) {
    ++counts.separated;
    return separated_piece(*hit, piece.size());
  }
  PieceDecision d = decider.decide(piece);
  counts.path(d);
  ++decided;
  return d;
}

CellResult decide_cell(const PieceDecider& decider, const PairSeparations& separations, const Combo& combo,
                       bool keep) {
  CellResult c;
  std::optional<Vec3q> touching_point;
  for (unsigned p = 0; p < 16; ++p) {
    PieceDecision d = decide_piece(decider, separations, piece_of(combo, p), c.counts.cell_pieces, c.counts);
    c.pieces[p] = d.status;
    c.status = strongest(c.status, d.status);
    if (d.status == PieceStatus::interior) c.interior_points.emplace_back(*d.point);
    if (d.status == PieceStatus::touching && !touching_point && d.point) touching_point = d.point;
    if (keep) c.decisions.push_back(std::move(d));
  }
  c.witness = !c.interior_points.empty() ? std::optional<Vec3q>(c.interior_points.front().exact) : touching_point;
  c.components = count_components(decider, combo, c.pieces, c.counts);
  return c;
}

struct LinkResult {
  PieceStatus status = PieceStatus::empty;
  std::optional<Vec3q> witness;
  bool by_reuse = false;
  std::vector<PieceCertificate> pieces;
  Counts counts;
};

// An empty sub-piece's dual certificate as one of the link piece: w = 0 for the fifth face keeps
// sum w = 0, lies in every polar cone and adds max w·v = 0 to sigma.
std::vector<Vec3q> extend_dual(const std::vector<Vec3q>& w, const Combo& cell, const std::array<std::size_t, 5>& link) {
  std::vector<Vec3q> out;
  for (std::size_t f : link) {
    const auto at = std::find(cell.begin(), cell.end(), f);
    out.push_back(at == cell.end() ? Vec3q{} : w[at - cell.begin()]);
  }
  return out;
}

std::size_t fifth_face(const Combo& end, const Combo& other) {
  return *std::find_if(other.begin(), other.end(),
                       [&](std::size_t f) { return std::find(end.begin(), end.end(), f) == end.end(); });
}

LinkResult decide_link(const PieceDecider& decider, const PairSeparations& separations,
                       const std::vector<UnionVolume>& volumes,
                       const std::vector<Combo>& combos, const std::vector<CellResult>& cells, std::size_t a,
                       std::size_t b, bool keep) {
  LinkResult l;
  const std::array<std::size_t, 5> faces = link_faces(make_link_key(combos[a], combos[b]));
  // Reuse: a point strictly inside a piece of a cell on four of the five faces and strictly inside the
  // fifth union volume is strictly inside all five. The two ends first, then any other combo among the
  // five faces (by the face it leaves out).
  std::vector<std::pair<std::size_t, std::size_t>> sources;  // (cell, the face it leaves out)
  sources.emplace_back(a, fifth_face(combos[a], combos[b]));
  sources.emplace_back(b, fifth_face(combos[b], combos[a]));
  for (std::size_t drop = 0; drop < 5; ++drop) {
    Combo four;
    for (std::size_t k = 0, j = 0; k < 5; ++k)
      if (k != drop) four[j++] = faces[k];
    const auto at = std::lower_bound(combos.begin(), combos.end(), four);
    const std::size_t c = static_cast<std::size_t>(at - combos.begin());
    if (at != combos.end() && *at == four && c != a && c != b) sources.emplace_back(c, faces[drop]);
  }
  for (auto [cell, fifth] : sources)
    for (const KnownPoint& x : cells[cell].interior_points)
      if (strictly_inside(volumes[fifth], x)) {
        l.status = PieceStatus::interior;
        l.witness = x.exact;
        l.by_reuse = true;
        return l;
      }
  // Which end's empty sub-piece prunes a pattern (its certificate then serves the link piece).
  auto pruning_end = [&](unsigned pattern) -> std::optional<std::size_t> {
    for (std::size_t end : {a, b}) {
      const unsigned sub = sub_pattern(pattern, faces, combos[end]);
      if (cells[end].pieces[sub] != PieceStatus::empty) continue;
      if (!keep || cells[end].decisions[sub].certificate) return end;
    }
    return std::nullopt;
  };
  auto both_interior = [&](unsigned pattern) {
    return cells[a].pieces[sub_pattern(pattern, faces, combos[a])] == PieceStatus::interior &&
           cells[b].pieces[sub_pattern(pattern, faces, combos[b])] == PieceStatus::interior;
  };
  // Pieces whose two sub-pieces are interior first: they are the likely interior ones.
  std::vector<unsigned> order;
  for (bool first : {true, false})
    for (unsigned p = 0; p < 32; ++p)
      if (both_interior(p) == first) order.push_back(p);

  std::array<std::optional<PieceDecision>, 32> decided;
  std::optional<Vec3q> touching_point;
  for (unsigned p : order) {
    if (pruning_end(p)) {
      ++l.counts.pruned;
      continue;
    }
    PieceDecision d = decide_piece(decider, separations, piece_of(faces, p), l.counts.link_pieces, l.counts);
    l.status = strongest(l.status, d.status);
    if (d.status == PieceStatus::interior) {
      l.witness = d.point;
      return l;
    }
    if (d.status == PieceStatus::touching && !touching_point && d.point) touching_point = d.point;
    decided[p] = std::move(d);
  }
  l.witness = touching_point;
  if (keep)
    for (unsigned p = 0; p < 32; ++p) {
      if (decided[p]) {
        l.pieces.push_back(piece_certificate(*decided[p], sides_text(p, 5)));
        continue;
      }
      const std::size_t end = *pruning_end(p);
      PieceCertificate c = piece_certificate(cells[end].decisions[sub_pattern(p, faces, combos[end])], sides_text(p, 5));
      c.dual = extend_dual(c.dual, combos[end], faces);
      l.pieces.push_back(std::move(c));
    }
  return l;
}

}  // namespace

PieceCertificate piece_certificate(const PieceDecision& d, std::string sides) {
  PieceCertificate c;
  c.sides = std::move(sides);
  c.status = d.status;
  c.point = d.point;
  c.algebraic_point = d.algebraic_point;
  if (d.certificate) c.dual = d.certificate->w;
  c.tangency = d.tangency;
  c.path = d.path;
  return c;
}

SwitchingGraph build_exact(const Polyhedron& polyhedron, const Rational& mu, std::vector<Combo> combos,
                           const ExactOptions& options) {
  SwitchingGraph g;
  g.mu = mu;
  g.method.name = "exact";
  auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  g.method.parameters["mode"] =
      std::string(options.mode == DecisionMode::algebraic_only ? "algebraic_only" : "fast");
  g.method.parameters["include_touching"] = flag(options.include_touching);
  g.method.parameters["certificates"] = flag(options.certificates);
  g.method.parameters["geometry"] = flag(options.geometry);

  Stopwatch start;
  const PieceDecider decider(polyhedron, mu, options.mode);
  const PairSeparations separations(polyhedron, mu);
  std::vector<UnionVolume> volumes;
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f) volumes.emplace_back(polyhedron, f, mu);

  std::vector<CellResult> cells(combos.size());
  {
    if (options.progress) options.progress->restart("exact cells", combos.size());
    tbb::parallel_for(std::size_t{0}, combos.size(), [&](std::size_t i) {
      cells[i] = decide_cell(decider, separations, combos[i], options.certificates);
      if (options.progress) options.progress->advance(1);
    });
  }
  Counts counts;
  std::uint64_t disconnected = 0;
  for (std::size_t i = 0; i < combos.size(); ++i) {
    const CellResult& r = cells[i];
    Cell& c = g.cells[combos[i]];
    c.status = r.status;
    c.witness = r.witness;
    c.components = r.components;
    if (options.certificates && r.status != PieceStatus::interior)
      for (unsigned p = 0; p < 16; ++p) c.pieces.push_back(piece_certificate(r.decisions[p], sides_text(p, 4)));
    counts.add(r.counts);
    disconnected += r.components > 1;
  }
  g.timing["cells"] = start.seconds();

  if (options.geometry) {
    start.restart();
    const FocusCellGeometry cell_geometry(polyhedron, mu);
    std::vector<std::optional<CellGeometry>> geometry(combos.size());
    if (options.progress) options.progress->restart("exact geometry", combos.size());
    tbb::parallel_for(std::size_t{0}, combos.size(), [&](std::size_t i) {
      if (cells[i].status != PieceStatus::empty) geometry[i] = cell_geometry.geometry(combos[i], cells[i].pieces);
      if (options.progress) options.progress->advance(1);
    });
    for (std::size_t i = 0; i < combos.size(); ++i) g.cells[combos[i]].geometry = std::move(geometry[i]);
    g.timing["geometry"] = start.seconds();
  }

  // Candidate links: pairs of accepted cells sharing three faces, found through their shared triples.
  start.restart();
  auto accepted = [&](const CellResult& c) {
    return c.status == PieceStatus::interior || (options.include_touching && c.status == PieceStatus::touching);
  };
  std::vector<bool> keep(combos.size());
  for (std::size_t i = 0; i < combos.size(); ++i) keep[i] = accepted(cells[i]);
  const std::vector<std::pair<std::size_t, std::size_t>> candidates = three_face_pairs(combos, keep);

  std::vector<LinkResult> links(candidates.size());
  {
    if (options.progress) options.progress->restart("exact links", candidates.size());
    tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t l) {
      links[l] = decide_link(decider, separations, volumes, combos, cells, candidates[l].first, candidates[l].second,
                             options.certificates);
      if (options.progress) options.progress->advance(1);
    });
  }
  std::uint64_t reused = 0;
  for (std::size_t l = 0; l < candidates.size(); ++l) {
    LinkResult& r = links[l];
    Link& link = g.links[make_link_key(combos[candidates[l].first], combos[candidates[l].second])];
    link.status = r.status;
    link.witness = r.witness;
    link.pieces = std::move(r.pieces);
    counts.add(r.counts);
    reused += r.by_reuse;
  }
  g.timing["links"] = start.seconds();

  g.combos = std::move(combos);
  update_counts(g);
  g.stats["link_candidates"] = candidates.size();
  g.stats["links_by_reuse"] = reused;
  g.stats["pieces_fast"] = counts.fast;
  g.stats["pieces_algebraic"] = counts.algebraic;
  g.stats["cell_pieces"] = counts.cell_pieces;
  g.stats["face_pieces"] = counts.face_pieces;
  g.stats["link_pieces"] = counts.link_pieces;
  g.stats["pieces_pruned"] = counts.pruned;
  g.stats["pieces_separated"] = counts.separated;
  g.stats["cells_disconnected"] = disconnected;
  return g;
}

}  // namespace regrasp
