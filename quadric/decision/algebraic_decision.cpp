// The complete algebraic decision of a convex piece (papers/exact-method.md §2, §6): a generic rational
// direction, the candidate points C0–C4 with §4's exclusions, exact location in every factor, then an
// interior witness or a proof that there is none. Plain GMP here; CGAL stays in algebraic_points.cpp.
#include "quadric/decision/algebraic_decision.h"

#include "quadric/algebraic_points.h"
#include "quadric/boundary_patches.h"
#include "quadric/certificate_search.h"
#include "quadric/faceted/double_piece_lp.h"
#include "quadric/faceted/faceted_pyramid.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/halfspace_filter.h"
#include "quadric/certificates/inner_interior_point.h"
#include "quadric/faceted/lp_frame.h"
#include "quadric/pencil_split.h"
#include "quadric/tangent_line.h"
#include "quadric/certificates/near_tangent_certificate.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace regrasp {
namespace {

constexpr std::size_t kSides = 2;
std::size_t side_index(Side s) { return s == Side::above ? 0 : 1; }

// ---- Candidates and their location ---------------------------------------------------------------------

// A candidate point: rational (corners, a rational line meeting a plane) or algebraic.
struct Candidate {
  std::optional<Vec3q> rational;
  std::optional<AlgebraicPoint> algebraic;

  int sign(const Quadric& q) const { return rational ? sign_at(q, *rational) : algebraic->sign(q); }
  // Exact sign of c·this − c·other.
  int compare_along(const Vec3q& c, const Candidate& other) const {
    if (rational && other.rational) return sgn(dot(c, *rational) - dot(c, *other.rational));
    if (rational) return -other.algebraic->sign(affine(c, *rational));
    if (other.rational) return algebraic->sign(affine(c, *other.rational));
    return algebraic->compare_along(c, *other.algebraic);
  }
  // The coordinates to `digits` decimals (midpoints of enclosures).
  Vec3q approximation(int digits) const {
    if (rational) return *rational;
    const auto box = algebraic->enclosure(digits);
    return {(box[0].lower + box[0].upper) / 2, (box[1].lower + box[1].upper) / 2, (box[2].lower + box[2].upper) / 2};
  }
};

Candidate rational_candidate(const Vec3q& x) { return {x, std::nullopt}; }
// Degree-1 points are rational; others are tested for rationality only when chosen as a witness.
Candidate algebraic_candidate(AlgebraicPoint p) {
  if (p.degree() == 1)
    if (auto x = p.rational()) return {*x, std::nullopt};
  return {std::nullopt, std::move(p)};
}

// ---- Halfspaces for the pruning LPs --------------------------------------------------------------------

// ℓ ≥ 0 for an affine quadric ℓ(x) = b·x + c, b ≠ 0, as a primitive-normal half-space.
std::optional<HalfSpace> halfspace(const Quadric& l) {
  if (sgn(l.b.x) == 0 && sgn(l.b.y) == 0 && sgn(l.b.z) == 0) return std::nullopt;
  const Vec3q p = primitive_vector(l.b);
  const Rational lambda = dot(l.b, p) / dot(p, p);  // b = λ p, λ > 0
  return HalfSpace{p, -l.c / lambda};
}

// A convex region containing a patch or curve: its affine bounds, and its affine surfaces as equalities.
using Region = std::vector<HalfSpace>;

void add_bound(Region& r, const Quadric& l) {
  if (auto h = halfspace(l)) r.push_back(*h);
}
void add_equality(Region& r, const Quadric& l) {
  add_bound(r, l);
  add_bound(r, Rational(-1) * l);
}

Region patch_region(const Patch& patch) {
  Region r;
  for (const Quadric& l : patch.bounds) add_bound(r, l);
  if (patch.surface.is_affine()) add_equality(r, patch.surface);
  return r;
}

// Rationals lo ≤ √q ≤ hi, hi − lo ≤ 2^-40 / den(q), for rational q ≥ 0.
std::pair<Rational, Rational> sqrt_bracket(const Rational& q) {
  Integer n = q.get_num() * q.get_den(), r;
  mpz_mul_2exp(n.get_mpz_t(), n.get_mpz_t(), 80);
  mpz_sqrt(r.get_mpz_t(), n.get_mpz_t());
  Integer scale = q.get_den();
  mpz_mul_2exp(scale.get_mpz_t(), scale.get_mpz_t(), 40);
  return {Rational(r) / Rational(scale), Rational(r + 1) / Rational(scale)};
}

// Strip k lies on the irrational plane (x − v)·m = mu|e| h' (h' = s(x − v)·N ≥ 0 on it): between the
// rational planes with |e| replaced by bounds lo ≤ |e| ≤ hi. Makes the pruning LPs selective.
Region strip_region(const PieceBoundary& b, std::size_t k) {
  Region r = patch_region(b.strips[k]);
  const std::size_t n = b.vertices.size();
  const Vec3q& v = b.vertices[k];
  const Vec3q e = b.vertices[(k + 1) % n] - v;
  const Vec3q m = cross(b.normal, e);
  const Rational s(static_cast<int>(b.side));
  const auto [lo, hi] = sqrt_bracket(dot(e, e));
  add_bound(r, affine(m - b.mu * lo * s * b.normal, v));
  add_bound(r, affine(b.mu * hi * s * b.normal - m, v));
  return r;
}

Region curve_region(const BoundaryCurve& curve) {
  Region r;
  for (const Quadric& l : curve.bounds) add_bound(r, l);
  for (const Quadric& s : curve.surfaces)
    if (s.is_affine()) add_equality(r, s);
  return r;
}

// ---- Surfaces of a piece, deduplicated -----------------------------------------------------------------

// Q scaled so that its first non-zero coefficient is 1: equal for Q and every non-zero multiple.
Quadric normalised(const Quadric& q) {
  std::vector<const Rational*> c;
  for (const auto& row : q.A)
    for (const Rational& a : row) c.push_back(&a);
  for (const Rational* b : {&q.b.x, &q.b.y, &q.b.z, &q.c}) c.push_back(b);
  for (const Rational* a : c)
    if (sgn(*a) != 0) return Rational(1) / *a * q;
  return q;
}

// The exact coefficients as text: equal for equal quadrics (normalised ones: for equal surfaces).
std::string quadric_key(const Quadric& q) {
  std::ostringstream s;
  for (const auto& row : q.A)
    for (const Rational& a : row) s << a << ',';
  s << q.b.x << ',' << q.b.y << ',' << q.b.z << ',' << q.c;
  return s.str();
}

// The algebraic systems one thread has solved (papers/exact-method.md §6.8): the 16 pieces of a cell and
// the 32 of a link are made of the same faces' surfaces, so most systems recur from piece to piece.
// Entries are detached copies and every hit hands out detached copies again, so a point behaves exactly
// as a freshly solved one: no decision, witness or digit depends on what the cache held, nor on threads.
class SystemCache {
 public:
  // The points of the system named `key` (the ordered equations: solving is order-sensitive in its
  // representation), from `solve` on a miss; PositiveDimensional is remembered and rethrown.
  template <class Solve>
  std::vector<AlgebraicPoint> points(const std::string& key, Solve solve) {
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      Entry e;
      try {
        for (const AlgebraicPoint& x : solve()) e.points.push_back(x.detached());
      } catch (const PositiveDimensional&) {
        e.positive_dimensional = true;
      }
      for (const AlgebraicPoint& x : e.points) bytes_ += x.bytes();
      if (bytes_ > kBytes) {  // crude bound: start afresh (affects speed only)
        entries_.clear();
        bytes_ = 0;
      }
      it = entries_.emplace(key, std::move(e)).first;
    }
    if (it->second.positive_dimensional) throw PositiveDimensional("the system " + key + " is not finite");
    std::vector<AlgebraicPoint> out;
    for (const AlgebraicPoint& x : it->second.points) out.push_back(x.detached());
    return out;
  }

 private:
  static constexpr std::size_t kBytes = std::size_t{96} << 20;
  struct Entry {
    std::vector<AlgebraicPoint> points;
    bool positive_dimensional = false;
  };
  std::unordered_map<std::string, Entry> entries_;
  std::size_t bytes_ = 0;
};

struct Surface {
  Quadric q;
  std::string key;               // quadric_key(q), names the systems formed with it
  std::size_t face;              // surfaces of one face are never combined with each other
  std::vector<Region> regions;   // one per patch carried (both sides of a face listed twice)
};

bool contains_line(const Quadric& q, const Vec3q& p, const Vec3q& d) {
  const auto c = restrict_to_line(q, p, d);
  return sgn(c[0]) == 0 && sgn(c[1]) == 0 && sgn(c[2]) == 0;
}

// Q invariant under translation along e: A e = 0 and b·e = 0.
bool cylinder_along(const Quadric& q, const Vec3q& e) {
  for (int i = 0; i < 3; ++i)
    if (sgn(q.A[i][0] * e.x + q.A[i][1] * e.y + q.A[i][2] * e.z) != 0) return false;
  return sgn(dot(q.b, e)) == 0;
}

// Two vectors spanning the plane orthogonal to d ≠ 0.
std::array<Vec3q, 2> orthogonal_basis(const Vec3q& d) {
  const Vec3q x{Rational(1), Rational(0), Rational(0)}, y{Rational(0), Rational(1), Rational(0)};
  const Vec3q u = cross(d, x) == Vec3q{} ? cross(d, y) : cross(d, x);
  return {u, cross(d, u)};
}

// Q1, Q2 restricted to the plane p + s u + t w, when both vanish at p and are there binary forms of
// degree ≤ 2 without constant term (homogeneous, or linear): true iff they have no common zero but
// (0, 0) over C, i.e. no common linear factor (their resultant is non-zero).
bool no_common_zero(const Quadric& q1, const Quadric& q2, const Vec3q& p, const Vec3q& u, const Vec3q& w) {
  struct Form {
    Rational a, b, c, d, f;  // a s² + b st + c t² + d s + f t
  };
  auto form = [&](const Quadric& q) {
    auto quad = [&](const Vec3q& x, const Vec3q& y) {
      Rational v = 0;
      const Rational xs[3] = {x.x, x.y, x.z}, ys[3] = {y.x, y.y, y.z};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) v += xs[i] * q.A[i][j] * ys[j];
      return v;
    };
    const Vec3q g = q.gradient(p);
    return Form{quad(u, u), 2 * quad(u, w), quad(w, w), dot(g, u), dot(g, w)};
  };
  const Form f1 = form(q1), f2 = form(q2);
  auto linear = [](const Form& f) { return sgn(f.a) == 0 && sgn(f.b) == 0 && sgn(f.c) == 0; };
  auto quadratic = [](const Form& f) { return sgn(f.d) == 0 && sgn(f.f) == 0; };
  auto linear_quadratic = [](const Form& l, const Form& q) {
    // the quadratic form at the zero direction (s, t) = (f, −d) of the linear one
    return sgn(q.a * l.f * l.f - q.b * l.f * l.d + q.c * l.d * l.d) != 0;
  };
  if (linear(f1) && linear(f2)) return sgn(f1.d * f2.f - f1.f * f2.d) != 0;
  if (linear(f1) && quadratic(f2)) return linear_quadratic(f1, f2);
  if (linear(f2) && quadratic(f1)) return linear_quadratic(f2, f1);
  if (quadratic(f1) && quadratic(f2)) {
    const Rational r = (f1.a * f2.c - f2.a * f1.c) * (f1.a * f2.c - f2.a * f1.c) -
                       (f1.a * f2.b - f2.a * f1.b) * (f1.b * f2.c - f2.b * f1.c);
    return sgn(r) != 0;
  }
  return false;
}

// For two cylinders along the line L = p + t e, both containing L: {Q1 = Q2 = 0} = L exactly iff their
// cross-sections have no common zero but L's point.
bool meet_exactly_in_line(const Quadric& q1, const Quadric& q2, const Vec3q& p, const Vec3q& e) {
  const auto [u, w] = orthogonal_basis(e);
  return no_common_zero(q1, q2, p, u, w);
}

// Q is a cone (or plane, or plane pair) with vertex v: Q(v + y) is homogeneous in y.
bool homogeneous_about(const Quadric& q, const Vec3q& v) {
  if (sgn(q(v)) != 0) return false;
  return q.is_affine() || q.gradient(v) == Vec3q{};
}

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

struct AlgebraicPieceDecider::Impl {
  Polyhedron polyhedron;
  Rational mu;
  std::vector<std::array<PieceBoundary, kSides>> boundaries;  // per face, [above, below]
  std::vector<FacetedUnionVolumes> outer;                     // 8, 16, 32, 64 facets
  LpFrame frame;                                              // for the pruning LPs' double filter
  mutable tbb::enumerable_thread_specific<SystemCache> caches;  // per thread: points are not thread-safe

  Impl(const Polyhedron& p, const Rational& m) : polyhedron(p), mu(m), frame(lp_frame(p)) {
    for (std::size_t f = 0; f < p.faces.size(); ++f)
      boundaries.push_back({piece_boundary(p, f, m, Side::above), piece_boundary(p, f, m, Side::below)});
    for (std::size_t facets : {8, 16, 32, 64}) outer.emplace_back(p, m, facets, PyramidKind::outer);
  }

  const PieceBoundary& boundary(const PieceFace& f) const { return boundaries[f.face][side_index(f.side)]; }

  PieceDecision decide(const std::vector<PieceFace>& piece) const;
};

namespace {

// The working state of one decision.
struct PieceWork {
  const AlgebraicPieceDecider::Impl& impl;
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

  PieceWork(const AlgebraicPieceDecider::Impl& i, const std::vector<PieceFace>& piece)
      : impl(i), cache(i.caches.local()) {
    for (const PieceFace& f : piece) {
      if (std::none_of(factors.begin(), factors.end(),
                       [&](const PieceFace& g) { return g.face == f.face && g.side == f.side; }))
        factors.push_back(f);
      if (std::find(faces.begin(), faces.end(), f.face) == faces.end()) faces.push_back(f.face);
    }
    for (const PieceFace& f : factors) {
      bounds.push_back(&impl.boundary(f));
      const FacetedVolume& v = impl.outer[0].volume(f.face, f.side);
      outer_rows.insert(outer_rows.end(), v.halfspaces.begin(), v.halfspaces.end());
    }
  }

  // Outer S ∩ the regions is non-empty: a false answer proves that true S misses them. The double
  // filter answers most calls (its "likely non-empty" only keeps a system to solve); an exact Farkas
  // combination or the exact LP proves every false.
  bool may_meet(std::initializer_list<const Region*> regions) const {
    FacetedVolume v;
    v.halfspaces = outer_rows;
    for (const Region* r : regions) v.halfspaces.insert(v.halfspaces.end(), r->begin(), r->end());
    switch (filter_halfspaces(impl.frame, v.halfspaces)) {
      case HalfSpaceFilter::nonempty_likely: return true;
      case HalfSpaceFilter::empty: return false;
      case HalfSpaceFilter::unknown: break;
    }
    return solve_piece({&v}).status != PieceStatus::empty;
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
  bool structural_pair(const Surface& a, const Surface& b) const {
    for (const PieceBoundary* f : bounds) {
      const std::size_t n = f->vertices.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3q& p = f->vertices[k];
        const Vec3q e = f->vertices[(k + 1) % n] - p;
        if (contains_line(a.q, p, e) && contains_line(b.q, p, e) && cylinder_along(a.q, e) && cylinder_along(b.q, e) &&
            meet_exactly_in_line(a.q, b.q, p, e))
          return true;
      }
    }
    return false;
  }

  // A vertex of the piece's faces about which both surfaces are homogeneous: their common curve is a
  // union of lines through it (papers/exact-method.md §4, shared apexes).
  std::optional<Vec3q> common_apex(const Surface& a, const Surface& b) const {
    for (const PieceBoundary* f : bounds)
      for (const Vec3q& v : f->vertices)
        if (homogeneous_about(a.q, v) && homogeneous_about(b.q, v)) return v;
    return std::nullopt;
  }

  bool common_apex3(const Surface& a, const Surface& b, const Surface& c) const {
    for (const PieceBoundary* f : bounds)
      for (const Vec3q& v : f->vertices)
        if (homogeneous_about(a.q, v) && homogeneous_about(b.q, v) && homogeneous_about(c.q, v)) return true;
    return false;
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
      auto points = intersect_line_pair(q, any->vertices[ray.index], impl.mu * cross(any->normal, e), any->normal,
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

  // SPEC §3's certificate from the tangent plane T of a tangent pair: w = ±∇ℓ_T on a factor of one
  // face, ∓∇ℓ_T on a factor of the other, zero elsewhere. Valid (checked) when T separates the two.
  std::optional<DualCertificate> tangent_plane_certificate(const std::vector<PieceFace>& piece) const {
    for (const auto& [pair, line] : tangent_pairs) {
      if (!line) continue;
      const Vec3q& g = line->tangent_plane.b;
      for (std::size_t i = 0; i < piece.size(); ++i)
        for (std::size_t j = 0; j < piece.size(); ++j) {
          if (piece[i].face != surfaces[pair.first].face || piece[j].face != surfaces[pair.second].face) continue;
          for (int sign : {1, -1}) {
            DualCertificate c{std::vector<Vec3q>(piece.size())};
            c.w[i] = Rational(sign) * g;
            c.w[j] = Rational(-sign) * g;
            if (check_dual_certificate(impl.polyhedron, impl.mu, piece, c) == DualCheck::proves_no_interior) return c;
          }
        }
    }
    return std::nullopt;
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
        if (opposite_normals(*smooth[a].second, *smooth[b].second, x)) return {{smooth[a].first, smooth[b].first}};
    return std::nullopt;
  }

  // ∇Q1 × ∇Q2 = 0 and ∇Q1·∇Q2 < 0 at x: each component is a quadric in x (gradients are affine).
  static bool opposite_normals(const Quadric& q1, const Quadric& q2, const Candidate& x) {
    // ∇Q = 2Ax + b: row i as an affine quadric.
    auto grad = [](const Quadric& q, int i) {
      Quadric g;
      g.b = {2 * q.A[i][0], 2 * q.A[i][1], 2 * q.A[i][2]};
      const Rational bs[3] = {q.b.x, q.b.y, q.b.z};
      g.c = bs[i];
      return g;
    };
    std::array<Quadric, 3> g1, g2;
    for (int i = 0; i < 3; ++i) {
      g1[i] = grad(q1, i);
      g2[i] = grad(q2, i);
    }
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      if (x.sign(product(g1[j], g2[k]) + Rational(-1) * product(g1[k], g2[j])) != 0) return false;
    }
    const Quadric d = product(g1[0], g2[0]) + product(g1[1], g2[1]) + product(g1[2], g2[2]);
    return x.sign(d) < 0;
  }

  // SPEC §3's two-face certificate of faces sharing a vertex or an edge: w_i = w, w_j = −w with
  // w = ±(N_i + t N_j) (or ±N_j). The admissible t form a union of intervals bounded by the roots of the
  // polar-cone quadratics; candidates are their rational roots and rational points between the roots
  // (located in doubles: a filter only, check_dual_certificate decides).
  std::optional<DualCertificate> pair_certificate(const std::vector<PieceFace>& piece) const {
    const Rational mu2 = impl.mu * impl.mu;
    for (std::size_t i = 0; i < piece.size(); ++i)
      for (std::size_t j = i + 1; j < piece.size(); ++j) {
        if (piece[i].face == piece[j].face) continue;
        const PieceBoundary &bi = impl.boundary(piece[i]), &bj = impl.boundary(piece[j]);
        const bool share = std::any_of(bi.vertices.begin(), bi.vertices.end(), [&](const Vec3q& v) {
          return std::find(bj.vertices.begin(), bj.vertices.end(), v) != bj.vertices.end();
        });
        if (!share) continue;
        const Vec3q &Ni = bi.normal, &Nj = bj.normal;
        // (1+mu²)(w·N)² − mu²|w|²|N|² as c0 + c1 t + c2 t², for N = Ni, Nj.
        std::vector<Rational> roots_exact;
        std::vector<double> roots;
        for (const Vec3q* N : {&Ni, &Nj}) {
          const Rational a = dot(Ni, *N), b = dot(Nj, *N), nn = dot(*N, *N);
          const Rational c0 = (1 + mu2) * a * a - mu2 * dot(Ni, Ni) * nn;
          const Rational c1 = (1 + mu2) * 2 * a * b - mu2 * 2 * dot(Ni, Nj) * nn;
          const Rational c2 = (1 + mu2) * b * b - mu2 * dot(Nj, Nj) * nn;
          if (sgn(b) != 0) roots_exact.push_back(-a / b);  // the linear condition's root, w·N = 0
          if (sgn(c2) == 0) {
            if (sgn(c1) != 0) roots_exact.push_back(-c0 / c1);
            continue;
          }
          const Rational disc = c1 * c1 - 4 * c2 * c0;
          if (sgn(disc) < 0) continue;
          if (mpz_perfect_square_p(disc.get_num_mpz_t()) && mpz_perfect_square_p(disc.get_den_mpz_t())) {
            Integer rn, rd;
            mpz_sqrt(rn.get_mpz_t(), disc.get_num_mpz_t());
            mpz_sqrt(rd.get_mpz_t(), disc.get_den_mpz_t());
            const Rational r = Rational(rn) / Rational(rd);
            for (const Rational& sq : {r, Rational(-r)}) roots_exact.push_back((-c1 + sq) / (2 * c2));
          } else {
            const double sd = std::sqrt(disc.get_d());
            for (double sq : {sd, -sd}) roots.push_back((-c1.get_d() + sq) / (2 * c2.get_d()));
          }
        }
        for (const Rational& r : roots_exact) roots.push_back(r.get_d());
        std::sort(roots.begin(), roots.end());
        std::vector<Rational> ts = roots_exact;
        for (std::size_t k = 0; k + 1 < roots.size(); ++k) ts.push_back(Rational((roots[k] + roots[k + 1]) / 2));
        if (!roots.empty()) {
          ts.push_back(Rational(roots.front() - 1));
          ts.push_back(Rational(roots.back() + 1));
        }
        std::vector<Vec3q> ws = {Nj, -Nj};
        for (const Rational& t : ts)
          for (int sign : {1, -1}) ws.push_back(Rational(sign) * (Ni + t * Nj));
        for (const Vec3q& w : ws) {
          if (w == Vec3q{}) continue;
          DualCertificate c{std::vector<Vec3q>(piece.size())};
          c.w[i] = w;
          c.w[j] = -w;
          const DualCheck check = check_dual_certificate(impl.polyhedron, impl.mu, piece, c);
          if (check != DualCheck::invalid) return c;
        }
      }
    return std::nullopt;
  }

  // A rational dual certificate with sigma = 0: a face listed on both sides (S ⊂ P+ ∩ P− = F, with
  // w_+ = −N, w_− = N), two faces sharing a vertex or edge, or the outer faceted LP.
  std::optional<DualCertificate> no_interior_certificate(const std::vector<PieceFace>& piece) const {
    for (std::size_t i = 0; i < piece.size(); ++i)
      for (std::size_t j = 0; j < piece.size(); ++j)
        if (piece[i].face == piece[j].face && piece[i].side == Side::above && piece[j].side == Side::below) {
          DualCertificate c{std::vector<Vec3q>(piece.size())};
          c.w[i] = -impl.polyhedron.faces[piece[i].face].normal;
          c.w[j] = impl.polyhedron.faces[piece[i].face].normal;
          if (check_dual_certificate(impl.polyhedron, impl.mu, piece, c) == DualCheck::proves_no_interior) return c;
        }
    if (auto c = pair_certificate(piece)) return c;
    return outer_certificate(DualCheck::proves_no_interior, piece);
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

  // SPEC §3's dual certificate from the outer faceted pieces, facet counts increasing; `want` is
  // proves_empty or proves_no_interior.
  std::optional<DualCertificate> outer_certificate(DualCheck want, const std::vector<PieceFace>& piece) const {
    for (const FacetedUnionVolumes& level : impl.outer) {
      std::vector<const FacetedVolume*> volumes;
      for (const PieceFace& f : piece) volumes.push_back(&level.volume(f.face, f.side));
      const PieceSolution s = solve_piece(volumes);
      if (s.status == PieceStatus::interior) return std::nullopt;  // finer pyramids could still settle it, but
      if (want == DualCheck::proves_empty && s.status != PieceStatus::empty) continue;
      const DualCertificate c = dual_certificate(volumes, s.multipliers);
      if (check_dual_certificate(impl.polyhedron, impl.mu, piece, c) == want) return c;
    }
    return std::nullopt;
  }
};

}  // namespace

PieceDecision AlgebraicPieceDecider::Impl::decide(const std::vector<PieceFace>& piece) const {
  PieceWork work(*this, piece);
  PieceDecision out;
  out.path = DecisionPath::algebraic;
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
    if (!flat) flat = work.no_interior_certificate(piece);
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
      const auto r = std::find_if(work.in_piece.begin(), work.in_piece.end(),
                                  [](const Candidate& x) { return x.rational.has_value(); });
      set_witness(r != work.in_piece.end() ? *r : work.in_piece.front());
      return true;
    }
    return false;
  };
  if (!work.collect_surfaces()) {
    out.status = PieceStatus::empty;
    out.certificate = work.outer_certificate(DualCheck::proves_empty, piece);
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
    throw std::runtime_error("AlgebraicPieceDecider: no generic direction for " + describe(piece) +
                             (work.refusal.empty() ? "" : " (" + work.refusal + ")"));

  if (work.in_piece.empty()) {
    out.status = PieceStatus::empty;
    out.certificate = work.outer_certificate(DualCheck::proves_empty, piece);
    if (!out.certificate) out.certificate = near_tangent_certificate(polyhedron, mu, piece);  // a gap below faceting
    return out;
  }
  // Non-empty, no interior witness, no rational certificate: a tangency, or the level test.
  out.status = PieceStatus::touching;
  if (auto c = work.tangent_plane_certificate(piece)) {
    out.certificate = c;
    const auto r = std::find_if(work.in_piece.begin(), work.in_piece.end(),
                                [](const Candidate& x) { return x.rational.has_value(); });
    set_witness(r != work.in_piece.end() ? *r : work.in_piece.front());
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
    const auto r = std::find_if(work.in_piece.begin(), work.in_piece.end(),
                                [](const Candidate& x) { return x.rational.has_value(); });
    set_witness(r != work.in_piece.end() ? *r : work.in_piece.front());
    return out;
  }
  // Last resort, complete when int S ≠ ∅: the inner faceted ladder (papers/exact-method.md §6.4).
  if (const auto x = inner_interior_point(polyhedron, mu, piece)) {
    out.status = PieceStatus::interior;
    out.point = x->point;
    return out;
  }
  throw std::runtime_error("AlgebraicPieceDecider: " + describe(piece) +
                           " is non-empty, but neither an interior point (inner faceted pieces up to " +
                           std::to_string(kInnerLadderCap) + " ring facets) nor a proof of no interior was found");
}

namespace {

bool same_point(const Candidate& a, const Candidate& b) {
  if (a.rational && b.rational) return *a.rational == *b.rational;
  for (const Vec3q& e : {Vec3q{Rational(1), Rational(0), Rational(0)}, Vec3q{Rational(0), Rational(1), Rational(0)},
                         Vec3q{Rational(0), Rational(0), Rational(1)}})
    if (a.compare_along(e, b) != 0) return false;
  return true;
}

std::string rounded(const Rational& q, int digits, bool up) {
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const Rational s = q * scale;
  Integer n;
  if (up)
    mpz_cdiv_q(n.get_mpz_t(), s.get_num_mpz_t(), s.get_den_mpz_t());
  else
    mpz_fdiv_q(n.get_mpz_t(), s.get_num_mpz_t(), s.get_den_mpz_t());
  std::string t = Integer(abs(n)).get_str();
  if (static_cast<int>(t.size()) <= digits) t.insert(0, static_cast<std::size_t>(digits) + 1 - t.size(), '0');
  t.insert(t.size() - static_cast<std::size_t>(digits), ".");
  return (sgn(n) < 0 ? "-" : "") + t;
}

}  // namespace

// ---- Cell geometry (papers/exact-method.md §6.5) -------------------------------------------------------
//
// The cell C = U_a ∩ U_b ∩ U_c ∩ U_d is handled as one set, not piece by piece: its boundary patches are
// the strips and cone sectors of every P_f^± (face polygons lie inside U_f and bound no cell), each
// system of their surfaces is solved once, and the non-empty pieces only prune (exact LPs).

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

// Exactly: no point satisfies every g·x ≥ b (the certified double filter, else the exact LP).
bool disjoint(const std::vector<HalfSpace>& rows, const LpFrame& frame) {
  switch (filter_halfspaces(frame, rows)) {
    case HalfSpaceFilter::nonempty_likely: return false;
    case HalfSpaceFilter::empty: return true;
    case HalfSpaceFilter::unknown: break;
  }
  FacetedVolume v;
  v.halfspaces = rows;
  return solve_piece({&v}).status == PieceStatus::empty;
}

// A certified bound beyond the extreme of c·x over the outer piece `rows` (so over the true piece): the
// rows ∩ {c·x ≤ β} are disjoint (proved as in `disjoint`) for the returned β; bisection from `start`, a
// value met there.
Rational outer_bound(const Vec3q& c, const std::vector<HalfSpace>& rows, const Rational& start, const LpFrame& frame) {
  auto empty_below = [&](const Rational& beta) {  // rows ∩ {c·x ≤ β} = ∅
    std::vector<HalfSpace> w = rows;
    w.push_back(*halfspace(affine(-1 * c, Vec3q{}) + Quadric{Mat3q{}, Vec3q{}, beta}));
    return disjoint(w, frame);
  };
  Rational step = 1, out = start - step;
  while (!empty_below(out)) {
    step *= 2;
    out = start - step;
  }
  Rational in = start;
  for (int k = 0; k < 40; ++k) {
    const Rational mid = (in + out) / 2;
    (empty_below(mid) ? out : in) = mid;
  }
  return out;
}

Vec3q axis(int k) {
  Vec3q e{};
  (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
  return e;
}

struct CellWork {
  const AlgebraicPieceDecider::Impl& impl;
  const Combo& combo;
  PieceWork faces;                                // the combo's faces: shared edges and apexes of surfaces
  std::array<std::vector<HalfSpace>, 16> outer;   // the outer faceted piece of each pattern at 8 facets
  unsigned non_empty = 0;                         // patterns of the non-empty pieces
  std::vector<CellPatch> patches;
  std::vector<CellSurface> surfaces;
  std::vector<Candidate> vertices;
  std::vector<Candidate> extremes;                // further points of C that may attain a box extreme
  const LpFrame& frame;

  CellWork(const AlgebraicPieceDecider::Impl& i, const Combo& c, const std::array<PieceStatus, 16>& statuses)
      : impl(i), combo(c), faces(i, pattern_piece(0)), frame(i.frame) {
    for (unsigned p = 0; p < 16; ++p) {
      if (statuses[p] == PieceStatus::empty) continue;
      non_empty |= 1u << p;
      for (const PieceFace& f : pattern_piece(p)) {
        const auto& h = impl.outer[0].volume(f.face, f.side).halfspaces;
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

  std::vector<PieceFace> pattern_piece(unsigned p) const {
    std::vector<PieceFace> piece;
    for (std::size_t k = 0; k < 4; ++k) piece.push_back({combo[k], (p >> k & 1u) ? Side::below : Side::above});
    return piece;
  }
  const PieceBoundary& boundary(std::size_t slot, Side s) const { return impl.boundaries[combo[slot]][side_index(s)]; }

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
        if (sa.slot == sb.slot || faces.structural_pair(sa.surface, sb.surface) || !may_meet({&sa, &sb})) continue;
        for (std::size_t c = b + 1; c < n; ++c) {
          const CellSurface& sc = surfaces[c];
          if (sc.slot == sa.slot || sc.slot == sb.slot) continue;
          if (faces.structural_pair(sa.surface, sc.surface) || faces.structural_pair(sb.surface, sc.surface)) continue;
          if (faces.common_apex3(sa.surface, sb.surface, sc.surface)) continue;  // only the apex, a V0 point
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
        if (planes || faces.structural_pair(sa.surface, sb.surface) || faces.common_apex(sa.surface, sb.surface) ||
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

CellGeometry AlgebraicPieceDecider::focus_cell_geometry(const Combo& combo,
                                                        const std::array<PieceStatus, 16>& pieces) const {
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
        for (const PieceFace& f : work.pattern_piece(p)) {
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
      Integer L = 1;
      for (const Rational* a : {&r.x, &r.y, &r.z}) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), a->get_den_mpz_t());
      d.polynomial = {Integer(0), Integer(1)};
      d.lower = -1;
      d.upper = 1;
      const Rational xs[3] = {r.x, r.y, r.z};
      for (int i = 0; i < 3; ++i) {
        d.numerators[i] = {Rational(xs[i] * L).get_num()};
        d.decimals[i] = rounded(xs[i], 30, false);
      }
      d.denominator = {L};
      out.vertices.push_back(std::move(d));
    } else {
      out.vertices.push_back(x.algebraic->data());
    }
  }
  for (int k = 0; k < 3; ++k)
    if (lo[k]) {
      out.box_min[k] = rounded(*lo[k], 30, false);
      out.box_max[k] = rounded(*hi[k], 30, true);
    }
  return out;
}

AlgebraicPieceDecider::AlgebraicPieceDecider(const Polyhedron& polyhedron, const Rational& mu)
    : impl_(std::make_unique<Impl>(polyhedron, mu)) {}
AlgebraicPieceDecider::~AlgebraicPieceDecider() = default;

PieceDecision AlgebraicPieceDecider::decide(const std::vector<PieceFace>& piece) const { return impl_->decide(piece); }

}  // namespace regrasp
