// Algebraic points where quadrics meet: exact known intersections (rational and irrational), signs known
// by construction, and the real solution count of generic cones against an independent Newton solve.
#include "quadric/algebraic_points.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace regrasp;

namespace {

const Vec3q ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1}, origin{0, 0, 0};

// The point equals p: every coordinate difference has sign 0.
bool equals(const AlgebraicPoint& a, const Vec3q& p) {
  return a.sign(affine(ex, p)) == 0 && a.sign(affine(ey, p)) == 0 && a.sign(affine(ez, p)) == 0;
}

int count_equal(const std::vector<AlgebraicPoint>& points, const Vec3q& p) {
  int n = 0;
  for (const auto& a : points) n += equals(a, p);
  return n;
}

// x_i² − r (a plane pair x_i = ±√r).
Quadric square_minus(const Vec3q& axis, const Rational& r) { return product(affine(axis, origin), affine(axis, origin)) + Quadric{{}, {}, -r}; }

// The cone with apex v through v + d1, v + d2, v + d3: α u1u2 + β u1u3 + γ u2u3 with u_i the affine forms
// (d_j × d_k)·(x − v), each vanishing on two of the three generators.
Quadric cone_through(const Vec3q& v, const Vec3q& d1, const Vec3q& d2, const Vec3q& d3, const Rational& alpha,
                     const Rational& beta, const Rational& gamma) {
  const Quadric u1 = affine(cross(d2, d3), v), u2 = affine(cross(d3, d1), v), u3 = affine(cross(d1, d2), v);
  return alpha * product(u1, u2) + beta * product(u1, u3) + gamma * product(u2, u3);
}

}  // namespace

TEST(Intersect, ThreePlanePairsGiveTheEightCubeCorners) {
  // Every solution shares each coordinate with three others: the projections must be made generic.
  const auto points = intersect(square_minus(ex, 1), square_minus(ey, 1), square_minus(ez, 1));
  ASSERT_EQ(points.size(), 8u);
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) EXPECT_EQ(count_equal(points, Vec3q{sx, sy, sz}), 1) << sx << sy << sz;
}

TEST(Intersect, IrrationalCornersHaveThirtyCorrectDigits) {
  const auto points = intersect(square_minus(ex, 2), square_minus(ey, 3), square_minus(ez, 5));
  ASSERT_EQ(points.size(), 8u);
  const std::string r2 = "1.414213562373095048801688724210", r3 = "1.732050807568877293527446341506",
                    r5 = "2.236067977499789696409173668731";
  int found = 0;
  for (const auto& p : points) {
    const auto d = p.decimals(30);
    if (d[0] == r2 && d[1] == r3 && d[2] == r5) ++found;
    // Signs known by construction: x² = 2 exactly, x² > 1.99.
    EXPECT_EQ(p.sign(square_minus(ex, 2)), 0);
    EXPECT_EQ(p.sign(square_minus(ex, Rational(199, 100))), 1);
    EXPECT_EQ(p.sign(square_minus(ez, Rational(501, 100))), -1);
  }
  EXPECT_EQ(found, 1);
}

TEST(Intersect, ConesThroughChosenPointsContainThem) {
  const Vec3q p1{1, 2, 3}, p2{-2, 1, 1}, p3{3, -1, 2};
  const Vec3q apex[3] = {{0, 0, -5}, {7, 1, 0}, {-1, 6, 2}};
  const Rational coef[3][3] = {{1, 2, -3}, {-2, 5, 1}, {3, -1, 4}};
  std::vector<Quadric> cones;
  for (int i = 0; i < 3; ++i)
    cones.push_back(cone_through(apex[i], p1 - apex[i], p2 - apex[i], p3 - apex[i], coef[i][0], coef[i][1], coef[i][2]));
  for (const Quadric& q : cones) ASSERT_EQ(q(p1), 0);  // the construction itself
  const auto points = intersect(cones[0], cones[1], cones[2]);
  EXPECT_LE(points.size(), 8u);
  for (const Vec3q& p : {p1, p2, p3}) EXPECT_EQ(count_equal(points, p), 1);
  for (const auto& a : points) {
    EXPECT_LE(a.degree(), 8);
    for (const Quadric& q : cones) EXPECT_EQ(a.sign(q), 0);
  }
}

TEST(Intersect, ThreeConesWithOneApexMeetOnlyThere) {
  // Bezout's eight solutions all coincide at the apex.
  const Vec3q v{1, -2, 3};
  const Quadric c1 = cone_through(v, {1, 0, 1}, {0, 1, 1}, {1, 1, 3}, 1, 1, 1);
  const Quadric c2 = cone_through(v, {2, 1, 1}, {-1, 1, 2}, {1, -3, 1}, 1, -2, 1);
  const Quadric c3 = cone_through(v, {1, 1, -1}, {3, -1, 1}, {-1, 2, 5}, 2, 1, -1);
  const auto points = intersect(c1, c2, c3);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(equals(points[0], v));
}

TEST(Intersect, SurfacesSharingACurveAreRefused) {
  // x² + y² − z², xy and yz all contain the line (t, 0, t).
  const Quadric cone = square_minus(ex, 0) + square_minus(ey, 0) + Rational(-1) * square_minus(ez, 0);
  const Quadric xy = product(affine(ex, origin), affine(ey, origin));
  const Quadric yz = product(affine(ey, origin), affine(ez, origin));
  EXPECT_THROW(intersect(cone, xy, yz), PositiveDimensional);
  EXPECT_THROW(intersect(cone, cone, yz), PositiveDimensional);
  EXPECT_THROW(intersect(cone, origin, Vec3q{1, 0, 1}), PositiveDimensional);
}

TEST(IntersectLine, ConeMeetsLinesInKnownRationalAndIrrationalPoints) {
  const Quadric cone = square_minus(ex, 0) + square_minus(ey, 0) + Rational(-1) * square_minus(ez, 0);  // mu = 1
  const auto rational_points = intersect(cone, Vec3q{0, 0, 1}, ex);
  ASSERT_EQ(rational_points.size(), 2u);
  EXPECT_EQ(count_equal(rational_points, {1, 0, 1}) + count_equal(rational_points, {-1, 0, 1}), 2);

  const auto half_root2 = intersect(cone, Vec3q{0, 0, 1}, Vec3q{1, 1, 0});  // (±√2/2, ±√2/2, 1)
  ASSERT_EQ(half_root2.size(), 2u);
  int positive = 0;
  for (const auto& p : half_root2) {
    EXPECT_EQ(p.sign(cone), 0);
    EXPECT_EQ(p.sign(affine(Vec3q{1, -1, 0}, origin)), 0);                // x = y
    EXPECT_EQ(p.sign(square_minus(ex, Rational(1, 2))), 0);               // x² = 1/2
    if (p.sign(affine(ex, origin)) > 0) {
      ++positive;
      EXPECT_EQ(p.decimals(30)[0], "0.707106781186547524400844362105");
      // The 20-digit truncation of √2/2 is below it, the next 20-digit rational above.
      Rational below(Integer("70710678118654752440"), Integer("100000000000000000000"));
      below.canonicalize();
      const Rational above = below + Rational(1, Integer("100000000000000000000"));
      EXPECT_EQ(p.sign(affine(ex, {below, 0, 0})), 1);
      EXPECT_EQ(p.sign(affine(ex, {above, 0, 0})), -1);
    }
  }
  EXPECT_EQ(positive, 1);

  const auto root3 = intersect(cone, Vec3q{0, 1, 2}, ex);  // (±√3, 1, 2)
  ASSERT_EQ(root3.size(), 2u);
  std::vector<std::string> xs = {root3[0].decimals(30)[0], root3[1].decimals(30)[0]};
  std::sort(xs.begin(), xs.end());
  EXPECT_EQ(xs[0], "-1.732050807568877293527446341506");
  EXPECT_EQ(xs[1], "1.732050807568877293527446341506");
  EXPECT_TRUE(intersect(cone, Vec3q{5, 0, 1}, ey).empty());  // x = 5 > z: misses
}

TEST(CriticalPoints, ExtremesOfALinearFunctionOnCircles) {
  // Unit sphere ∩ plane z = 0: x + y is extreme at ±(√2/2, √2/2, 0).
  const Quadric sphere = square_minus(ex, 0) + square_minus(ey, 0) + square_minus(ez, 1);
  const auto on_circle = critical_points({1, 1, 0}, sphere, affine(ez, origin));
  ASSERT_EQ(on_circle.size(), 2u);
  for (const auto& p : on_circle) {
    EXPECT_EQ(p.sign(affine(Vec3q{1, -1, 0}, origin)), 0);
    EXPECT_EQ(p.sign(square_minus(ex, Rational(1, 2))), 0);
  }
  // Cone x²+y² = z² ∩ plane z = 1: 3x + 4y is extreme at ±(3/5, 4/5) at height 1.
  const Quadric cone = square_minus(ex, 0) + square_minus(ey, 0) + Rational(-1) * square_minus(ez, 0);
  const auto on_cone = critical_points({3, 4, 0}, cone, affine(ez, {0, 0, 1}));
  ASSERT_EQ(on_cone.size(), 2u);
  EXPECT_EQ(count_equal(on_cone, {Rational(3, 5), Rational(4, 5), 1}), 1);
  EXPECT_EQ(count_equal(on_cone, {Rational(-3, 5), Rational(-4, 5), 1}), 1);
}

TEST(CriticalPoints, ATangencyPointIsACandidateForEveryDirection) {
  // Q2 = (x−p)ᵀB(x−p) + g·(x−p) with g ∥ ∇Q1(p): tangent to the cone Q1 at p = (1, 0, 1). The two surfaces
  // touch there (the touching cells' case), so det(c, ∇Q1, ∇Q2) vanishes at p whatever c is.
  const Quadric cone = square_minus(ex, 0) + square_minus(ey, 0) + Rational(-1) * square_minus(ez, 0);
  const Vec3q p{1, 0, 1};
  Mat3q B = {{{1, 1, 0}, {1, 2, -1}, {0, -1, 3}}};
  const Quadric tangent = centred(B, p) + affine(Vec3q{1, 0, -1}, p);
  ASSERT_EQ(cone(p), 0);
  ASSERT_EQ(tangent(p), 0);
  for (const Vec3q& c : {Vec3q{3, 5, 7}, Vec3q{-2, 1, 4}, Vec3q{1, -6, 1}}) {
    const auto points = critical_points(c, cone, tangent);
    EXPECT_LE(points.size(), 8u);
    EXPECT_EQ(count_equal(points, p), 1);
  }
  // And p is a double point of the curve's section by a plane through it: a double root in elimination.
  EXPECT_EQ(count_equal(intersect(cone, tangent, affine(Vec3q{2, 3, -1}, p)), p), 1);
}

// ---- An independent numerical solve: Newton's method from a grid, then refined in 256-bit floats ---------

namespace {

template <class T> T num(const Rational& q);
template <> long double num<long double>(const Rational& q) { return q.get_d(); }
template <> mpf_class num<mpf_class>(const Rational& q) { return mpf_class(q, 256); }

template <class T>
T value(const Quadric& q, const T x[3]) {
  T r = num<T>(q.c);
  const Rational b[3] = {q.b.x, q.b.y, q.b.z};
  for (int i = 0; i < 3; ++i) {
    r += num<T>(b[i]) * x[i];
    for (int j = 0; j < 3; ++j) r += num<T>(q.A[i][j]) * x[i] * x[j];
  }
  return r;
}

// One Newton step on F = (q1, q2, q3) in number type T (Cramer's rule on the gradient rows).
template <class T>
bool newton_step(const std::vector<Quadric>& qs, T x[3]) {
  T F[3], J[3][3];
  for (int k = 0; k < 3; ++k) {
    const Quadric& q = qs[k];
    F[k] = value<T>(q, x);
    const Rational b[3] = {q.b.x, q.b.y, q.b.z};
    for (int i = 0; i < 3; ++i) {
      J[k][i] = num<T>(b[i]);
      for (int j = 0; j < 3; ++j) J[k][i] += num<T>(2 * q.A[i][j]) * x[j];
    }
  }
  auto det = [](T M[3][3]) -> T {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const T d = det(J);
  if (d == 0) return false;
  T step[3];
  for (int i = 0; i < 3; ++i) {
    T Mi[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Mi[r][c] = c == i ? T(-F[r]) : J[r][c];
    step[i] = det(Mi) / d;
  }
  for (int i = 0; i < 3; ++i) x[i] += step[i];
  return true;
}

}  // namespace

TEST(Intersect, GenericConesMatchAnIndependentNewtonSolve) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> small(-6, 6);
  auto rnd = [&] { return Vec3q{small(rng), small(rng), small(rng)}; };
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<Quadric> cones;
    for (int i = 0; i < 3; ++i) {
      const Vec3q v = rnd();
      cones.push_back(cone_through(v, rnd(), rnd(), rnd(), small(rng) | 1, small(rng) | 1, small(rng) | 1));
    }
    const auto points = intersect(cones[0], cones[1], cones[2]);
    EXPECT_LE(points.size(), 8u);

    // Numerical roots: Newton in long double from a 12³ grid, deduplicated, then refined at 256 bits.
    std::vector<std::array<long double, 3>> starts;
    for (int gx = 0; gx < 12; ++gx)
      for (int gy = 0; gy < 12; ++gy)
        for (int gz = 0; gz < 12; ++gz) {
          long double x[3] = {-30.0L + 5.3L * gx, -30.0L + 5.3L * gy, -30.0L + 5.3L * gz};
          bool ok = true;
          for (int it = 0; it < 60 && ok; ++it) ok = newton_step<long double>(cones, x);
          if (!ok || !std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) continue;
          bool known = false;
          for (const auto& s : starts)
            known = known || std::fabs(s[0] - x[0]) + std::fabs(s[1] - x[1]) + std::fabs(s[2] - x[2]) < 1e-6L;
          if (!known) starts.push_back({x[0], x[1], x[2]});
        }
    std::vector<std::array<mpf_class, 3>> roots;
    for (const auto& s : starts) {
      std::array<mpf_class, 3> y = {mpf_class(double(s[0]), 256), mpf_class(double(s[1]), 256),
                                    mpf_class(double(s[2]), 256)};
      bool ok = true;
      for (int it = 0; it < 12 && ok; ++it) ok = newton_step<mpf_class>(cones, y.data());
      mpf_class residual = 0;
      for (const Quadric& q : cones) residual += abs(value<mpf_class>(q, y.data()));
      // Converged: a simple root doubles its correct digits per step; 1e-40 is far below any
      // non-converged iterate here and far above 256-bit rounding.
      if (ok && residual < mpf_class("1e-40", 256)) roots.push_back(y);
    }
    ASSERT_EQ(points.size(), roots.size());
    for (const auto& r : roots) {
      int matches = 0;
      for (const auto& p : points) {
        const auto box = p.enclosure(30);
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
          const Rational ri(r[i]);
          // The Newton root carries > 60 correct digits; 1e-28 allows for the 30-digit enclosure only.
          inside = inside && ri > box[i].lower - Rational(1, Integer("10000000000000000000000000000")) &&
                   ri < box[i].upper + Rational(1, Integer("10000000000000000000000000000"));
        }
        matches += inside;
      }
      EXPECT_EQ(matches, 1);
    }
  }
}

namespace {

// Two algebraic points are equal: their values along the three axes agree exactly.
bool same(const AlgebraicPoint& a, const AlgebraicPoint& b) {
  return a.compare_along(ex, b) == 0 && a.compare_along(ey, b) == 0 && a.compare_along(ez, b) == 0;
}

}  // namespace

TEST(IntersectLinePair, KnownIrrationalPointsOnAPlane) {
  // Lines t(ex ± √2 ez) meet z = 1 at t = ±1/√2: (±√2/2, 0, 1).
  const auto points = intersect_line_pair(affine(ez, Vec3q{0, 0, 1}), origin, ex, ez, Rational(2));
  ASSERT_TRUE(points.has_value());
  ASSERT_EQ(points->size(), 2u);
  const std::string h = "0.707106781186547524400844362105";
  int found = 0;
  for (const auto& p : *points) {
    const auto d = p.decimals(30);
    found += (d[0] == h || d[0] == "-" + h) && d[1] == "0.000000000000000000000000000000" &&
             d[2] == "1.000000000000000000000000000000";
  }
  EXPECT_EQ(found, 2);
  // The lines lie on the cone x² = z²/2 + ... : y = 0 plane contains both lines.
  EXPECT_THROW(intersect_line_pair(affine(ey, origin), origin, ex, ez, Rational(2)), PositiveDimensional);
}

TEST(IntersectLinePair, AgreesWithTheThreeSurfaceSolveOnConeGenerators) {
  // The generator lines of a cone |N|²|y|² = (1+mu²)(y·N)² in the plane through its axis perpendicular to
  // e are v + t(mu N×e ± |e| N): the closed form must find exactly the points of intersect(cone, plane, q).
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> small(-5, 5);
  auto rnd = [&] { return Vec3q{small(rng), small(rng), small(rng)}; };
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Vec3q v = rnd(), N = rnd(), e0 = rnd();
    const Vec3q e = cross(N, e0);  // e ⊥ N
    if (N == Vec3q{} || e == Vec3q{}) continue;
    const Rational mu(1, 5 + trial % 3);
    Mat3q A{};
    const Rational nn = dot(N, N), k = 1 + mu * mu;
    const Rational Ns[3] = {N.x, N.y, N.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = (i == j ? nn : Rational(0)) - k * Ns[i] * Ns[j];
    const Quadric cone = centred(A, v), plane = affine(e, v);
    // q: another cone through v (trial odd: a shared apex), or a random quadric through a point of a line.
    Quadric q = trial % 2 ? cone_through(v, rnd(), rnd(), rnd(), 1, small(rng) | 1, 2)
                          : cone_through(rnd(), rnd(), rnd(), rnd(), small(rng) | 1, 1, small(rng) | 1);
    const auto closed = intersect_line_pair(q, v, mu * cross(N, e), N, dot(e, e));
    if (!closed) continue;
    const auto general = intersect(cone, plane, q);
    ASSERT_EQ(closed->size(), general.size());
    for (const auto& p : *closed) {
      int matches = 0;
      for (const auto& g : general) matches += same(p, g);
      EXPECT_EQ(matches, 1);
      EXPECT_EQ(p.sign(cone), 0);
      EXPECT_EQ(p.sign(plane), 0);
      EXPECT_EQ(p.sign(q), 0);
    }
    ++compared;
  }
  EXPECT_GE(compared, 8);
}
