// The exact geometry of a focus cell (papers/exact-method.md §6.5): its vertices and bounding box.
//
// The cell C = U_a ∩ U_b ∩ U_c ∩ U_d is handled as one set, not piece by piece: its boundary patches are
// the strips and cone sectors of every P_f^± (face polygons lie inside U_f and bound no cell), each
// system of their surfaces is solved once, and the non-empty pieces only prune (exact LPs).
#include "quadric/decision/cell_geometry.h"

#include "core/rational_math.h"
#include "quadric/decision/algebraic_context.h"
#include "quadric/faceted/piece_lp.h"
#include "quadric/pencil_split.h"
#include "quadric/system_cache.h"
#include "quadric/tangent_line.h"

#include <algorithm>
#include <functional>
#include <map>
#include <string>

namespace regrasp {
namespace {

// A boundary patch of the cell, with the non-empty pieces whose outer faceted piece meets its region.
struct CellPatch {
  std::size_t slot;  // position of its face in the combo
  Side side;
  const Patch* patch;
  Region region;
  unsigned pieces;
};

// A surface carrying boundary patches of one face of the cell (identical ones merged).
struct CellSurface {
  Surface surface;
  std::size_t slot;
  std::vector<std::size_t> patches;  // into CellWork::patches
};

Vec3q axis(int k) {
  Vec3q e{};
  (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
  return e;
}

// The working state of one cell.
struct CellWork {
  const AlgebraicContext& context;
  const Combo& combo;
  std::vector<const PieceBoundary*> faces;        // the combo's faces: shared edges and apexes of surfaces
  std::array<std::vector<HalfSpace>, 16> outer;   // the outer faceted piece of each pattern at 8 facets
  unsigned non_empty = 0;                         // patterns of the non-empty pieces
  std::vector<CellPatch> patches;
  std::vector<CellSurface> surfaces;
  std::vector<Candidate> vertices;
  std::vector<Candidate> extremes;                // further points of C that may attain a box extreme
  const LpFrame& frame;

  CellWork(const AlgebraicContext& i, const Combo& c, const std::array<PieceStatus, 16>& statuses)
      : context(i), combo(c), frame(i.frame) {
    for (const PieceFace& f : piece_of(combo, 0)) faces.push_back(&context.boundary(f));
    for (unsigned p = 0; p < 16; ++p) {
      if (statuses[p] == PieceStatus::empty) continue;
      non_empty |= 1u << p;
      for (const PieceFace& f : piece_of(combo, p)) {
        const auto& h = context.outer[0].volume(f.face, f.side).halfspaces;
        outer[p].insert(outer[p].end(), h.begin(), h.end());
      }
    }
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < 4; ++k)
      for (Side s : {Side::above, Side::below}) {
        const PieceBoundary& b = boundary(k, s);
        for (std::size_t j = 0; j < b.strips.size(); ++j) add_patch(k, s, b.strips[j], strip_region(b, j), index);
        for (const Patch& cone : b.cones) add_patch(k, s, cone, patch_region(cone), index);
      }
  }

  const PieceBoundary& boundary(std::size_t slot, Side s) const { return context.boundary(combo[slot], s); }

  // The outer piece of pattern p meets every region; false proves that the true piece misses them.
  bool outer_meets(unsigned p, const std::vector<const Region*>& regions) const {
    std::vector<HalfSpace> rows = outer[p];
    for (const Region* r : regions) rows.insert(rows.end(), r->begin(), r->end());
    return !disjoint(rows, frame);
  }
  // The non-empty pieces among `mask` whose outer piece meets every region.
  unsigned meeting(unsigned mask, const std::vector<const Region*>& regions) const {
    unsigned out = 0;
    for (unsigned p = 0; p < 16; ++p)
      if ((mask & non_empty & (1u << p)) && outer_meets(p, regions)) out |= 1u << p;
    return out;
  }

  void add_patch(std::size_t slot, Side s, const Patch& patch, Region region, std::map<std::string, std::size_t>& index) {
    const unsigned pieces = meeting(patterns_with(slot, s), {&region});
    if (!pieces) return;
    const Quadric q = normalised(patch.surface);
    const std::string key = std::to_string(slot) + ":" + quadric_key(q);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, surfaces.size()).first;
      surfaces.push_back({Surface{q, quadric_key(q), combo[slot], {}}, slot, {}});
    }
    surfaces[it->second].patches.push_back(patches.size());
    patches.push_back({slot, s, &patch, std::move(region), pieces});
  }

  // Some patch of each surface and the extra regions meet in the outer piece of a non-empty piece.
  bool may_meet(std::initializer_list<const CellSurface*> ss, const Region* extra = nullptr, unsigned mask = ~0u) const {
    std::vector<const CellPatch*> chosen;
    std::function<bool(std::size_t, unsigned)> search = [&](std::size_t i, unsigned m) {
      if (!m) return false;
      if (i == ss.size()) {
        if (chosen.size() == 1 && !extra) return true;  // the patch's own test
        std::vector<const Region*> r;
        for (const CellPatch* p : chosen) r.push_back(&p->region);
        if (extra) r.push_back(extra);
        return meets(m, r);
      }
      for (std::size_t p : ss.begin()[i]->patches) {
        chosen.push_back(&patches[p]);
        const bool hit = search(i + 1, m & patches[p].pieces);
        chosen.pop_back();
        if (hit) return true;
      }
      return false;
    };
    return search(0, mask & non_empty);
  }
  bool meets(unsigned mask, const std::vector<const Region*>& regions) const {
    for (unsigned p = 0; p < 16; ++p)
      if ((mask & (1u << p)) && outer_meets(p, regions)) return true;
    return false;
  }

  bool in_cell(const Candidate& x) const {
    auto sign_of = [&](const Quadric& q) { return x.sign(q); };
    for (std::size_t k = 0; k < 4; ++k)
      if (locate_in_piece(boundary(k, Side::above), sign_of) == Location::outside &&
          locate_in_piece(boundary(k, Side::below), sign_of) == Location::outside)
        return false;
    return true;
  }
  bool on_patch(const Candidate& x, const CellSurface& s) const {
    auto sign_of = [&](const Quadric& q) { return x.sign(q); };
    return std::any_of(s.patches.begin(), s.patches.end(),
                       [&](std::size_t p) { return patch_contains(*patches[p].patch, sign_of); });
  }
  void add_vertex(const Candidate& x) {
    if (std::none_of(vertices.begin(), vertices.end(), [&](const Candidate& y) { return same_point(x, y); }))
      vertices.push_back(x);
  }

  // V0: the corners of the faces lying in C (four strip planes meet only there).
  void corner_vertices() {
    for (std::size_t k = 0; k < 4; ++k)
      for (const Vec3q& v : boundary(k, Side::above).vertices)
        if (in_cell(rational_candidate(v))) add_vertex(rational_candidate(v));
  }

  // V1, V2: a face edge (strips + and −) or a generator ray (strip and cone of one side) of one face
  // meeting a patch of another face's surface, the line not on that surface (then finitely many points).
  void line_vertices() {
    for (std::size_t k = 0; k < 4; ++k) {
      const PieceBoundary& above = boundary(k, Side::above);
      for (std::size_t curve = 0; curve < above.curves.size(); ++curve) {
        struct OnSide {
          const BoundaryCurve* curve;
          Region region;
          unsigned pieces;  // the pieces holding it
        };
        std::vector<OnSide> sides;  // the curve on each side that may meet C
        for (Side s : {Side::above, Side::below}) {
          const BoundaryCurve& cv = boundary(k, s).curves[curve];
          Region r = curve_region(cv);
          const unsigned pieces = curve % 3 == 0 ? ~0u : patterns_with(k, s);
          if (meeting(pieces, {&r})) sides.push_back({&cv, std::move(r), pieces});
          if (curve % 3 == 0) break;  // a face edge is the same segment on both sides
        }
        for (const CellSurface& t : surfaces) {
          if (t.slot == k) continue;
          if (std::none_of(sides.begin(), sides.end(), [&](const OnSide& o) { return may_meet({&t}, &o.region, o.pieces); }))
            continue;
          std::vector<AlgebraicPoint> points;
          try {
            if (curve % 3 == 0) {
              const std::size_t j = curve / 3, n = above.vertices.size();
              points = intersect(t.surface.q, above.vertices[j], above.vertices[(j + 1) % n] - above.vertices[j]);
            } else {
              points = intersect(above.curves[curve].surfaces[0], above.curves[curve].surfaces[1], t.surface.q);
            }
          } catch (const PositiveDimensional&) {
            continue;  // the line lies on the surface: its points there are not isolated
          }
          for (AlgebraicPoint& a : points) {
            const Candidate x = algebraic_candidate(std::move(a));
            auto sign_of = [&](const Quadric& q) { return x.sign(q); };
            if (std::any_of(sides.begin(), sides.end(), [&](const OnSide& o) { return curve_contains(*o.curve, sign_of); }) &&
                on_patch(x, t) && in_cell(x))
              add_vertex(x);
          }
        }
      }
    }
  }

  // V3: three surfaces of three faces meeting in finitely many points, on a patch of each.
  void triple_vertices() {
    const std::size_t n = surfaces.size();
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        const CellSurface &sa = surfaces[a], &sb = surfaces[b];
        if (sa.slot == sb.slot || structural_pair(faces, sa.surface.q, sb.surface.q) || !may_meet({&sa, &sb})) continue;
        for (std::size_t c = b + 1; c < n; ++c) {
          const CellSurface& sc = surfaces[c];
          if (sc.slot == sa.slot || sc.slot == sb.slot) continue;
          if (structural_pair(faces, sa.surface.q, sc.surface.q) || structural_pair(faces, sb.surface.q, sc.surface.q)) continue;
          if (common_apex(faces, sa.surface.q, sb.surface.q, sc.surface.q)) continue;  // only the apex, a V0 point
          if (!may_meet({&sa, &sb, &sc})) continue;
          std::vector<AlgebraicPoint> points;
          try {
            points = intersect(sa.surface.q, sb.surface.q, sc.surface.q);
          } catch (const PositiveDimensional&) {
            ++positive_dimensional;
            continue;
          }
          for (AlgebraicPoint& p : points) {
            const Candidate x = algebraic_candidate(std::move(p));
            if (on_patch(x, sa) && on_patch(x, sb) && on_patch(x, sc) && in_cell(x)) add_vertex(x);
          }
        }
      }
  }
  std::size_t positive_dimensional = 0;

  // The split of the common curve of surfaces a, b into plane sections (papers §6.5), once per pair.
  const std::optional<PencilSplit>& split(std::size_t a, std::size_t b) {
    const auto key = std::minmax(a, b);
    auto it = splits.find(key);
    if (it == splits.end()) it = splits.emplace(key, pencil_split(surfaces[key.first].surface.q, surfaces[key.second].surface.q)).first;
    return it->second;
  }
  std::map<std::pair<std::size_t, std::size_t>, std::optional<PencilSplit>> splits;
  const Quadric& residual(std::size_t a, std::size_t b, const PencilSplit& s) const {
    return surfaces[s.residual == 0 ? std::min(a, b) : std::max(a, b)].surface.q;
  }

  // The critical points in C of c·x on the curves of two surfaces of two faces (a box extreme that is
  // not a vertex is one, papers §6.5); false when a system is positive-dimensional. A pair whose curve
  // splits into rational plane sections is solved section by section (split_extremes). Pairs meeting in
  // lines only (two plane pairs, a shared apex, a shared face edge or plane) are skipped: c·x is linear
  // on a line, so its extremes there are vertices.
  bool critical_extremes(const Vec3q& c) {
    const std::size_t n = surfaces.size();
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        const CellSurface &sa = surfaces[a], &sb = surfaces[b];
        if (sa.slot == sb.slot) continue;
        const bool planes = sa.surface.q.is_affine() || sb.surface.q.is_affine() ||
                            (patches[sa.patches[0]].patch->kind == PatchKind::edge_strip &&
                             patches[sb.patches[0]].patch->kind == PatchKind::edge_strip);
        if (planes || structural_pair(faces, sa.surface.q, sb.surface.q) || common_apex(faces, sa.surface.q, sb.surface.q) ||
            !may_meet({&sa, &sb}) || share_component(sa.surface.q, sb.surface.q))
          continue;
        if (split(a, b)) {  // the sections' systems have degree ≤ 4, the pair's up to 8
          if (!split_extremes(c, a, b)) return false;
          continue;
        }
        try {
          keep_extremes(critical_points(c, sa.surface.q, sb.surface.q));
        } catch (const PositiveDimensional&) {
          return false;
        }
      }
    return true;
  }
  void keep_extremes(std::vector<AlgebraicPoint> points) {
    for (AlgebraicPoint& p : points) {
      const Candidate x = algebraic_candidate(std::move(p));
      if (in_cell(x)) extremes.push_back(x);
    }
  }

  // C4(c) for a pair whose curve splits into the sections {ℓ_k = q_r = 0} (papers §6.5): on a section,
  // det(c, ∇q_a, ∇q_b) = ℓ_other·det(c, ∇ℓ_k, ∇q_r), so the critical points are those of each section and
  // the points where the sections cross. A section in a plane normal to c is level: its value is attained
  // by a vertex or, if a whole closed component lies in C, by its extremes along an axis of the plane.
  bool split_extremes(const Vec3q& c, std::size_t a, std::size_t b) {
    const auto& s = split(a, b);
    if (!s) return false;
    const Quadric& r = residual(a, b, *s);
    for (const Quadric& l : s->planes) {
      if (cross(l.b, c) != Vec3q{}) {
        try {
          keep_extremes(critical_points(c, l, r));
        } catch (const PositiveDimensional&) {
          return false;
        }
        continue;
      }
      bool level = false;
      for (int k = 0; k < 3 && !level; ++k) {
        if (sgn(dot(axis(k), c)) != 0) continue;
        try {
          keep_extremes(critical_points(axis(k), l, r));
          level = true;
        } catch (const PositiveDimensional&) {
        }
      }
      if (!level) return false;
    }
    if (s->planes.size() == 2)
      if (const auto line = plane_intersection(s->planes[0], s->planes[1])) {
        try {
          keep_extremes(intersect(r, line->first, line->second));
        } catch (const PositiveDimensional&) {
          // the line lies on the curve: c is linear on it, its extremes there are vertices
        }
      }
    return true;
  }
};

}  // namespace

struct FocusCellGeometry::Impl : AlgebraicContext {
  using AlgebraicContext::AlgebraicContext;
};

FocusCellGeometry::FocusCellGeometry(const Polyhedron& polyhedron, const Rational& mu)
    : impl_(std::make_unique<Impl>(polyhedron, mu)) {}
FocusCellGeometry::~FocusCellGeometry() = default;

CellGeometry FocusCellGeometry::geometry(const Combo& combo, const std::array<PieceStatus, 16>& pieces) const {
  CellWork work(*impl_, combo, pieces);
  CellGeometry out;
  if (!work.non_empty) return out;
  work.corner_vertices();
  work.line_vertices();
  work.triple_vertices();
  std::array<std::optional<Rational>, 3> lo, hi;  // outward 31-digit bounds of the extremes
  auto widen = [&](int k, const Rational& l, const Rational& h) {
    if (!lo[k] || l < *lo[k]) lo[k] = l;
    if (!hi[k] || h > *hi[k]) hi[k] = h;
  };
  auto enclose = [&](const Candidate& x, int k) {
    if (x.rational) {
      const Rational& v = k == 0 ? x.rational->x : k == 1 ? x.rational->y : x.rational->z;
      widen(k, v, v);
    } else {
      const auto box = x.algebraic->enclosure(31);
      widen(k, box[k].lower, box[k].upper);
    }
  };
  for (int k = 0; k < 3; ++k) {
    const std::size_t before = work.extremes.size();
    out.box_tight[k] = work.critical_extremes(axis(k));
    if (!out.box_tight[k]) {
      // A curve level along the axis: certified outer bounds from the 64-facet outer pieces instead.
      work.extremes.resize(before);
      for (unsigned p = 0; p < 16; ++p) {
        if (!(work.non_empty & (1u << p))) continue;
        std::vector<HalfSpace> rows;
        for (const PieceFace& f : piece_of(combo, p)) {
          const auto& h = impl_->outer.back().volume(f.face, f.side).halfspaces;
          rows.insert(rows.end(), h.begin(), h.end());
        }
        FacetedVolume v;
        v.halfspaces = rows;
        const Vec3q x = solve_piece({&v}).point;
        const Rational at = k == 0 ? x.x : k == 1 ? x.y : x.z;
        widen(k, outer_bound(axis(k), rows, at, work.frame), -outer_bound(-1 * axis(k), rows, -at, work.frame));
      }
    }
    for (const Candidate& x : work.vertices) enclose(x, k);
    for (std::size_t i = before; i < work.extremes.size(); ++i) enclose(work.extremes[i], k);
  }
  for (const Candidate& x : work.vertices) {
    if (x.rational) {
      AlgebraicPointData d;
      const Vec3q& r = *x.rational;
      const Integer L = common_denominator(r);
      d.polynomial = {Integer(0), Integer(1)};
      d.lower = -1;
      d.upper = 1;
      const Rational xs[3] = {r.x, r.y, r.z};
      for (int i = 0; i < 3; ++i) {
        d.numerators[i] = {Rational(xs[i] * L).get_num()};
        d.decimals[i] = to_decimal(xs[i], 30, Rounding::down);
      }
      d.denominator = {L};
      out.vertices.push_back(std::move(d));
    } else {
      out.vertices.push_back(x.algebraic->data());
    }
  }
  for (int k = 0; k < 3; ++k)
    if (lo[k]) {
      out.box_min[k] = to_decimal(*lo[k], 30, Rounding::down);
      out.box_max[k] = to_decimal(*hi[k], 30, Rounding::up);
    }
  return out;
}

}  // namespace regrasp
