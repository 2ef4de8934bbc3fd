// The complete algebraic decision of a convex piece (papers/exact-method.md §2, §6): a generic rational
// direction, the candidate points C0–C4 with §4's exclusions, exact location in every factor, then an
// interior witness or a proof that there is none. Plain GMP here; CGAL stays in algebraic_points.cpp.
#include "quadric/decision/algebraic_decision.h"

#include "core/errors.h"
#include "quadric/certificates/inner_interior_point.h"
#include "quadric/certificates/near_tangent_certificate.h"
#include "quadric/certificates/no_interior_certificate.h"
#include "quadric/decision/algebraic_context.h"
#include "quadric/quadric_predicates.h"
#include "quadric/system_cache.h"
#include "quadric/tangent_line.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>

namespace regrasp {
namespace {

// ---- Generic directions (papers/exact-method.md §2, G1–G3) ---------------------------------------------

const std::vector<Vec3q>& direction_list() {
  static const std::vector<Vec3q> list = [] {
    std::vector<Vec3q> v;
    const long d[][3] = {{1000003, 1009, 17},   {-13, 1000033, 101},  {7, -31, 1000037},     {-997, 991, 1000039},
                         {1000081, -1013, 907}, {211, 1000099, -557}, {-331, 337, -1000117}, {1000121, 1019, -1021}};
    for (const auto& a : d) v.push_back({Rational(a[0]), Rational(a[1]), Rational(a[2])});
    return v;
  }();
  return list;
}

bool generic_for(const Vec3q& c, const std::vector<const PieceBoundary*>& factors, const Rational& mu) {
  const Rational mu2 = mu * mu;
  for (const PieceBoundary* b : factors) {
    const Vec3q& N = b->normal;
    const std::size_t n = b->vertices.size();
    // G2: c not normal to the cone.
    if (mu2 * dot(N, N) * dot(c, c) == (1 + mu2) * dot(c, N) * dot(c, N)) return false;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3q e = b->vertices[(k + 1) % n] - b->vertices[k];
      const Vec3q m = cross(N, e);
      if (sgn(dot(c, e)) == 0) return false;                                            // G1
      if (mu2 * dot(c, m) * dot(c, m) == dot(e, e) * dot(c, N) * dot(c, N)) return false;  // G3
    }
  }
  return true;
}

std::string describe(const std::vector<PieceFace>& piece) {
  std::ostringstream s;
  s << "piece {";
  for (std::size_t i = 0; i < piece.size(); ++i)
    s << (i ? ", " : "") << piece[i].face << (piece[i].side == Side::above ? "+" : "-");
  s << "}";
  return s.str();
}

}  // namespace

// ---- The decider ---------------------------------------------------------------------------------------

struct AlgebraicPieceDecider::Impl : AlgebraicContext {
  mutable tbb::enumerable_thread_specific<SystemCache> caches;  // per thread: points are not thread-safe

  Impl(const Polyhedron& p, const Rational& m) : AlgebraicContext(p, m) {}
  PieceDecision decide(const std::vector<PieceFace>& piece) const;
};

namespace {

// The working state of one decision.
struct PieceWork {
  const AlgebraicContext& context;
  std::vector<PieceFace> factors;             // deduplicated
  std::vector<const PieceBoundary*> bounds;   // per factor
  std::vector<std::size_t> faces;             // distinct faces
  std::vector<HalfSpace> outer_rows;          // the outer faceted piece at 8 facets
  std::vector<Surface> surfaces;              // surviving surfaces, deduplicated
  std::vector<Candidate> in_piece;            // candidates found in S
  std::map<std::pair<std::size_t, std::size_t>, bool> pair_meets;  // may_meet_pair's answers
  SystemCache& cache;                          // this thread's solved systems
  // Pairs of surfaces (indices) whose C4 system refused: tangent along a line or not (papers §4.1).
  std::map<std::pair<std::size_t, std::size_t>, std::optional<TangentLine>> tangent_pairs;
  std::vector<Candidate> stratum_points;      // points of S on such lines, into in_piece with the next direction
  std::string refusal;                        // why the last direction was refused

  PieceWork(const AlgebraicContext& i, SystemCache& c, const std::vector<PieceFace>& piece) : context(i), cache(c) {
    for (const PieceFace& f : piece) {
      if (std::none_of(factors.begin(), factors.end(),
                       [&](const PieceFace& g) { return g.face == f.face && g.side == f.side; }))
        factors.push_back(f);
      if (std::find(faces.begin(), faces.end(), f.face) == faces.end()) faces.push_back(f.face);
    }
    for (const PieceFace& f : factors) {
      bounds.push_back(&context.boundary(f));
      const FacetedVolume& v = context.outer[0].volume(f.face, f.side);
      outer_rows.insert(outer_rows.end(), v.halfspaces.begin(), v.halfspaces.end());
    }
  }

  // Outer S ∩ the regions is non-empty: a false answer proves that true S misses them. The double
  // filter answers most calls (its "likely non-empty" only keeps a system to solve); an exact Farkas
  // combination or the exact LP proves every false.
  bool may_meet(std::initializer_list<const Region*> regions) const {
    std::vector<HalfSpace> rows = outer_rows;
    for (const Region* r : regions) rows.insert(rows.end(), r->begin(), r->end());
    return !disjoint(rows, context.frame);
  }

  // Surfaces a, b (indices) have patches that may meet in S; asked by C3 and C4, so remembered.
  bool may_meet_pair(std::size_t a, std::size_t b) {
    const auto key = std::make_pair(a, b);
    if (const auto it = pair_meets.find(key); it != pair_meets.end()) return it->second;
    bool meets = false;
    for (const Region& ra : surfaces[a].regions)
      for (const Region& rb : surfaces[b].regions) meets = meets || may_meet({&ra, &rb});
    pair_meets.emplace(key, meets);
    return meets;
  }
  bool may_meet_triple(const Surface& a, const Surface& b, const Surface& c) const {
    for (const Region& ra : a.regions)
      for (const Region& rb : b.regions)
        for (const Region& rc : c.regions)
          if (may_meet({&ra, &rb, &rc})) return true;
    return false;
  }

  // Every patch surface of the piece whose patch may meet S, identical surfaces merged. False when the
  // outer faceted piece is empty: then so is S, and no candidate can lie in it.
  bool collect_surfaces() {
    if (!may_meet({})) return false;
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const PieceBoundary& b = *bounds[i];
      std::vector<std::pair<const Patch*, Region>> patches;
      patches.emplace_back(&b.face_patch, patch_region(b.face_patch));
      for (std::size_t k = 0; k < b.strips.size(); ++k) patches.emplace_back(&b.strips[k], strip_region(b, k));
      for (const Patch& p : b.cones) patches.emplace_back(&p, patch_region(p));
      for (auto& [p, r] : patches) {
        if (!may_meet({&r})) continue;
        const Quadric q = normalised(p->surface);
        const std::string k = quadric_key(q);
        auto it = index.find(k);
        if (it == index.end()) {
          index.emplace(k, surfaces.size());
          surfaces.push_back({q, k, b.face, {std::move(r)}});
        } else {
          surfaces[it->second].regions.push_back(std::move(r));
        }
      }
    }
    return true;
  }

  // Adds the candidate to in_piece when no factor places it outside.
  bool consider(const Candidate& x) {
    if (x.rational && std::any_of(in_piece.begin(), in_piece.end(), [&](const Candidate& y) {
          return y.rational && *y.rational == *x.rational;
        }))
      return true;  // known
    for (const PieceBoundary* b : bounds)
      if (locate_in_piece(*b, [&](const Quadric& q) { return x.sign(q); }) == Location::outside) return false;
    in_piece.push_back(x);
    return true;
  }

  // The face edges of a face shared by two faces of the piece: lines that two surfaces may both contain.
  bool structural_pair(const Surface& a, const Surface& b) const { return regrasp::structural_pair(bounds, a.q, b.q); }
  // A vertex of the piece's faces about which both surfaces are homogeneous: their common curve is a
  // union of lines through it (papers/exact-method.md §4, shared apexes).
  std::optional<Vec3q> common_apex(const Surface& a, const Surface& b) const {
    return regrasp::common_apex(bounds, a.q, b.q);
  }
  bool common_apex3(const Surface& a, const Surface& b, const Surface& c) const {
    return regrasp::common_apex(bounds, a.q, b.q, c.q);
  }

  // The region planes of a factor: where the piecewise description of P_j changes along a line.
  static std::vector<const Quadric*> region_planes(const PieceBoundary& b) {
    std::vector<const Quadric*> out = {&b.height};
    for (std::size_t k = 0; k < b.vertices.size(); ++k)
      for (const Quadric* q : {&b.outward[k], &b.from_start[k], &b.to_end[k]}) out.push_back(q);
    return out;
  }

  // C0: the corners of every face.
  void corner_candidates() {
    for (const PieceBoundary* b : bounds)
      for (const Vec3q& v : b->vertices) consider(rational_candidate(v));
  }

  // The factors' boundaries, one per distinct face (both sides of a face share edges and ray lines).
  std::vector<const PieceBoundary*> one_per_face() const {
    std::vector<const PieceBoundary*> out;
    for (std::size_t f : faces)
      for (const PieceBoundary* b : bounds)
        if (b->face == f) {
          out.push_back(b);
          break;
        }
    return out;
  }

  // C1: every face edge meeting the surfaces of the other faces. Where the edge line lies on such a
  // surface, also its crossings with that factor's region planes (papers/exact-method.md §2, case 2).
  void edge_candidates() {
    for (const PieceBoundary* b : one_per_face()) {
      const std::size_t n = b->vertices.size();
      for (std::size_t k = 0; k < n; ++k) {
        const BoundaryCurve& edge = b->curves[3 * k];
        Region edge_region = curve_region(edge);
        if (!may_meet({&edge_region})) continue;
        const Vec3q& p = b->vertices[k];
        const Vec3q e = b->vertices[(k + 1) % n] - p;
        for (const PieceBoundary* g : bounds) {
          if (g->face == b->face) continue;
          bool on_surface = false;
          for (const Surface& s : surfaces)
            if (s.face == g->face) on_surface = !line_meets(s.q, p, e, edge) || on_surface;
          if (on_surface)
            for (const Quadric* l : region_planes(*g)) line_meets(*l, p, e, edge);
        }
      }
    }
  }

  // C2: every generator ray meeting the surfaces of the other faces whose patches it may meet; region
  // planes as for C1 where the ray's line lies on such a surface.
  void ray_candidates() {
    for (const PieceBoundary* b : one_per_face())
      for (std::size_t curve = 0; curve < b->curves.size(); ++curve) {
        if (curve % 3 == 0) continue;  // face edges
        std::vector<Region> rays;
        for (const PieceBoundary* f : bounds)
          if (f->face == b->face) {
            Region r = curve_region(f->curves[curve]);
            if (may_meet({&r})) rays.push_back(std::move(r));
          }
        if (rays.empty()) continue;
        for (const PieceBoundary* g : bounds) {
          if (g->face == b->face) continue;
          bool on_surface = false;
          for (const Surface& s : surfaces) {
            if (s.face != g->face) continue;
            bool meets = false;
            for (const Region& r : rays)
              for (const Region& rs : s.regions) meets = meets || may_meet({&r, &rs});
            if (meets) on_surface = !ray_meets(s.q, b->face, curve) || on_surface;
          }
          if (on_surface)
            for (const Quadric* l : region_planes(*g)) ray_meets(*l, b->face, curve);
        }
      }
  }

  // C3: three surfaces of three faces whose patches may meet in S.
  void triple_candidates() {
    for (std::size_t a = 0; a < surfaces.size(); ++a)
      for (std::size_t b = a + 1; b < surfaces.size(); ++b) {
        if (surfaces[a].face == surfaces[b].face || structural_pair(surfaces[a], surfaces[b])) continue;
        if (!may_meet_pair(a, b)) continue;
        for (std::size_t c = b + 1; c < surfaces.size(); ++c) {
          const Surface &sa = surfaces[a], &sb = surfaces[b], &sc = surfaces[c];
          if (sc.face == sa.face || sc.face == sb.face) continue;
          if (structural_pair(sa, sc) || structural_pair(sb, sc)) continue;  // their points are C1 points
          if (common_apex3(sa, sb, sc)) continue;  // only the apex, a corner (C0), or common lines (§4)
          if (!may_meet_triple(sa, sb, sc)) continue;
          try {
            for (AlgebraicPoint& x : cache.points("T" + sa.key + ";" + sb.key + ";" + sc.key,
                                                  [&] { return intersect(sa.q, sb.q, sc.q); }))
              consider(algebraic_candidate(std::move(x)));
          } catch (const PositiveDimensional&) {
            // three surfaces through a common curve: its points are critical points of pairs (C4)
          }
        }
      }
  }

  // The line p + t e (t ∈ [0,1] on the edge) meeting q; false when the line lies on q (§2 case 2).
  bool line_meets(const Quadric& q, const Vec3q& p, const Vec3q& e, const BoundaryCurve& edge) {
    auto on_edge = [&](const Candidate& x) {
      for (const Quadric& l : edge.bounds)
        if (x.sign(l) < 0) return false;
      return true;
    };
    if (q.is_affine()) {
      const auto c = restrict_to_line(q, p, e);  // c0 + c1 t
      if (sgn(c[1]) == 0) return sgn(c[0]) != 0;
      const Candidate x = rational_candidate(p + (-c[0] / c[1]) * e);
      if (on_edge(x)) consider(x);
      return true;
    }
    try {
      for (AlgebraicPoint& a : intersect(q, p, e)) {
        const Candidate x = algebraic_candidate(std::move(a));
        if (on_edge(x)) consider(x);
      }
    } catch (const PositiveDimensional&) {
      return false;
    }
    return true;
  }

  // The generator-ray line `curve` (3k + 1 or 3k + 2) of `face` meeting q, kept when it lies on that ray
  // of a factor of this face; false when the ray's line lies on q.
  bool ray_meets(const Quadric& q, std::size_t face, std::size_t curve) {
    const PieceBoundary* any = nullptr;
    for (const PieceBoundary* b : bounds)
      if (b->face == face) any = b;
    const BoundaryCurve& ray = any->curves[curve];
    // The ray's line and its mirror in the axis: v + t(mu m ± |e| N), m = N × e for the edge it bounds.
    auto solve = [&] {
      const std::size_t n = any->vertices.size();
      const Vec3q e = any->vertices[(ray.strip + 1) % n] - any->vertices[ray.strip];
      auto points = intersect_line_pair(q, any->vertices[ray.index], context.mu * cross(any->normal, e), any->normal,
                                        dot(e, e));
      return points ? *points : intersect(ray.surfaces[0], ray.surfaces[1], q);
    };
    try {
      const std::string key = "R" + std::to_string(face) + "," + std::to_string(curve) + ";" + quadric_key(q);
      for (AlgebraicPoint& a : cache.points(key, solve)) {
        const Candidate x = algebraic_candidate(std::move(a));
        auto sign_of = [&](const Quadric& l) { return x.sign(l); };
        if (std::any_of(bounds.begin(), bounds.end(),
                        [&](const PieceBoundary* b) { return b->face == face && curve_contains(b->curves[curve], sign_of); }))
          consider(x);
      }
    } catch (const PositiveDimensional&) {
      return false;
    }
    return true;
  }

  // C4 for direction c; false when a system is positive-dimensional (c must change, (G4)).
  bool critical_candidates(const Vec3q& c) {
    for (std::size_t a = 0; a < surfaces.size(); ++a)
      for (std::size_t b = a + 1; b < surfaces.size(); ++b) {
        const Surface &sa = surfaces[a], &sb = surfaces[b];
        if (sa.face == sb.face || structural_pair(sa, sb) || !may_meet_pair(a, b)) continue;
        if (share_component(sa.q, sb.q)) continue;  // §4: a common plane adds no critical point
        if (const auto v = common_apex(sa, sb)) {
          // lines through v: no critical point of c unless c is orthogonal to one (G5)
          const auto [u, w] = orthogonal_basis(c);
          if (!no_common_zero(sa.q, sb.q, *v, u, w)) return refuse(sa, sb, "a common line through their apex is level");
          continue;
        }
        const auto known = tangent_pairs.find({a, b});
        const TangentLine* line = known != tangent_pairs.end() && known->second ? &*known->second : nullptr;
        if (!line) {
          try {
            const std::string key = "C" + to_string(c.x) + "," + to_string(c.y) + "," + to_string(c.z) + ";" +
                                    sa.key + ";" + sb.key;
            for (AlgebraicPoint& x : cache.points(key, [&] { return critical_points(c, sa.q, sb.q); }))
              consider(algebraic_candidate(std::move(x)));
            continue;
          } catch (const PositiveDimensional&) {
            line = tangent_pair(a, b);
            if (!line) return refuse(sa, sb, "their critical system is positive-dimensional");
          }
        }
        if (!residual_candidates(c, *line, line->residual == 0 ? sa.q : sb.q))
          return refuse(sa, sb, "they are tangent along a line and c is critical on a whole curve of the rest");
      }
    in_piece.insert(in_piece.end(), stratum_points.begin(), stratum_points.end());
    stratum_points.clear();
    return true;
  }

  bool refuse(const Surface& a, const Surface& b, const std::string& why) {
    refusal = "surfaces of faces " + std::to_string(a.face) + " and " + std::to_string(b.face) + ": " + why;
    return false;
  }

  // Surfaces a, b tangent along a line L (papers/exact-method.md §4.1): found once per pair; then the
  // direction-free candidates, L's stratum and the points of T ∩ Π on the residual surface, are kept in
  // stratum_points (a refused direction does not lose them).
  const TangentLine* tangent_pair(std::size_t a, std::size_t b) {
    auto [it, fresh] = tangent_pairs.try_emplace({a, b});
    if (!fresh) return it->second ? &*it->second : nullptr;
    std::vector<Vec3q> apexes;
    for (const PieceBoundary* f : bounds)
      if (f->face == surfaces[a].face || f->face == surfaces[b].face)
        apexes.insert(apexes.end(), f->vertices.begin(), f->vertices.end());
    it->second = tangent_line(surfaces[a].q, surfaces[b].q, apexes);
    if (!it->second) return nullptr;
    const TangentLine& t = *it->second;
    std::vector<Candidate> found;
    found.swap(in_piece);  // consider() collects the stratum's points apart from the direction's
    line_stratum(t.point, t.direction);
    if (t.residual_plane)
      if (const auto m = plane_intersection(t.tangent_plane, *t.residual_plane)) {
        const BoundaryCurve whole{CurveKind::face_edge, 0, 0, {}, {}};
        if (!line_meets(surfaces[t.residual == 0 ? a : b].q, m->first, m->second, whole))
          line_stratum(m->first, m->second);  // that line lies on both surfaces: a stratum too
      }
    stratum_points.insert(stratum_points.end(), in_piece.begin(), in_piece.end());
    in_piece.swap(found);
    return &t;
  }

  // The points where S ∩ (p + t d) may end, for a line on two surfaces: its crossings with every region
  // plane of every factor and every surviving surface (a plane or surface holding the line gives none).
  void line_stratum(const Vec3q& p, const Vec3q& d) {
    const BoundaryCurve whole{CurveKind::face_edge, 0, 0, {}, {}};  // no bounds: the whole line
    for (const PieceBoundary* g : bounds)
      for (const Quadric* l : region_planes(*g)) line_meets(*l, p, d, whole);
    for (const Surface& s : surfaces) line_meets(s.q, p, d, whole);
  }

  // The rest of the curve of a tangent pair, {ℓ_Π = 0} ∩ {q_r = 0}: its critical points for c (on it
  // det(c, ∇q_o, ∇q_r) = ℓ_T det(c, ∇ℓ_Π, ∇q_r)). False when c is critical on a whole curve of it.
  bool residual_candidates(const Vec3q& c, const TangentLine& t, const Quadric& q_r) {
    if (!t.residual_plane) return true;
    try {
      for (AlgebraicPoint& x : critical_points(c, *t.residual_plane, q_r)) consider(algebraic_candidate(std::move(x)));
    } catch (const PositiveDimensional&) {
      return false;
    }
    return true;
  }

  // The tangent planes of the tangent pairs found, for tangent_plane_certificate.
  std::vector<TangentPlane> tangent_planes() const {
    std::vector<TangentPlane> out;
    for (const auto& [pair, line] : tangent_pairs)
      if (line) out.push_back({surfaces[pair.first].face, surfaces[pair.second].face, line->tangent_plane.b});
    return out;
  }

  // A rational point strictly inside every factor near the centroid of the points found in S; when the
  // centroid is in S but on the boundary of some factors (the points found lie on one flat side of S),
  // it is pushed inwards along −Σ ∇Q of the patches holding it (papers/exact-method.md §6.4).
  std::optional<Vec3q> interior_witness() const {
    if (in_piece.size() < 2) return std::nullopt;
    Vec3q centre;
    for (int digits : {20, 60}) {
      Vec3q sum{};
      for (const Candidate& x : in_piece) sum = sum + x.approximation(digits);
      centre = Rational(1, static_cast<long>(in_piece.size())) * sum;
      if (strictly_inside(centre)) return centre;
    }
    return pushed_inwards(centre);
  }

  bool strictly_inside(const Vec3q& x) const {
    return std::all_of(bounds.begin(), bounds.end(), [&](const PieceBoundary* b) {
      return locate_in_piece(*b, [&](const Quadric& q) { return sign_at(q, x); }) == Location::inside;
    });
  }

  // x ∈ S on the boundary of some factors: x + t d, d = −Σ ∇Q/|∇Q|∞ over the patches holding x (Q ≤ 0
  // inside every patch), for t = r 2^-k, r the spread of the points found. The exact test decides.
  std::optional<Vec3q> pushed_inwards(const Vec3q& x) const {
    auto sign_of = [&](const Quadric& q) { return sign_at(q, x); };
    Vec3q d{};
    for (const PieceBoundary* b : bounds) {
      const Location where = locate_in_piece(*b, sign_of);
      if (where == Location::outside) return std::nullopt;
      if (where == Location::inside) continue;
      auto add = [&](const Patch& p) {
        if (!patch_contains(p, sign_of)) return;
        const Vec3q g = p.surface.gradient(x);
        const Rational n = max_norm(g);
        if (sgn(n) != 0) d = d - (1 / n) * g;
      };
      add(b->face_patch);
      for (const Patch& p : b->strips) add(p);
      for (const Patch& p : b->cones) add(p);
    }
    const Rational n = max_norm(d);
    Rational r = 0;
    for (const Candidate& y : in_piece) r = std::max(r, max_norm(y.approximation(20) - x));
    if (sgn(n) == 0 || sgn(r) == 0) return std::nullopt;
    Vec3q step = (r / n) * d;
    for (int k = 0; k < 64; ++k) {
      step = Rational(1, 2) * step;
      if (strictly_inside(x + step)) return x + step;
    }
    return std::nullopt;
  }

  static Rational max_norm(const Vec3q& v) {
    return std::max({abs(v.x), abs(v.y), abs(v.z)});
  }

  // Every point of S found for direction c has the same c·x: min = max of c over S, so S is planar.
  bool level_along(const Vec3q& c) const {
    for (const Candidate& x : in_piece)
      if (x.compare_along(c, in_piece.front()) != 0) return false;
    return true;
  }

  // Two factors smooth at x ∈ S with opposite outward normals ∇Q_i, ∇Q_j (cross product zero, dot < 0).
  std::optional<std::array<std::size_t, 2>> tangency_at(const Candidate& x) const {
    std::vector<std::pair<std::size_t, const Quadric*>> smooth;  // factor, surface of its one patch at x
    auto sign_of = [&](const Quadric& q) { return x.sign(q); };
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const PieceBoundary& b = *bounds[i];
      if (locate_in_piece(b, sign_of) != Location::boundary) continue;
      // smooth: not on a face edge; then the one patch holding x gives the normal
      bool on_edge = false;
      for (std::size_t k = 0; k < b.vertices.size(); ++k)
        if (curve_contains(b.curves[3 * k], sign_of)) on_edge = true;
      if (on_edge) continue;
      const Quadric* surface = nullptr;
      if (patch_contains(b.face_patch, sign_of)) surface = &b.face_patch.surface;
      for (const Patch& p : b.strips)
        if (!surface && patch_contains(p, sign_of)) surface = &p.surface;
      for (const Patch& p : b.cones)
        if (!surface && patch_contains(p, sign_of)) surface = &p.surface;
      if (surface) smooth.emplace_back(i, surface);
    }
    for (std::size_t a = 0; a < smooth.size(); ++a)
      for (std::size_t b = a + 1; b < smooth.size(); ++b)
        if (opposite_normals(*smooth[a].second, *smooth[b].second, sign_of)) return {{smooth[a].first, smooth[b].first}};
    return std::nullopt;
  }

  // Indices into the deduplicated factors → indices into the caller's piece.
  std::array<std::size_t, 2> piece_indices(const std::array<std::size_t, 2>& t, const std::vector<PieceFace>& piece) const {
    std::array<std::size_t, 2> idx{};
    for (int k = 0; k < 2; ++k)
      for (std::size_t i = 0; i < piece.size(); ++i)
        if (piece[i].face == factors[t[k]].face && piece[i].side == factors[t[k]].side) {
          idx[k] = i;
          break;
        }
    return idx;
  }

};

}  // namespace

PieceDecision AlgebraicPieceDecider::Impl::decide(const std::vector<PieceFace>& piece) const {
  PieceWork work(*this, caches.local(), piece);
  PieceDecision out;
  out.path = PiecePath::algebraic;
  auto set_witness = [&](const Candidate& x) {
    out.point.reset();
    out.algebraic_point.reset();
    if (x.rational)
      out.point = x.rational;
    else if (auto r = x.algebraic->rational())
      out.point = r;
    else
      out.algebraic_point = x.algebraic->data();
  };
  // A rational certificate of no interior (sigma = 0), looked for once S is known to be non-empty.
  std::optional<std::optional<DualCertificate>> flat;
  auto flat_certificate = [&]() -> const std::optional<DualCertificate>& {
    if (!flat) flat = no_interior_certificate(polyhedron, mu, outer, piece);
    return *flat;
  };
  // After each stage: an interior witness, or a point of S with a certificate of no interior, settles S.
  auto settled = [&] {
    if (work.in_piece.empty()) return false;
    if (auto x = work.interior_witness()) {
      out.status = PieceStatus::interior;
      out.point = x;
      return true;
    }
    if (const auto& c = flat_certificate()) {
      out.status = PieceStatus::touching;
      out.certificate = c;
      set_witness(preferred_witness(work.in_piece));
      return true;
    }
    return false;
  };
  if (!work.collect_surfaces()) {
    out.status = PieceStatus::empty;
    out.certificate = outer_certificate(polyhedron, mu, outer, DualCheck::proves_empty, piece);
    return out;
  }
  work.corner_candidates();
  work.edge_candidates();
  if (settled()) return out;
  work.ray_candidates();
  if (settled()) return out;
  work.triple_candidates();
  if (settled()) return out;

  std::vector<Vec3q> used;  // directions whose critical points are in work.in_piece
  for (const Vec3q& c : direction_list()) {
    if (!generic_for(c, work.bounds, mu)) continue;
    const std::size_t before = work.in_piece.size();
    if (!work.critical_candidates(c)) {
      work.in_piece.resize(before);
      continue;
    }
    used.push_back(c);
    if (work.in_piece.empty()) break;  // the theorem: S is empty
    if (settled()) return out;
    if (used.size() == 1 && work.level_along(c)) break;  // min = max of c over S: S planar
    if (used.size() == 3) break;
  }
  if (used.empty())
    throw DecisionFailure("AlgebraicPieceDecider: no generic direction for " + describe(piece) +
                          (work.refusal.empty() ? "" : " (" + work.refusal + ")"));

  if (work.in_piece.empty()) {
    out.status = PieceStatus::empty;
    out.certificate = outer_certificate(polyhedron, mu, outer, DualCheck::proves_empty, piece);
    if (!out.certificate) out.certificate = near_tangent_certificate(polyhedron, mu, piece);  // a gap below faceting
    return out;
  }
  // Non-empty, no interior witness, no rational certificate: a tangency, or the level test.
  out.status = PieceStatus::touching;
  if (auto c = tangent_plane_certificate(polyhedron, mu, work.tangent_planes(), piece)) {
    out.certificate = c;
    set_witness(preferred_witness(work.in_piece));
    return out;
  }
  for (const Candidate& x : work.in_piece)
    if (auto t = work.tangency_at(x)) {
      set_witness(x);
      out.tangency = work.piece_indices(*t, piece);
      return out;
    }
  // Every point of S found for the first direction has the same c·x: min = max of c over S.
  if (work.level_along(used.front())) {
    set_witness(preferred_witness(work.in_piece));
    return out;
  }
  // Last resort, complete when int S ≠ ∅: the inner faceted ladder (papers/exact-method.md §6.4).
  if (const auto x = inner_interior_point(polyhedron, mu, piece)) {
    out.status = PieceStatus::interior;
    out.point = x->point;
    return out;
  }
  throw DecisionFailure("AlgebraicPieceDecider: " + describe(piece) +
                        " is non-empty, but neither an interior point (inner faceted pieces up to " +
                        std::to_string(kInnerLadderCap) + " ring facets) nor a proof of no interior was found");
}

AlgebraicPieceDecider::AlgebraicPieceDecider(const Polyhedron& polyhedron, const Rational& mu)
    : impl_(std::make_unique<Impl>(polyhedron, mu)) {}
AlgebraicPieceDecider::~AlgebraicPieceDecider() = default;

PieceDecision AlgebraicPieceDecider::decide(const std::vector<PieceFace>& piece) const { return impl_->decide(piece); }

}  // namespace regrasp
