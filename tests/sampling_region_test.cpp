// Sampling regions: the bounding box and the paper's 4× cube on hand-computed objects.
#include "core/sampling_region.h"

#include "core/input_error.h"

#include <gtest/gtest.h>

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
  Polyhedron p = corner_tetrahedron(q(3), q(1, 2), q(5, 3));
  const Box before = paper_sampling_region(p);
  const Vec3q t = v(q(7, 3), q(-11), q(1, 9));
  for (Vec3q& x : p.vertices) x = x + t;
  EXPECT_EQ(paper_sampling_region(p), (Box{before.lo + t, before.hi + t}));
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

}  // namespace
}  // namespace regrasp
