// Exact focus-cell geometry (papers/exact-method.md §6.5) against facts known independently of it: every
// vertex lies on the cell's boundary (in all four union volumes, on patches of three boundary surfaces:
// exactly for rational vertices, to 10^-30 for the others), the box holds every vertex, every piece
// witness and every sampled point of the cell and lies between the boxes of the inner and outer faceted
// cells, the regular tetrahedron's rotations map the vertex set to itself, and an exact rigid motion
// keeps the vertex count (a translation moves the box by exactly its vector). On the symmetric objects
// (octahedron, truncated tetrahedron: cones sharing conics, papers §6.5) every box is exact and maps to
// the box of the image cell under the objects' coordinate symmetries, dense exact sampling stays in it
// and the inner faceted cell reaches each of its faces to 10^-3.
#include "core/combos.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/rigid_motion.h"
#include "core/union_volume.h"
#include "quadric/boundary_patches.h"
#include "quadric/decision/cell_geometry.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/piece_lp.h"

#include "tests/support/piece_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {
using namespace regrasp;

// The cell's 16 pieces decided by the fast path (exact certificates), and the points it found in them.
struct Pieces {
  std::array<PieceStatus, 16> status{};
  std::vector<Vec3q> points;
};
Pieces decide_pieces(const Polyhedron& p, const Rational& mu, const Combo& c) {
  const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
  Pieces out;
  for (unsigned s = 0; s < 16; ++s) {
    const PieceDecision d = decider.decide(regrasp::testing::combo_piece(c, s));
    out.status[s] = d.status;
    if (d.point) out.points.push_back(*d.point);
  }
  return out;
}

const Rational kDelta(Integer(1), Integer("1000000000000000000000000000000"));  // 10^-30

Rational value(const std::vector<Integer>& f, const Rational& t) {
  Rational r = 0;
  for (auto k = f.rbegin(); k != f.rend(); ++k) r = r * t + Rational(*k);
  return r;
}

// A vertex as a rational point: exact (tolerance 0) when its polynomial is linear, else its 30 decimals
// (each within 10^-30 of the true coordinate).
struct Near {
  Vec3q x;
  Rational tolerance;
};
Near near_point(const AlgebraicPointData& v) {
  if (v.polynomial.size() == 2) {
    const Rational alpha = -Rational(v.polynomial[0]) / Rational(v.polynomial[1]);
    const Rational d = value(v.denominator, alpha);
    return {{value(v.numerators[0], alpha) / d, value(v.numerators[1], alpha) / d, value(v.numerators[2], alpha) / d},
            0};
  }
  Near n{{}, kDelta};
  n.x = {*parse_rational(v.decimals[0]), *parse_rational(v.decimals[1]), *parse_rational(v.decimals[2])};
  return n;
}

Rational coordinate(const Vec3q& x, int k) { return k == 0 ? x.x : k == 1 ? x.y : x.z; }

struct Box {
  Vec3q lo, hi;
  bool holds(const Vec3q& x, const Rational& t = 0) const {
    for (int k = 0; k < 3; ++k)
      if (coordinate(x, k) < coordinate(lo, k) - t || coordinate(x, k) > coordinate(hi, k) + t) return false;
    return true;
  }
};
Box box_of(const CellGeometry& g) {
  Box b;
  for (int k = 0; k < 3; ++k) {
    const auto l = parse_rational(g.box_min[k]), h = parse_rational(g.box_max[k]);
    EXPECT_TRUE(l && h) << g.box_min[k] << ' ' << g.box_max[k];
    (k == 0 ? b.lo.x : k == 1 ? b.lo.y : b.lo.z) = l.value_or(0);
    (k == 0 ? b.hi.x : k == 1 ? b.hi.y : b.hi.z) = h.value_or(0);
  }
  return b;
}

// The boundary surfaces of the cell through x (to within the tolerance: Q(x) = 0 gives
// |Q(x̃)| ≤ |∇Q(x̃)|₁δ + Σ|A_ij|δ², ℓ(x) ≥ 0 gives ℓ(x̃) ≥ −|∇ℓ|₁δ): strips and cone sectors of both sides
// of the four faces (face polygons lie inside their union volume). A cone counts once (its two nappes
// meet only at the apex), a strip's plane pair once per side (two planes).
std::size_t surfaces_through(const Polyhedron& p, const Rational& mu, const Combo& c, const Near& at) {
  const Rational& d = at.tolerance;
  auto l1 = [](const Vec3q& a) { return Rational(abs(a.x) + abs(a.y) + abs(a.z)); };
  auto near_patch = [&](const Patch& s) {
    Rational a = 0;
    for (const auto& row : s.surface.A)
      for (const Rational& e : row) a += abs(e);
    if (abs(s.surface(at.x)) > l1(s.surface.gradient(at.x)) * d + a * d * d) return false;
    for (const Quadric& l : s.bounds)
      if (l(at.x) < -l1(l.b) * d) return false;
    return true;
  };
  std::vector<std::pair<Quadric, int>> on;
  for (std::size_t f : c)
    for (Side s : {Side::above, Side::below}) {
      const PieceBoundary b = piece_boundary(p, f, mu, s);
      for (const Patch& q : b.strips)
        if (near_patch(q)) on.emplace_back(q.surface, static_cast<int>(s));
      for (const Patch& q : b.cones)
        if (near_patch(q)) on.emplace_back(q.surface, 0);
    }
  std::vector<std::pair<Quadric, int>> distinct;
  for (const auto& e : on)
    if (std::none_of(distinct.begin(), distinct.end(), [&](const auto& g) {
          return g.second == e.second && (g.first == e.first || g.first == Rational(-1) * e.first);
        }))
      distinct.push_back(e);
  return distinct.size();
}

// Each vertex on three boundary surfaces and in the box; rational ones exactly in the closed cell.
void expect_vertices_on_the_boundary(const Polyhedron& p, const Rational& mu, const Combo& c, const CellGeometry& g) {
  std::vector<UnionVolume> volumes;
  for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
  const Box box = box_of(g);
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    SCOPED_TRACE(::testing::Message() << "vertex " << v);
    const AlgebraicPointData& d = g.vertices[v];
    EXPECT_LT(sgn(value(d.polynomial, d.lower)) * sgn(value(d.polynomial, d.upper)), 0);
    const Near at = near_point(d);
    EXPECT_GE(surfaces_through(p, mu, c, at), 3u);
    EXPECT_TRUE(box.holds(at.x, at.tolerance));
    if (sgn(at.tolerance) == 0)
      for (std::size_t f : c) EXPECT_NE(volumes[f].locate(at.x), Location::outside) << "face " << f;
  }
}

// The regular tetrahedron at mu = 1/5: one combo, its cell mapped to itself by the rotations
// (x, y, z) → (y, z, x) and (x, y, z) → (x, −y, −z). The vertex set must be too, and the box is a cube
// centred at the origin (the outward roundings of ±M are exact negatives).
TEST(CellGeometry, TetrahedronCellIsOnItsBoundaryAndSymmetric) {
  const Polyhedron p = regrasp::testing::bundled_object("tetrahedron.off");
  const Rational mu(1, 5);
  const auto combos = enumerate_combos(face_normals(p), mu);
  ASSERT_EQ(combos.size(), 1u);
  const Combo& c = combos.front();
  const Pieces pieces = decide_pieces(p, mu, c);
  const CellGeometry g = FocusCellGeometry(p, mu).geometry(c, pieces.status);
  ASSERT_FALSE(g.vertices.empty());
  expect_vertices_on_the_boundary(p, mu, c, g);
  for (const Vec3q& w : pieces.points) EXPECT_TRUE(box_of(g).holds(w));
  std::vector<Near> points;
  for (const AlgebraicPointData& v : g.vertices) points.push_back(near_point(v));
  auto cyclic = [](const Vec3q& x) { return Vec3q{x.y, x.z, x.x}; };
  auto flip = [](const Vec3q& x) { return Vec3q{x.x, -x.y, -x.z}; };
  for (const Near& a : points)
    for (const Vec3q& image : {cyclic(a.x), flip(a.x)}) {
      const bool found = std::any_of(points.begin(), points.end(), [&](const Near& b) {
        const Rational t = a.tolerance + b.tolerance;
        return abs(image.x - b.x.x) <= t && abs(image.y - b.x.y) <= t && abs(image.z - b.x.z) <= t;
      });
      EXPECT_TRUE(found) << image.x.get_d() << ' ' << image.y.get_d() << ' ' << image.z.get_d();
    }
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(g.box_tight[k]);
    EXPECT_EQ(g.box_min[k], "-" + g.box_max[0]) << k;
    EXPECT_EQ(g.box_max[k], g.box_max[0]) << k;
  }
}

// The box of a cell against its faceted approximations (papers/faceted.md): every inner faceted piece lies
// in the cell, so none reaches beyond the box; the outer faceted cell holds the cell, so it reaches every
// face of the box (to the 10^-30 rounding). Exact LPs.
void expect_box_between_faceted_cells(const Polyhedron& p, const Rational& mu, const Combo& c, const CellGeometry& g) {
  const Box box = box_of(g);
  const FacetedUnionVolumes inner(p, mu, 64, PyramidKind::inner), outer(p, mu, 8, PyramidKind::outer);
  auto meets = [&](const FacetedUnionVolumes& level, unsigned s, const HalfSpace& h) {
    FacetedVolume bound;
    bound.halfspaces = {h};
    std::vector<const FacetedVolume*> v{&bound};
    for (const PieceFace& f : regrasp::testing::combo_piece(c, s)) v.push_back(&level.volume(f.face, f.side));
    return solve_piece(v).status != PieceStatus::empty;
  };
  const Rational tiny(Integer(1), Integer("10000000000000000000000000000000000000000"));  // 10^-40
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(::testing::Message() << "axis " << k);
    Vec3q e{};
    (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
    const Rational lo = coordinate(box.lo, k), hi = coordinate(box.hi, k);
    bool outer_hi = false, outer_lo = false;
    for (unsigned s = 0; s < 16; ++s) {
      EXPECT_FALSE(meets(inner, s, HalfSpace{e, hi + tiny})) << "pattern " << s;
      EXPECT_FALSE(meets(inner, s, HalfSpace{-1 * e, -(lo - tiny)})) << "pattern " << s;
      outer_hi = outer_hi || meets(outer, s, HalfSpace{e, hi - kDelta});
      outer_lo = outer_lo || meets(outer, s, HalfSpace{-1 * e, -(lo + kDelta)});
    }
    EXPECT_TRUE(outer_hi);
    EXPECT_TRUE(outer_lo);
  }
}

TEST(CellGeometry, TetrahedronBoxLiesBetweenTheInnerAndOuterFacetedCells) {
  const Polyhedron p = regrasp::testing::bundled_object("tetrahedron.off");
  const Rational mu(1, 5);
  const Combo c = enumerate_combos(face_normals(p), mu).front();
  const CellGeometry g = FocusCellGeometry(p, mu).geometry(c, decide_pieces(p, mu, c).status);
  expect_box_between_faceted_cells(p, mu, c, g);
}

// An exact rotation and translation of the object maps its cell and the cell's vertices onto those of the
// moved object: the vertex count is unchanged, the vertices still lie on the boundary, and the box lies
// between the moved faceted cells; a translation alone moves the box by exactly its vector.
TEST(CellGeometry, RigidMotionKeepsTheVertexCount) {
  const Polyhedron p = regrasp::testing::bundled_object("tetrahedron.off");
  const Rational mu(1, 5);
  const Combo c = enumerate_combos(face_normals(p), mu).front();
  const CellGeometry g = FocusCellGeometry(p, mu).geometry(c, decide_pieces(p, mu, c).status);
  const Vec3q t{Rational(1, 2), Rational(-3, 4), Rational(2)};
  RigidMotion rotation;
  rotation.rotation = quaternion_rotation(1, 2, 3, 4);
  rotation.translation = t;
  RigidMotion translation;
  translation.translation = t;
  for (const RigidMotion& motion : {rotation, translation}) {
    const bool rotated = motion.rotation != translation.rotation;
    SCOPED_TRACE(rotated ? "rotation and translation" : "translation");
    const Polyhedron q = moved(p, motion);
    const auto combos = enumerate_combos(face_normals(q), mu);
    ASSERT_EQ(combos.size(), 1u);
    const Combo& d = combos.front();
    const CellGeometry h = FocusCellGeometry(q, mu).geometry(d, decide_pieces(q, mu, d).status);
    EXPECT_EQ(h.vertices.size(), g.vertices.size());
    expect_vertices_on_the_boundary(q, mu, d, h);
    if (rotated) {
      expect_box_between_faceted_cells(q, mu, d, h);
      continue;
    }
    const Box a = box_of(g), b = box_of(h);
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(h.box_tight[k]);
      EXPECT_LE(abs(coordinate(b.lo, k) - coordinate(a.lo, k) - coordinate(t, k)), 2 * kDelta) << k;
      EXPECT_LE(abs(coordinate(b.hi, k) - coordinate(a.hi, k) - coordinate(t, k)), 2 * kDelta) << k;
    }
  }
}

// ---- Symmetric objects ----------------------------------------------------------------------------------

// Every cell of a bundled object at mu = 1/5 with its geometry, computed once per test program.
struct ObjectCells {
  Polyhedron p;
  std::vector<Combo> combos;
  std::vector<CellGeometry> cells;
};
const ObjectCells& object_cells(const std::string& name) {
  static std::map<std::string, ObjectCells> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  ObjectCells o{regrasp::testing::bundled_object(name), {}, {}};
  const Rational mu(1, 5);
  o.combos = enumerate_combos(face_normals(o.p), mu);
  const FocusCellGeometry cell_geometry(o.p, mu);
  for (const Combo& c : o.combos) o.cells.push_back(cell_geometry.geometry(c, decide_pieces(o.p, mu, c).status));
  return cache.emplace(name, std::move(o)).first->second;
}

// A coordinate permutation with sign changes: x ↦ (s_0 x_{π(0)}, s_1 x_{π(1)}, s_2 x_{π(2)}).
struct SignedPermutation {
  std::array<int, 3> from;
  std::array<int, 3> sign;
  Vec3q operator()(const Vec3q& x) const {
    return {sign[0] * coordinate(x, from[0]), sign[1] * coordinate(x, from[1]), sign[2] * coordinate(x, from[2])};
  }
};

// The face whose vertex set is the image of face f's (the map must be a symmetry of the object).
std::size_t image_face(const Polyhedron& p, std::size_t f, const SignedPermutation& g) {
  std::vector<Vec3q> image;
  for (std::size_t v : p.faces[f].vertices) image.push_back(g(p.vertices[v]));
  for (std::size_t h = 0; h < p.faces.size(); ++h)
    if (p.faces[h].vertices.size() == image.size() &&
        std::all_of(p.faces[h].vertices.begin(), p.faces[h].vertices.end(), [&](std::size_t v) {
          return std::find(image.begin(), image.end(), p.vertices[v]) != image.end();
        }))
      return h;
  ADD_FAILURE() << "not a symmetry: face " << f;
  return f;
}

// Under a symmetry g of the object, the cell of combo c maps onto the cell of g(c): the box of g(c) is
// g(box of c) exactly (outward roundings are symmetric under negation), and vertices map to vertices.
void expect_symmetric(const ObjectCells& o, const SignedPermutation& g) {
  for (std::size_t i = 0; i < o.combos.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "combo " << i);
    Combo image;
    for (std::size_t k = 0; k < 4; ++k) image[k] = image_face(o.p, o.combos[i][k], g);
    std::sort(image.begin(), image.end());
    const auto at = std::find(o.combos.begin(), o.combos.end(), image);
    ASSERT_NE(at, o.combos.end());
    const CellGeometry &a = o.cells[i], &b = o.cells[static_cast<std::size_t>(at - o.combos.begin())];
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    const Box ba = box_of(a), bb = box_of(b);
    for (int k = 0; k < 3; ++k) {
      const int j = g.from[k];
      const Rational lo = coordinate(ba.lo, j), hi = coordinate(ba.hi, j);
      EXPECT_EQ(coordinate(bb.lo, k), g.sign[k] > 0 ? lo : -hi) << "axis " << k;
      EXPECT_EQ(coordinate(bb.hi, k), g.sign[k] > 0 ? hi : -lo) << "axis " << k;
    }
    std::vector<Near> targets;
    for (const AlgebraicPointData& v : b.vertices) targets.push_back(near_point(v));
    for (const AlgebraicPointData& v : a.vertices) {
      const Near x = near_point(v);
      const Vec3q y = g(x.x);
      EXPECT_TRUE(std::any_of(targets.begin(), targets.end(), [&](const Near& t) {
        const Rational d = x.tolerance + t.tolerance;
        return abs(y.x - t.x.x) <= d && abs(y.y - t.x.y) <= d && abs(y.z - t.x.z) <= d;
      })) << y.x.get_d() << ' ' << y.y.get_d() << ' ' << y.z.get_d();
    }
  }
}

// Points of a 40³ grid over the box widened by a quarter of its extent on each side, located exactly in
// the four union volumes: every point of the cell lies in the box. The inner faceted cell (64 facets, in
// the cell) reaches each box face to within 10^-3 — a sanity bound on tightness (the exact claim is the
// algebraic one of papers §6.5; the 64-facet pyramid's radius is cos(π/64) of the cone's).
void expect_box_sampled(const Polyhedron& p, const Combo& c, const CellGeometry& g) {
  const Rational mu(1, 5);
  const Box box = box_of(g);
  std::vector<UnionVolume> volumes;
  for (std::size_t f : c) volumes.emplace_back(p, f, mu);
  const int n = 40;
  std::size_t inside = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        Vec3q x;
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          const Rational lo = coordinate(box.lo, a), w = coordinate(box.hi, a) - lo;
          (a == 0 ? x.x : a == 1 ? x.y : x.z) = lo - w / 4 + Rational(3, 2) * w * Rational(ijk[a], n);
        }
        if (std::any_of(volumes.begin(), volumes.end(), [&](const UnionVolume& u) { return u.locate(x) == Location::outside; }))
          continue;
        ++inside;
        EXPECT_TRUE(box.holds(x)) << x.x.get_d() << ' ' << x.y.get_d() << ' ' << x.z.get_d();
      }
  EXPECT_GT(inside, 0u);
  const FacetedUnionVolumes inner(p, mu, 64, PyramidKind::inner);
  const Rational slack(1, 1000);
  for (int k = 0; k < 3; ++k)
    for (int sign : {1, -1}) {
      SCOPED_TRACE(::testing::Message() << "axis " << k << " sign " << sign);
      Vec3q e{};
      (k == 0 ? e.x : k == 1 ? e.y : e.z) = sign;
      const Rational face = sign > 0 ? coordinate(box.hi, k) : -coordinate(box.lo, k);
      bool reached = false;
      for (unsigned s = 0; s < 16 && !reached; ++s) {
        FacetedVolume beyond;
        beyond.halfspaces = {HalfSpace{e, face - slack}};
        std::vector<const FacetedVolume*> v{&beyond};
        for (const PieceFace& f : regrasp::testing::combo_piece(c, s)) v.push_back(&inner.volume(f.face, f.side));
        reached = solve_piece(v).status != PieceStatus::empty;
      }
      EXPECT_TRUE(reached);
    }
}

TEST(CellGeometry, OctahedronBoxesAreExactAndSymmetric) {
  const ObjectCells& o = object_cells("octahedron.off");
  ASSERT_EQ(o.combos.size(), 2u);
  for (const CellGeometry& g : o.cells) {
    ASSERT_FALSE(g.vertices.empty());
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(g.box_tight[k]) << k;
  }
  // The octahedron's symmetry group is every signed permutation; three of them generate it.
  for (const SignedPermutation& g : {SignedPermutation{{1, 2, 0}, {1, 1, 1}}, SignedPermutation{{1, 0, 2}, {1, 1, 1}},
                                     SignedPermutation{{0, 1, 2}, {-1, 1, 1}}}) {
    SCOPED_TRACE(::testing::Message() << "map " << g.from[0] << g.from[1] << g.from[2] << " " << g.sign[0]);
    expect_symmetric(o, g);
  }
}

TEST(CellGeometry, OctahedronBoxHoldsTheSampledCell) {
  const ObjectCells& o = object_cells("octahedron.off");
  for (std::size_t i = 0; i < o.combos.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "combo " << i);
    expect_box_sampled(o.p, o.combos[i], o.cells[i]);
    expect_box_between_faceted_cells(o.p, Rational(1, 5), o.combos[i], o.cells[i]);
  }
}

// Its vertices are the permutations of (±1, ±1, ±3) with an even number of minus signs: every coordinate
// permutation and every change of two signs is a symmetry.
TEST(CellGeometry, TruncatedTetrahedronBoxesAreExactSymmetricAndHoldTheSampledCell) {
  const ObjectCells& o = object_cells("truncated-tetrahedron.off");
  ASSERT_EQ(o.combos.size(), 2u);
  for (const CellGeometry& g : o.cells)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(g.box_tight[k]) << k;
  for (const SignedPermutation& g : {SignedPermutation{{1, 2, 0}, {1, 1, 1}}, SignedPermutation{{1, 0, 2}, {1, 1, 1}},
                                     SignedPermutation{{0, 1, 2}, {-1, -1, 1}}}) {
    SCOPED_TRACE(::testing::Message() << "map " << g.from[0] << g.from[1] << g.from[2] << " " << g.sign[0]);
    expect_symmetric(o, g);
  }
  expect_box_sampled(o.p, o.combos[0], o.cells[0]);
}

// An exact rotation of the octahedron (mirror planes no longer normal to the axes) keeps each cell's
// vertex count; its boxes are exact too and lie between the moved faceted cells.
TEST(CellGeometry, RotatedOctahedronKeepsTheVertexCount) {
  const Polyhedron p = regrasp::testing::bundled_object("octahedron.off");
  const Rational mu(1, 5);
  const Combo c = enumerate_combos(face_normals(p), mu).front();  // faces keep their ids under `moved`
  const CellGeometry g = FocusCellGeometry(p, mu).geometry(c, decide_pieces(p, mu, c).status);
  RigidMotion motion;
  motion.rotation = quaternion_rotation(1, 2, 3, 4);
  motion.translation = {Rational(1, 3), Rational(0), Rational(-1, 2)};
  const Polyhedron q = moved(p, motion);
  const CellGeometry h = FocusCellGeometry(q, mu).geometry(c, decide_pieces(q, mu, c).status);
  EXPECT_EQ(h.vertices.size(), g.vertices.size());
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(h.box_tight[k]) << k;
  expect_vertices_on_the_boundary(q, mu, c, h);
  expect_box_between_faceted_cells(q, mu, c, h);
}

}  // namespace
