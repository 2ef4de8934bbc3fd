// Union volume membership (exact and filtered) and the independent contact region, checked against
// facts known independently: hand-constructed boundary points of the 3-4-5 triangle (mu = 3/4 makes
// the cones and strips rational), rotation invariance, a brute-force grid over the face, and the exact
// test behind every filtered answer.
#include "core/contact_region.h"
#include "core/errors.h"
#include "core/make_polyhedron.h"
#include "core/random_polyhedron.h"
#include "core/rigid_motion.h"
#include "core/union_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using regrasp::Location;
using regrasp::Polyhedron;
using regrasp::Rational;
using regrasp::Side;
using regrasp::UnionVolume;
using regrasp::Vec3d;
using regrasp::Vec3q;

Rational q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

Vec3q vq(const Rational& x, const Rational& y, const Rational& z) { return {x, y, z}; }
Vec3q exact(const Vec3d& x) {
  return {regrasp::rational_from_double(x.x), regrasp::rational_from_double(x.y), regrasp::rational_from_double(x.z)};
}
Vec3d to_double(const Vec3q& x) { return {x.x.get_d(), x.y.get_d(), x.z.get_d()}; }

// Tetrahedron whose face 0 is the 3-4-5 triangle T = (0,0,0), (0,3,0), (4,0,0) in z = 0, object above:
// internal normal (0,0,1).
Polyhedron tetra345() {
  return regrasp::make_polyhedron({vq(0, 0, 0), vq(0, 3, 0), vq(4, 0, 0), vq(1, 1, 5)},
                                  {{0, 1, 2}, {1, 0, 3}, {2, 1, 3}, {0, 2, 3}}, "tetra345");
}

// Any tetrahedron, its facets ordered counter-clockwise seen from outside.
Polyhedron tetrahedron(const Vec3q& a, const Vec3q& b, const Vec3q& c, const Vec3q& d, const std::string& name) {
  const bool positive = sgn(Rational(regrasp::determinant(b - a, c - a, d - a))) > 0;
  std::vector<std::vector<std::size_t>> facets = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
  if (positive)
    for (auto& f : facets) std::reverse(f.begin(), f.end());
  return regrasp::make_polyhedron({a, b, c, d}, facets, name);
}

// The box [lo, hi]^3, quadrilateral faces.
Polyhedron box(const Rational& lo, const Rational& hi) {
  std::vector<Vec3q> v;
  for (int i = 0; i < 8; ++i) v.push_back(vq(i & 1 ? hi : lo, i & 2 ? hi : lo, i & 4 ? hi : lo));
  return regrasp::make_polyhedron(v, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}},
                                  "box");
}

// A prism over an octagon inscribed in the unit circle (rational points), height [-1/3, 2/7].
Polyhedron octagonal_prism() {
  const std::array<std::array<long, 3>, 8> ring = {
      {{5, 0, 5}, {3, 4, 5}, {0, 5, 5}, {-4, 3, 5}, {-5, 0, 5}, {-3, -4, 5}, {0, -5, 5}, {4, -3, 5}}};
  std::vector<Vec3q> v;
  for (const Rational& z : {q(-1, 3), q(2, 7)})
    for (const auto& p : ring) v.push_back(vq(q(p[0], p[2]), q(p[1], p[2]), z));
  std::vector<std::vector<std::size_t>> facets = {{7, 6, 5, 4, 3, 2, 1, 0}, {8, 9, 10, 11, 12, 13, 14, 15}};
  for (std::size_t i = 0; i < 8; ++i) facets.push_back({i, (i + 1) % 8, 8 + (i + 1) % 8, 8 + i});
  return regrasp::make_polyhedron(v, facets, "octagonal prism");
}

// Hand-written geometry of the 3-4-5 triangle: unit outward in-plane normals of its edges
// (0,0)-(0,3), (0,3)-(4,0), (4,0)-(0,0) and unit directions strictly inside each corner's wedge.
const Vec3q kEdgeStart[3] = {vq(0, 0, 0), vq(0, 3, 0), vq(4, 0, 0)};
const Vec3q kEdgeEnd[3] = {vq(0, 3, 0), vq(4, 0, 0), vq(0, 0, 0)};
const Vec3q kEdgeOut[3] = {vq(-1, 0, 0), vq(q(3, 5), q(4, 5), 0), vq(0, -1, 0)};
const Vec3q kWedgeDir[3] = {vq(q(-3, 5), q(-4, 5), 0), vq(0, 1, 0), vq(1, 0, 0)};
const Vec3q kUp = vq(0, 0, 1);

// The point at height h whose cone meets the plane in a disk touching edge i at its point at lam.
Vec3q on_strip(int i, const Rational& lam, const Rational& mu, const Rational& h) {
  const Vec3q foot = kEdgeStart[i] + lam * (kEdgeEnd[i] - kEdgeStart[i]);
  return foot + Rational(mu * abs(h)) * kEdgeOut[i] + h * kUp;
}
// The point at height h on the cone of corner i, above the corner's wedge.
Vec3q on_cone(int i, const Rational& mu, const Rational& h) {
  return kEdgeStart[i] + Rational(mu * abs(h)) * kWedgeDir[i] + h * kUp;
}

struct Boundary {
  Vec3q x;
  Vec3q out;  // a direction leaving U at x
  std::string what;
};

std::vector<Boundary> boundary_points(const Rational& mu) {
  std::vector<Boundary> b;
  for (const Rational& h : {q(4), q(-4), q(1, 1000), q(-7, 3), q(1000000)})
    for (int i = 0; i < 3; ++i) {
      for (const Rational& lam : {q(1, 2), q(1, 7), q(99, 100)})
        b.push_back({on_strip(i, lam, mu, h), kEdgeOut[i], "strip " + std::to_string(i) + " h=" + regrasp::to_string(h)});
      b.push_back({on_cone(i, mu, h), kWedgeDir[i], "cone " + std::to_string(i) + " h=" + regrasp::to_string(h)});
    }
  return b;
}

TEST(UnionVolume, StripsAndConesOfTheTriangleAreBoundary) {
  const Polyhedron p = tetra345();
  ASSERT_EQ(p.faces[0].normal, kUp);
  const Rational mu = q(3, 4);
  const UnionVolume u(p, 0, mu);
  const Rational d = q(1, 1000000000);
  for (const Boundary& b : boundary_points(mu)) {
    SCOPED_TRACE(b.what);
    const Side side = sgn(b.x.z) > 0 ? Side::above : Side::below;
    const Side other = sgn(b.x.z) > 0 ? Side::below : Side::above;
    EXPECT_EQ(u.locate(b.x), Location::boundary);
    EXPECT_EQ(u.locate(b.x, side), Location::boundary);
    EXPECT_EQ(u.locate(b.x, other), Location::outside);
    EXPECT_EQ(u.locate(b.x + d * b.out), Location::outside);
    EXPECT_EQ(u.locate(b.x - d * b.out), Location::inside);
    const Vec3q higher = b.x + Rational(d * sgn(b.x.z)) * kUp;  // |h| grows: the disk grows
    EXPECT_EQ(u.locate(higher), Location::inside);
    EXPECT_EQ(u.locate(b.x - Rational(d * sgn(b.x.z)) * kUp), Location::outside);
    EXPECT_EQ(u.locate(higher, side), Location::inside);
  }
}

TEST(UnionVolume, AboveTheFaceIsInsideAtEveryHeight) {
  const UnionVolume u(tetra345(), 0, q(1, 5));
  for (const Vec3q& foot : {vq(1, 1, 0), vq(q(1, 1000), q(1, 1000), 0), vq(q(39, 10), q(1, 100), 0)})
    for (const Rational& h : {q(1, 1000000), q(1), q(123456789)}) {
      SCOPED_TRACE(regrasp::to_string(h));
      EXPECT_EQ(u.locate(foot + h * kUp), Location::inside);
      EXPECT_EQ(u.locate(foot + h * kUp, Side::above), Location::inside);
      EXPECT_EQ(u.locate(foot + h * kUp, Side::below), Location::outside);
      EXPECT_EQ(u.locate(foot - h * kUp), Location::inside);
      EXPECT_EQ(u.locate(foot - h * kUp, Side::below), Location::inside);
      EXPECT_EQ(u.locate(foot - h * kUp, Side::above), Location::outside);
    }
}

TEST(UnionVolume, OnThePlaneOnlyTheFaceIsInside) {
  const UnionVolume u(tetra345(), 0, q(1, 5));
  // Relative interior of F: interior of U, boundary of each half P±.
  EXPECT_EQ(u.locate(vq(1, 1, 0)), Location::inside);
  EXPECT_EQ(u.locate(vq(1, 1, 0), Side::above), Location::boundary);
  EXPECT_EQ(u.locate(vq(1, 1, 0), Side::below), Location::boundary);
  // F's rim: boundary of everything.
  for (const Vec3q& x : {vq(0, 0, 0), vq(2, 0, 0), vq(0, 1, 0), vq(2, q(3, 2), 0), vq(4, 0, 0)}) {
    EXPECT_EQ(u.locate(x), Location::boundary);
    EXPECT_EQ(u.locate(x, Side::above), Location::boundary);
    EXPECT_EQ(u.locate(x, Side::below), Location::boundary);
  }
  // The plane outside F: outside, however close.
  for (const Vec3q& x : {vq(5, 5, 0), vq(q(-1, 1000000), 1, 0), vq(2, q(-1, 1000000), 0), vq(-1, -1, 0),
                         vq(2, q(3, 2) + q(1, 1000000), 0)}) {
    EXPECT_EQ(u.locate(x), Location::outside);
    EXPECT_EQ(u.locate(x, Side::above), Location::outside);
    EXPECT_EQ(u.locate(x, Side::below), Location::outside);
  }
}

TEST(UnionVolume, FrictionlessIsThePrism) {
  const UnionVolume u(tetra345(), 0, q(0));
  EXPECT_EQ(u.locate(vq(1, 1, 100)), Location::inside);
  EXPECT_EQ(u.locate(vq(2, 0, -100)), Location::boundary);
  EXPECT_EQ(u.locate(vq(0, 0, 3)), Location::boundary);
  EXPECT_EQ(u.locate(vq(2, q(-1, 1000), 100)), Location::outside);
  EXPECT_TRUE(u.contains({1, 1, 1e9}));
  EXPECT_FALSE(u.contains({2, -1e-9, 1}));
}

TEST(UnionVolume, BadInputIsRefused) {
  EXPECT_THROW(UnionVolume(tetra345(), 0, q(-1, 5)), regrasp::InputError);
  Polyhedron flipped = tetra345();
  flipped.faces[0].normal = -flipped.faces[0].normal;
  EXPECT_THROW(UnionVolume(flipped, 0, q(1, 5)), regrasp::InputError);
}

// U = P+ ∪ P-, P+ ∩ P- = F (on the plane, in the closed polygon).
TEST(UnionVolume, HalvesMakeTheWhole) {
  const Polyhedron p = tetrahedron(vq(0, 0, 0), vq(7, 1, 2), vq(2, 9, 1), vq(1, 3, 8), "generic");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long> coord(-40, 40);
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const UnionVolume u(p, f, q(1, 4));
    for (int n = 0; n < 400; ++n) {
      Vec3q x = vq(q(coord(rng), 4), q(coord(rng), 4), q(coord(rng), 4));
      if (n % 4 == 0) x = regrasp::nearest_contact_point(u, x);  // on the face: both halves meet there
      SCOPED_TRACE(regrasp::to_string(x.x) + " " + regrasp::to_string(x.y) + " " + regrasp::to_string(x.z));
      const bool in_u = u.locate(x) != Location::outside;
      const bool above = u.locate(x, Side::above) != Location::outside;
      const bool below = u.locate(x, Side::below) != Location::outside;
      EXPECT_EQ(in_u, above || below);
      const bool on_face = sgn(regrasp::scaled_height(u.polygon(), x)) == 0 && regrasp::nearest_contact_point(u, x) == x;
      EXPECT_EQ(above && below, on_face);
    }
  }
}

// Exact rational rotations and translations move U with the face.
TEST(UnionVolume, InvariantUnderRotation) {
  const Rational mu = q(3, 4);
  std::vector<Vec3q> points;
  for (const Boundary& b : boundary_points(mu)) {
    points.push_back(b.x);
    points.push_back(b.x + q(1, 1000) * b.out);
    points.push_back(b.x - q(1, 1000) * b.out);
  }
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<long> coord(-300, 300);
  for (int n = 0; n < 300; ++n) points.push_back(vq(q(coord(rng), 30), q(coord(rng), 30), q(coord(rng), 30)));
  std::vector<regrasp::RigidMotion> motions;
  for (const auto& quaternion : std::vector<std::array<long, 4>>{{1, 2, 3, 4}, {2, -1, 1, 5}, {7, 1, -3, 2}})
    motions.push_back({regrasp::quaternion_rotation(quaternion[0], quaternion[1], quaternion[2], quaternion[3]),
                       vq(q(1, 3), q(-5, 7), q(11, 2))});
  for (int n = 0; n < 3; ++n) motions.push_back(regrasp::random_rigid_motion(rng));
  for (const Polyhedron& p : {tetra345(), tetrahedron(vq(0, 0, 0), vq(7, 1, 2), vq(2, 9, 1), vq(1, 3, 8), "generic")})
  for (const regrasp::RigidMotion& m : motions) {
    const Polyhedron pr = regrasp::moved(p, m);
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      const UnionVolume u(p, f, mu), ur(pr, f, mu);
      for (const Vec3q& x : points) {
        SCOPED_TRACE(std::to_string(f) + ": " + regrasp::to_string(x.x) + " " + regrasp::to_string(x.y) + " " +
                     regrasp::to_string(x.z));
        const Vec3q y = regrasp::apply(m, x);
        EXPECT_EQ(u.locate(x), ur.locate(y));
        EXPECT_EQ(u.locate(x, Side::above), ur.locate(y, Side::above));
        EXPECT_EQ(regrasp::apply(m, regrasp::nearest_contact_point(u, x)), regrasp::nearest_contact_point(ur, y));
      }
    }
  }
}

// In the test's own terms: y in the closed triangle abc with the plane's normal n, and x in y's double cone.
bool in_triangle(const Vec3q& y, const Vec3q& a, const Vec3q& b, const Vec3q& c, const Vec3q& n) {
  if (sgn(Rational(dot(y - a, n))) != 0) return false;
  const Vec3q corners[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const Rational side = dot(cross(corners[(i + 1) % 3] - corners[i], y - corners[i]), n);
    if (sgn(side) > 0) return false;  // the vertices turn clockwise about the internal normal
  }
  return true;
}
bool in_cone(const Vec3q& x, const Vec3q& y, const Vec3q& n, const Rational& mu) {
  const Rational h = dot(x - y, n);
  return squared_length(x - y) * squared_length(n) <= (1 + mu * mu) * h * h;
}

// Brute force on a grid of the face: a grid point whose double cone holds x proves x in U; for x in U
// the nearest contact point lies in R(x) and no grid point is nearer.
TEST(UnionVolume, GridOnTheFaceAgrees) {
  const Rational mu = q(1, 3);
  for (const Polyhedron& p : {tetra345(), tetrahedron(vq(0, 0, 0), vq(7, 1, 2), vq(2, 9, 1), vq(1, 3, 8), "generic")}) {
    const UnionVolume u(p, 0, mu);
    const Vec3q a = p.vertices[p.faces[0].vertices[0]], b = p.vertices[p.faces[0].vertices[1]],
                c = p.vertices[p.faces[0].vertices[2]];
    const Vec3q n = p.faces[0].normal;
    const int steps = 24;
    std::vector<Vec3q> grid;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) grid.push_back(a + q(i, steps) * (b - a) + q(j, steps) * (c - a));
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<long> coord(-160, 160);
    int proved_by_grid = 0, inside = 0, outside = 0;
    for (int k = 0; k < 600; ++k) {
      const Vec3q x = vq(q(coord(rng), 20), q(coord(rng), 20), q(coord(rng), 20));
      SCOPED_TRACE(regrasp::to_string(x.x) + " " + regrasp::to_string(x.y) + " " + regrasp::to_string(x.z));
      const bool in_u = u.locate(x) != Location::outside;
      const bool grid_hit = std::any_of(grid.begin(), grid.end(), [&](const Vec3q& y) { return in_cone(x, y, n, mu); });
      if (grid_hit) {
        ++proved_by_grid;
        EXPECT_TRUE(in_u);
      }
      const Vec3q nearest = regrasp::nearest_contact_point(u, x);
      EXPECT_TRUE(in_triangle(nearest, a, b, c, n));
      for (const Vec3q& y : grid) EXPECT_LE(squared_length(nearest - x), squared_length(y - x));
      EXPECT_EQ(in_cone(x, nearest, n, mu), in_u);
      EXPECT_EQ(regrasp::in_contact_region(u, x, nearest), in_u);
      (in_u ? inside : outside)++;
    }
    EXPECT_GT(proved_by_grid, 20);
    EXPECT_GT(inside, 40);
    EXPECT_GT(outside, 40);
  }
}

TEST(ContactRegion, PointsOffThePlaneOrTheFaceAreNotInIt) {
  const UnionVolume u(tetra345(), 0, q(3, 4));
  const Vec3q x = vq(1, 1, 4);  // disk of radius 3 about (1,1): covers T's corner (0,0) but not (4,0)
  EXPECT_TRUE(regrasp::in_contact_region(u, x, vq(0, 0, 0)));
  EXPECT_TRUE(regrasp::in_contact_region(u, x, vq(1, 1, 0)));
  EXPECT_FALSE(regrasp::in_contact_region(u, x, vq(4, 0, 0)));
  EXPECT_FALSE(regrasp::in_contact_region(u, x, vq(1, 1, q(1, 1000))));  // off the plane
  EXPECT_FALSE(regrasp::in_contact_region(u, x, vq(-1, 1, 0)));          // in the disk, not in F
  // The disk of a point on a vertex cone touches F at that vertex only.
  const Vec3q c = on_cone(1, q(3, 4), q(4));
  EXPECT_TRUE(regrasp::in_contact_region(u, c, kEdgeStart[1]));
  EXPECT_FALSE(regrasp::in_contact_region(u, c, kEdgeStart[1] + q(1, 1000) * (kEdgeEnd[1] - kEdgeStart[1])));
  EXPECT_EQ(regrasp::nearest_contact_point(u, c), kEdgeStart[1]);
}

// ---- The filtered hot path: every answer must be the exact one. ----

std::vector<Polyhedron> test_objects() {
  return {tetra345(), tetrahedron(vq(0, 0, 0), vq(7, 1, 2), vq(2, 9, 1), vq(1, 3, 8), "generic"),
          box(q(1, 10), q(13, 10)), octagonal_prism(),
          regrasp::moved(octagonal_prism(), {regrasp::quaternion_rotation(1, 2, 3, 4), vq(q(100, 3), q(-1, 7), q(5, 11))}),
          regrasp::random_convex_polyhedron(5, 23)};
}

// Uniform points in the cube of 4x the bounding box about its centre (the paper's sampling region).
std::vector<Vec3d> sample_points(const Polyhedron& p, std::size_t n, std::mt19937_64& rng) {
  Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3q& v : p.vertices) {
    const Vec3d d = to_double(v);
    lo = {std::min(lo.x, d.x), std::min(lo.y, d.y), std::min(lo.z, d.z)};
    hi = {std::max(hi.x, d.x), std::max(hi.y, d.y), std::max(hi.z, d.z)};
  }
  const double side = 4 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  std::vector<Vec3d> x(n);
  for (Vec3d& y : x)
    y = {(lo.x + hi.x) / 2 + side * unit(rng), (lo.y + hi.y) / 2 + side * unit(rng), (lo.z + hi.z) / 2 + side * unit(rng)};
  return x;
}

bool exactly_in(const UnionVolume& u, const Vec3d& x) { return u.locate(exact(x)) != Location::outside; }

TEST(UnionVolumeFilter, AgreesWithTheExactTestOnRandomPoints) {
  std::mt19937_64 rng(2026);
  std::size_t tested = 0, inside = 0;
  for (const Polyhedron& p : test_objects())
    for (const Rational& mu : {q(1, 5), q(1, 20)})
      for (std::size_t f = 0; f < p.faces.size(); ++f) {
        const UnionVolume u(p, f, mu);
        for (const Vec3d& x : sample_points(p, 7000, rng)) {
          const bool fast = u.contains(x);
          if (fast != exactly_in(u, x)) ADD_FAILURE() << "face " << f << " at " << x.x << " " << x.y << " " << x.z;
          inside += fast;
          ++tested;
        }
      }
  EXPECT_GT(tested, 1000000u);
  EXPECT_GT(inside, tested / 50);  // the sample reaches into U, not only its far outside
}

// The next double from v towards +/- infinity in each coordinate: the 26 neighbours of x plus x.
std::vector<Vec3d> ulp_neighbours(const Vec3d& x) {
  std::vector<Vec3d> n;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        auto step = [](double v, int s) { return s == 0 ? v : std::nextafter(v, s * HUGE_VAL); };
        n.push_back({step(x.x, i), step(x.y, j), step(x.z, k)});
      }
  return n;
}

// Boundary points with double coordinates (mu = 3/4, heights 20·2^e) and their ulp neighbours: the
// filter must defer every exact boundary point, and the exact test behind it must settle them all.
TEST(UnionVolumeFilter, ExactBoundaryPointsGoToTheExactTest) {
  const UnionVolume u(tetra345(), 0, q(3, 4));
  std::size_t deferred = 0, tested = 0;
  for (int e = -30; e <= 30; e += 3)
    for (const int sign : {1, -1}) {
      Rational h = q(20 * sign);
      const Rational power = Rational(regrasp::Integer(1) << std::abs(e));
      h = e >= 0 ? Rational(h * power) : Rational(h / power);
      std::vector<Vec3q> on = {on_cone(0, q(3, 4), h), on_cone(1, q(3, 4), h), on_cone(2, q(3, 4), h),
                               on_strip(0, q(1, 2), q(3, 4), h), on_strip(1, q(1, 2), q(3, 4), h),
                               on_strip(2, q(1, 2), q(3, 4), h)};
      for (const Vec3q& b : on) {
        const Vec3d xd = to_double(b);
        ASSERT_EQ(exact(xd), b);  // the construction is dyadic: exactly a double point
        SCOPED_TRACE(std::to_string(xd.x) + " " + std::to_string(xd.y) + " " + std::to_string(xd.z));
        EXPECT_EQ(u.filter()(xd), regrasp::FilterVerdict::uncertain);
        for (const Vec3d& x : ulp_neighbours(xd)) {
          deferred += u.filter()(x) == regrasp::FilterVerdict::uncertain;
          ++tested;
          EXPECT_EQ(u.contains(x), exactly_in(u, x));
        }
      }
    }
  EXPECT_GT(deferred, tested / 2);  // one ulp from the boundary is within every certified bound
}

// Points on generic boundaries (irrational |N|, cone sectors, strips, far and near), found by
// bisecting in doubles between an exact inside and an exact outside point, with their neighbours.
TEST(UnionVolumeFilter, AgreesNextToGenericBoundaries) {
  std::mt19937_64 rng(99);
  std::size_t deferred = 0, tested = 0;
  for (const Polyhedron& p : test_objects())
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      const UnionVolume u(p, f, q(1, 5));
      const std::vector<Vec3d> x = sample_points(p, 400, rng);
      for (std::size_t i = 0; i + 1 < x.size(); i += 2) {
        Vec3d in = x[i], out = x[i + 1];
        bool a = exactly_in(u, in), b = exactly_in(u, out);
        if (a == b) continue;
        if (!a) std::swap(in, out);
        for (int it = 0; it < 80; ++it) {
          const Vec3d mid{(in.x + out.x) / 2, (in.y + out.y) / 2, (in.z + out.z) / 2};
          if ((mid.x == in.x && mid.y == in.y && mid.z == in.z) || (mid.x == out.x && mid.y == out.y && mid.z == out.z))
            break;
          (exactly_in(u, mid) ? in : out) = mid;
        }
        for (const Vec3d& y : {in, out}) {
          const auto v = u.filter()(y);
          deferred += v == regrasp::FilterVerdict::uncertain;
          ++tested;
          if (v != regrasp::FilterVerdict::uncertain) {
            EXPECT_EQ(v == regrasp::FilterVerdict::inside, exactly_in(u, y));
          }
          EXPECT_EQ(u.contains(y), exactly_in(u, y));
        }
      }
    }
  EXPECT_GT(tested, 500u);
  EXPECT_GT(deferred, tested / 2);
}

// Far outside the proved range (huge or subnormal coordinates) the exact test answers.
TEST(UnionVolumeFilter, ExtremeMagnitudesAreExact) {
  const UnionVolume u(tetra345(), 0, q(1, 5));
  for (const Vec3d& x : std::vector<Vec3d>{{1e300, 1e300, 1e300}, {1, 1, 1e300}, {1e-310, 1e-310, 1e-310},
                                           {4e-320, 0, 1e-300}, {-1e200, 3, 1e201}, {0.5, 0.5, 0}, {0, 0, 0}}) {
    SCOPED_TRACE(std::to_string(x.x) + " " + std::to_string(x.y) + " " + std::to_string(x.z));
    EXPECT_EQ(u.contains(x), exactly_in(u, x));
  }
  EXPECT_TRUE(u.contains({1, 1, 1e300}));
  EXPECT_TRUE(u.contains({1e-310, 1e-310, 1e-310}));
}

// Data beyond the proved range (coordinates near 2^450) switch the filter off: every call is exact.
TEST(UnionVolumeFilter, OutOfRangeDataDefersEverything) {
  const Rational big = Rational(regrasp::Integer(1) << 450);
  const Polyhedron p = box(big, 2 * big);
  const UnionVolume u(p, 0, q(1, 5));
  std::mt19937_64 rng(5);
  for (const Vec3d& x : sample_points(p, 200, rng)) {
    EXPECT_EQ(u.filter()(x), regrasp::FilterVerdict::uncertain);
    EXPECT_EQ(u.contains(x), exactly_in(u, x));
  }
}

}  // namespace
