// Sampling regions: the bounding box and the paper's 4× cube on hand-computed objects, and the
// guaranteed boxes of papers/sampling-region.md against sampled focus-cell points (exact membership),
// the margin formula on the regular tetrahedron, translations, and mu.
#include "core/sampling_region.h"

#include "core/errors.h"
#include "core/read_polyhedron.h"
#include "core/union_volume.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace regrasp {
namespace {

Rational q(long p, long r = 1) { return Rational(p, r); }
Vec3q v(const Rational& x, const Rational& y, const Rational& z) { return {x, y, z}; }

// The tetrahedron with vertices 0, a·e_x, b·e_y, c·e_z (faces CCW from outside; normals unused here).
Polyhedron corner_tetrahedron(const Rational& a, const Rational& b, const Rational& c) {
  Polyhedron p;
  p.vertices = {v(0, 0, 0), v(a, 0, 0), v(0, b, 0), v(0, 0, c)};
  p.faces = {{{0, 2, 1}, {}, {0}}, {{0, 1, 3}, {}, {1}}, {{0, 3, 2}, {}, {2}}, {{1, 2, 3}, {}, {3}}};
  return p;
}

Polyhedron bundled(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

std::vector<Combo> combos_of(const Polyhedron& p, const Rational& mu) {
  const std::vector<Vec3q> normals = face_normals(p);
  return enumerate_combos(normals, mu, ComboMethod::brute_force);
}

Polyhedron translated(Polyhedron p, const Vec3q& t) {
  for (Vec3q& x : p.vertices) x = x + t;
  return p;
}

TEST(BoundingBox, CornerTetrahedron) {
  const Box box = bounding_box(corner_tetrahedron(q(3), q(1, 2), q(5, 3)));
  EXPECT_EQ(box, (Box{v(0, 0, 0), v(3, q(1, 2), q(5, 3))}));
  EXPECT_EQ(centre(box), v(q(3, 2), q(1, 4), q(5, 6)));
  EXPECT_EQ(largest_extent(box), 3);
}

TEST(BoundingBox, IgnoresVerticesOfNoFace) {
  Polyhedron p = corner_tetrahedron(1, 1, 1);
  p.vertices.push_back(v(100, -100, 7));
  EXPECT_EQ(bounding_box(p), (Box{v(0, 0, 0), v(1, 1, 1)}));
}

TEST(BoundingBox, RefusesAnEmptyPolyhedron) { EXPECT_THROW(bounding_box(Polyhedron{}), InputError); }

TEST(PaperRegion, IsTheScaledBoundingCube) {
  // Bounding box [0,3]×[0,1/2]×[0,5/3]: cube of side 3 about (3/2, 1/4, 5/6), scaled 4× → half-side 6.
  const Box region = paper_sampling_region(corner_tetrahedron(q(3), q(1, 2), q(5, 3)));
  EXPECT_EQ(region, (Box{v(q(-9, 2), q(-23, 4), q(-31, 6)), v(q(15, 2), q(25, 4), q(41, 6))}));
  EXPECT_EQ(paper_sampling_region(corner_tetrahedron(2, 2, 2), q(1)), (Box{v(0, 0, 0), v(2, 2, 2)}));
  EXPECT_EQ(paper_sampling_region(corner_tetrahedron(2, 2, 2), q(1, 2)),
            (Box{v(q(1, 2), q(1, 2), q(1, 2)), v(q(3, 2), q(3, 2), q(3, 2))}));
}

TEST(PaperRegion, RefusesANonPositiveFactor) {
  EXPECT_THROW(paper_sampling_region(corner_tetrahedron(1, 1, 1), q(0)), InputError);
  EXPECT_THROW(paper_sampling_region(corner_tetrahedron(1, 1, 1), q(-1)), InputError);
}

TEST(PaperRegion, TranslatesWithTheObject) {
  const Polyhedron p = corner_tetrahedron(q(3), q(1, 2), q(5, 3));
  const Box before = paper_sampling_region(p);
  const Vec3q t = v(q(7, 3), q(-11), q(1, 9));
  EXPECT_EQ(paper_sampling_region(translated(p, t)), (Box{before.lo + t, before.hi + t}));
}

TEST(BoxContains, IsClosed) {
  const Box box{v(0, 0, 0), v(1, 2, 3)};
  EXPECT_TRUE(contains(box, v(0, 0, 0)));
  EXPECT_TRUE(contains(box, v(1, 2, 3)));
  EXPECT_TRUE(contains(box, v(q(1, 2), 1, q(5, 2))));
  EXPECT_FALSE(contains(box, v(q(-1, 1000), 1, 1)));
  EXPECT_FALSE(contains(box, v(q(1, 2), q(2001, 1000), 1)));
  EXPECT_TRUE(contains(box, Box{v(0, 1, 1), v(1, 2, 2)}));
  EXPECT_FALSE(contains(box, Box{v(0, 1, 1), v(1, 2, 4)}));
}

// ---- the guaranteed boxes ----------------------------------------------------------------------------

// The regular tetrahedron with vertices (±1,±1,±1), an even number of minus signs: centre 0, R = √3,
// unit normals ±(1,1,1)/√3-like with sigma = 1/3 exactly. At mu = 1/5 Theorem 1's radius is
// rho = √3 √(26/25) / (1/3 - (1/5)√(8/9)) = (√78 / 5) / (1/3 - 2√2/15).
TEST(MarginBox, RegularTetrahedronIsTheFormulaRoundedUp) {
  const Polyhedron tet = bundled("tetrahedron.off");
  ASSERT_EQ(combos_of(tet, q(1, 5)), (std::vector<Combo>{{0, 1, 2, 3}}));
  const Box box = focus_cell_margin_box(tet, {0, 1, 2, 3}, q(1, 5));
  const Rational h = box.hi.x;
  EXPECT_EQ(box, (Box{v(-h, -h, -h), v(h, h, h)}));
  // h >= rho  <=>  L := h/3 - (2h/15)√2 >= √78/5  <=>  L >= 0 and L^2 >= 78/25, with
  // L^2 = h^2/9 + 8h^2/225 - (4h^2/45)√2: decided exactly by squaring A >= B√2 with A, B > 0.
  const Rational A = h * h / 9 + 8 * h * h / 225 - Rational(78, 25), B = 4 * h * h / 45;
  EXPECT_GT(h / 3, 0);
  EXPECT_TRUE(A > 0 && A * A >= 2 * B * B) << "h = " << to_string(h) << " is below rho";
  // ... and not much above: h < rho (1 + 1e-9), the same test for h' = h / (1 + 1e-9).
  const Rational h2 = h / (1 + Rational(1, 1000000000));
  const Rational A2 = h2 * h2 / 9 + 8 * h2 * h2 / 225 - Rational(78, 25), B2 = 4 * h2 * h2 / 45;
  EXPECT_FALSE(A2 > 0 && A2 * A2 >= 2 * B2 * B2) << "h = " << to_string(h) << " is loose";
}

TEST(MarginBox, GrowsWithMu) {
  for (const char* name : {"tetrahedron.off", "cuboctahedron.off", "paper-a-14.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = bundled(name);
    const std::vector<Combo> combos = combos_of(p, q(1, 4));  // theta-spanning at 1/4 ⇒ at every smaller mu
    ASSERT_FALSE(combos.empty());
    for (const Combo& c : combos) {
      const Box b1 = focus_cell_margin_box(p, c, q(1, 10)), b2 = focus_cell_margin_box(p, c, q(1, 5)),
                b3 = focus_cell_margin_box(p, c, q(1, 4));
      EXPECT_TRUE(contains(b2, b1) && b2 != b1);
      EXPECT_TRUE(contains(b3, b2) && b3 != b2);
    }
  }
}

// Every point sampled in a much larger cube that lies in all four union volumes of a combo (exact
// membership: every double is a rational) must lie in that combo's box. Half the points are uniform
// in the object's bounding cube scaled 20×, half in the guaranteed region scaled 2× (so that the
// shell just outside every box is sampled densely).
void expect_boxes_hold_sampled_cells(const Polyhedron& p, const Rational& mu, int samples, unsigned seed) {
  const std::vector<Combo> combos = combos_of(p, mu);
  ASSERT_FALSE(combos.empty());
  std::vector<std::optional<Box>> boxes;
  for (const Combo& c : combos) boxes.push_back(focus_cell_box(p, c, mu));
  std::vector<UnionVolume> volumes;
  for (std::size_t f = 0; f < p.faces.size(); ++f) volumes.emplace_back(p, f, mu);
  const Box region = guaranteed_sampling_region(p, combos, mu);
  const Box wide = paper_sampling_region(p, 20);
  const Box near{centre(region) + Rational(2) * (region.lo - centre(region)),
                 centre(region) + Rational(2) * (region.hi - centre(region))};
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  long hits = 0, hits_near_boundary = 0;
  for (int s = 0; s < samples; ++s) {
    const Box& in = s % 2 == 0 ? wide : near;
    const Vec3d lo = convert<double>(in.lo, [](const Rational& r) { return r.get_d(); });
    const Vec3d hi = convert<double>(in.hi, [](const Rational& r) { return r.get_d(); });
    const Vec3d x{lo.x + (hi.x - lo.x) * unit(engine), lo.y + (hi.y - lo.y) * unit(engine),
                  lo.z + (hi.z - lo.z) * unit(engine)};
    const Vec3q xq = convert<Rational>(x, rational_from_double);
    std::vector<bool> inside(p.faces.size());
    for (std::size_t f = 0; f < p.faces.size(); ++f) inside[f] = volumes[f].contains(x);
    for (std::size_t i = 0; i < combos.size(); ++i) {
      const Combo& c = combos[i];
      if (!(inside[c[0]] && inside[c[1]] && inside[c[2]] && inside[c[3]])) continue;
      ++hits;
      ASSERT_TRUE(boxes[i].has_value()) << "a point of a cell certified empty, combo " << i;
      ASSERT_TRUE(contains(*boxes[i], xq)) << "cell point outside its box, combo " << i << " at (" << x.x << ", "
                                           << x.y << ", " << x.z << ")";
      ASSERT_TRUE(contains(region, xq));
      // Within a tenth of the box's size of its boundary: the box is not absurdly loose there.
      const Vec3q margin = Rational(1, 10) * (boxes[i]->hi - boxes[i]->lo);
      if (!contains(Box{boxes[i]->lo + margin, boxes[i]->hi - margin}, xq)) ++hits_near_boundary;
    }
  }
  EXPECT_GT(hits, samples / 400) << "too few cell points sampled for the test to mean anything";
  EXPECT_GT(hits_near_boundary, 0);
}

TEST(FocusCellBox, HoldsEverySampledCellPointOfPlatonicSolids) {
  for (const char* name : {"tetrahedron.off", "octahedron.off", "cuboctahedron.off", "truncated-octahedron.off"}) {
    SCOPED_TRACE(name);
    expect_boxes_hold_sampled_cells(bundled(name), q(1, 5), 40000, 1);
  }
}

TEST(FocusCellBox, HoldsEverySampledCellPointOfPaperAndRandomObjects) {
  for (const char* name : {"paper-a-14.off", "random-20.off"}) {
    SCOPED_TRACE(name);
    expect_boxes_hold_sampled_cells(bundled(name), q(1, 5), 40000, 2);
  }
  SCOPED_TRACE("random-20.off at mu = 1/10");
  expect_boxes_hold_sampled_cells(bundled("random-20.off"), q(1, 10), 40000, 3);
}

// Each vertex of the regular tetrahedron lies on three faces and projects onto the centroid of the
// fourth, so it is a point of the focus cell: the box holds it. The cell lies in the margin box.
TEST(FocusCellBox, RegularTetrahedronHoldsItsVertices) {
  const Polyhedron tet = bundled("tetrahedron.off");
  const auto box = focus_cell_box(tet, {0, 1, 2, 3}, q(1, 5));
  ASSERT_TRUE(box);
  for (const Vec3q& x : tet.vertices) {
    for (std::size_t f = 0; f < 4; ++f) ASSERT_NE(UnionVolume(tet, f, q(1, 5)).locate(x), Location::outside);
    EXPECT_TRUE(contains(*box, x));
  }
  EXPECT_TRUE(contains(focus_cell_margin_box(tet, {0, 1, 2, 3}, q(1, 5)), *box));
}

TEST(FocusCellBox, LiesInTheMarginBox) {
  for (const char* name : {"cuboctahedron.off", "paper-a-14.off", "random-20.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = bundled(name);
    for (const Combo& c : combos_of(p, q(1, 5)))
      if (const auto box = focus_cell_box(p, c, q(1, 5))) {
        EXPECT_TRUE(contains(focus_cell_margin_box(p, c, q(1, 5)), *box));
      }
  }
}

TEST(GuaranteedRegion, TranslatesExactlyWithTheObject) {
  const Vec3q t = v(q(7, 3), q(-11), q(1, 9));
  for (const char* name : {"tetrahedron.off", "cuboctahedron.off", "paper-a-14.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = bundled(name), pt = translated(p, t);
    const std::vector<Combo> combos = combos_of(p, q(1, 5));
    for (const Combo& c : combos) {
      const auto a = focus_cell_box(p, c, q(1, 5)), b = focus_cell_box(pt, c, q(1, 5));
      ASSERT_EQ(a.has_value(), b.has_value());
      if (a) {
        EXPECT_EQ(*b, (Box{a->lo + t, a->hi + t}));
      }
      const Box m = focus_cell_margin_box(p, c, q(1, 5));
      EXPECT_EQ(focus_cell_margin_box(pt, c, q(1, 5)), (Box{m.lo + t, m.hi + t}));
    }
    const Box g = guaranteed_sampling_region(p, combos, q(1, 5));
    EXPECT_EQ(guaranteed_sampling_region(pt, combos, q(1, 5)), (Box{g.lo + t, g.hi + t}));
  }
}

TEST(GuaranteedRegion, IsTheHullOfTheCellBoxes) {
  const Polyhedron p = bundled("cuboctahedron.off");
  const std::vector<Combo> combos = combos_of(p, q(1, 5));
  const Box region = guaranteed_sampling_region(p, combos, q(1, 5));
  Vec3q lo = region.hi, hi = region.lo;
  for (const Combo& c : combos)
    if (const auto box = focus_cell_box(p, c, q(1, 5))) {
      EXPECT_TRUE(contains(region, *box));
      lo = {std::min(lo.x, box->lo.x), std::min(lo.y, box->lo.y), std::min(lo.z, box->lo.z)};
      hi = {std::max(hi.x, box->hi.x), std::max(hi.y, box->hi.y), std::max(hi.z, box->hi.z)};
    }
  EXPECT_EQ(region, (Box{lo, hi}));
  // No combo (the cube has none): the object's own bounding box.
  EXPECT_EQ(guaranteed_sampling_region(bundled("cube.off"), {}, q(1, 5)), bounding_box(bundled("cube.off")));
}

TEST(GuaranteedRegion, RefusesBadInput) {
  const Polyhedron tet = bundled("tetrahedron.off");
  EXPECT_THROW(focus_cell_box(tet, {0, 1, 2, 3}, q(0)), InputError);
  EXPECT_THROW(focus_cell_box(tet, {0, 1, 2, 4}, q(1, 5)), InputError);
  EXPECT_THROW(focus_cell_margin_box(tet, {0, 1, 2, 3}, q(1, 2)), InputError);  // sin theta > 1/3: no combo
  const Polyhedron cube = bundled("cube.off");
  EXPECT_THROW(guaranteed_sampling_region(cube, {{0, 1, 2, 3}}, q(1, 5)), InputError);  // not spanning
}

}  // namespace
}  // namespace regrasp
