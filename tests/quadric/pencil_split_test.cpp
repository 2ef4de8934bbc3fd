// Plane pairs in the pencil of two quadrics (quadric/pencil_split.h) and rational roots, against answers
// derived by hand: two mirrored congruent cones of the regular octahedron, plane pairs that do and do
// not split over Q, cones in general position, and polynomials with known rational roots.
#include "quadric/algebraic_points.h"
#include "quadric/pencil_split.h"

#include <gtest/gtest.h>

#include <vector>

namespace {
using namespace regrasp;

Quadric plane(int a, int b, int c, const Rational& d) {
  return Quadric{Mat3q{}, Vec3q{Rational(a), Rational(b), Rational(c)}, d};
}
bool same_plane(const Quadric& l1, const Quadric& l2) {
  const Rational a[4] = {l1.b.x, l1.b.y, l1.b.z, l1.c}, b[4] = {l2.b.x, l2.b.y, l2.b.z, l2.c};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (a[i] * b[j] != a[j] * b[i]) return false;
  return l1.is_affine() && l2.is_affine();
}
// The cone |N|²|x − v|² − (1 + mu²)((x − v)·N)² of a face with internal normal N at its corner v.
Quadric cone(const Vec3q& v, const Vec3q& n, const Rational& mu) {
  Mat3q a{};
  const Rational ns[3] = {n.x, n.y, n.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = (i == j ? dot(n, n) : Rational(0)) - (1 + mu * mu) * ns[i] * ns[j];
  return centred(a, v);
}

// Octahedron faces {(0,0,1), (0,1,0), (−1,0,0)} (internal normal (1,−1,−1)) and {(0,0,−1), (0,1,0), (1,0,0)}
// ((−1,−1,1)), mu = 1/5: the cones at (0,0,1) and (1,0,0) are mirror images in x = z, and by hand
// q1 − q2 = 6(x − z) − (104/25)(x − z)(1 − y) = (104/25)(x − z)(y + 23/52).
TEST(PencilSplit, MirroredOctahedronConesMeetInTwoPlanes) {
  const Rational mu(1, 5);
  const Quadric q1 = cone({0, 0, 1}, {1, -1, -1}, mu), q2 = cone({1, 0, 0}, {-1, -1, 1}, mu);
  const auto s = pencil_split(q1, q2);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->planes.size(), 2u);
  ASSERT_TRUE(s->lambda);
  EXPECT_EQ(*s->lambda, 1);
  const Quadric mirror = plane(1, 0, -1, 0), level = plane(0, 1, 0, Rational(23, 52));
  EXPECT_TRUE((same_plane(s->planes[0], mirror) && same_plane(s->planes[1], level)) ||
              (same_plane(s->planes[1], mirror) && same_plane(s->planes[0], level)));
  EXPECT_EQ(product(s->planes[0], s->planes[1]), q1 + Rational(-1) * q2);
}

// A quadric that is itself a rational plane pair splits with the other one as residual.
TEST(PencilSplit, APlanePairIsItsOwnSplit) {
  const Quadric pair = product(plane(1, 2, 0, 1), plane(0, 1, -3, Rational(1, 2)));
  const auto f = split_planes(pair);
  ASSERT_TRUE(f);
  EXPECT_EQ(product((*f)[0], (*f)[1]), pair);
  EXPECT_TRUE(same_plane((*f)[0], plane(1, 2, 0, 1)) || same_plane((*f)[1], plane(1, 2, 0, 1)));
  const Quadric c = cone({0, 0, 0}, {0, 0, 1}, Rational(1, 3));
  const auto s = pencil_split(c, pair);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->residual, 0u);
  EXPECT_FALSE(s->lambda);
  EXPECT_EQ(s->planes.size(), 2u);
  // A double plane: one plane.
  const auto d = split_planes(product(plane(1, 1, 1, 2), plane(2, 2, 2, 4)));
  ASSERT_TRUE(d);
  EXPECT_TRUE(same_plane((*d)[0], (*d)[1]));
}

// x² − 2y² and x² + y² have rank 2 but no real rational planes; a cone has rank 3.
TEST(PencilSplit, IrrationalComplexAndNonDegenerateDoNotSplit) {
  Quadric irrational, complex;
  irrational.A[0][0] = 1;
  irrational.A[1][1] = -2;
  complex.A[0][0] = 1;
  complex.A[1][1] = 1;
  EXPECT_FALSE(split_planes(irrational));
  EXPECT_FALSE(split_planes(complex));
  EXPECT_FALSE(split_planes(cone({1, 2, 3}, {1, 1, 0}, Rational(1, 5))));
  Quadric four = irrational;  // x² − 4y² = (x − 2y)(x + 2y)
  four.A[1][1] = -4;
  const auto f = split_planes(four);
  ASSERT_TRUE(f);
  EXPECT_EQ(product((*f)[0], (*f)[1]), four);
}

// Two cones of different half-angles with unrelated axes and apexes: their quartic curve lies in no plane.
TEST(PencilSplit, ConesInGeneralPositionDoNotSplit) {
  EXPECT_FALSE(pencil_split(cone({0, 0, 0}, {1, 2, 2}, Rational(1, 5)), cone({3, -1, 2}, {0, 3, 4}, Rational(2, 7))));
}

TEST(RationalRoots, KnownRoots) {
  // (t − 1/2)(t + 3)(t² − 2) = t⁴ + (5/2)t³ − (7/2)t² − 5t + 3
  const std::vector<Rational> f = {Rational(3), Rational(-5), Rational(-7, 2), Rational(5, 2), Rational(1)};
  EXPECT_EQ(rational_roots(f), (std::vector<Rational>{Rational(-3), Rational(1, 2)}));
  // 12 (t − 2/3)² (t + 1/4) = 12t³ − 13t² + (4/3)t + 4/3: a double root counts once
  EXPECT_EQ(rational_roots({Rational(4, 3), Rational(4, 3), Rational(-13), Rational(12)}),
            (std::vector<Rational>{Rational(-1, 4), Rational(2, 3)}));
  EXPECT_TRUE(rational_roots({Rational(1), Rational(0), Rational(1)}).empty());  // t² + 1
  EXPECT_TRUE(rational_roots({Rational(5)}).empty());
}

}  // namespace
