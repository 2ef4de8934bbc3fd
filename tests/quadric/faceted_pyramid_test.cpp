// Faceted pyramids and faceted volumes against facts known independently of their construction: the
// cone tests written out again here, random directions (inner pyramid ⊆ cone ⊆ outer pyramid), and the
// TRUE union volume's exact locate (inner faceted volume ⊆ P± ⊆ outer faceted volume).
#include "core/precondition.h"
#include "core/random_polyhedron.h"
#include "core/union_volume.h"
#include "quadric/faceted/faceted_pyramid.h"
#include "quadric/faceted/faceted_volume.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace {

using namespace regrasp;

// angle(d, N) <= atan mu, as cos^2 >= 1 / (1 + mu^2) with d·N > 0.
bool within_cone(const Vec3q& d, const Vec3q& n, const Rational& mu) {
  Rational c = dot(d, n);
  return c > 0 && c * c * (1 + mu * mu) >= dot(d, d) * dot(n, n);
}

// In the cone spanned by the pyramid: on the inner side of every facet.
bool in_pyramid(const FacetedPyramid& p, const Vec3q& d) {
  for (const Vec3q& f : p.facet_normals)
    if (dot(f, d) < 0) return false;
  return true;
}

Vec3q random_vector(std::mt19937_64& e, std::int64_t size) {
  for (;;) {
    Vec3q v{Rational(uniform_integer(e, -size, size)), Rational(uniform_integer(e, -size, size)),
            Rational(uniform_integer(e, -size, size))};
    if (!(v == Vec3q{})) return v;
  }
}

const Rational mus[] = {Rational(1, 20), Rational(1, 10), Rational(1, 5), Rational(1, 3), Rational(3, 4), Rational(2)};

TEST(FacetedPyramid, GeneratorsInsideAndFacetsOutsideTheCone) {
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3q n = random_vector(engine, 60);
    for (const Rational& mu : mus)
      for (std::size_t m : {3u, 4u, 8u, 16u, 64u}) {
        SCOPED_TRACE("trial " + std::to_string(trial) + " mu " + mu.get_str() + " m " + std::to_string(m));
        const FacetedPyramid in = faceted_pyramid(n, mu, m, PyramidKind::inner);
        const FacetedPyramid out = faceted_pyramid(n, mu, m, PyramidKind::outer);
        ASSERT_EQ(in.generators.size(), m);
        ASSERT_EQ(out.facet_normals.size(), m);
        for (const Vec3q& g : in.generators) EXPECT_TRUE(within_cone(g, n, mu));
        for (const Vec3q& f : out.facet_normals) {
          // {f·x >= 0} contains the cone iff angle(f, N) <= 90° - theta: f·N > 0, (f·N)^2 (1 + mu^2) >= mu^2 |f|^2 |N|^2.
          const Rational c = dot(f, n);
          EXPECT_TRUE(c > 0 && c * c * (1 + mu * mu) >= mu * mu * dot(f, f) * dot(n, n));
        }
        // Both pyramids are convex cones over their generators with N strictly inside.
        for (const FacetedPyramid* p : {&in, &out})
          for (const Vec3q& f : p->facet_normals) {
            EXPECT_GT(dot(f, n), 0);
            for (const Vec3q& g : p->generators) EXPECT_GE(dot(f, g), 0);
          }
      }
  }
}

TEST(FacetedPyramid, InnerInsideConeInsideOuterOnRandomDirections) {
  std::mt19937_64 engine(11);
  std::size_t in_inner = 0, in_cone_not_inner = 0, in_outer_not_cone = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Vec3q n = random_vector(engine, 30);
    const Rational mu = mus[trial % 6];
    const std::size_t m = trial % 2 ? 8 : 5;
    const FacetedPyramid in = faceted_pyramid(n, mu, m, PyramidKind::inner);
    const FacetedPyramid out = faceted_pyramid(n, mu, m, PyramidKind::outer);
    for (int k = 0; k < 400; ++k) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " sample " + std::to_string(k));
      // Directions near N: N scaled up plus a random offset reach every part of the cone's rim.
      const Vec3q d = Rational(uniform_integer(engine, 1, 4)) * n + mu * random_vector(engine, 60);
      const bool a = in_pyramid(in, d), b = within_cone(d, n, mu), c = in_pyramid(out, d);
      if (a) EXPECT_TRUE(b);
      if (b) EXPECT_TRUE(c);
      in_inner += a;
      in_cone_not_inner += b && !a;
      in_outer_not_cone += c && !b;
    }
  }
  // The samples exercise all three layers (else the implications above would be vacuous).
  EXPECT_GT(in_inner, 100u);
  EXPECT_GT(in_cone_not_inner, 10u);
  EXPECT_GT(in_outer_not_cone, 10u);
}

TEST(FacetedPyramid, VerificationRejectsTheWrongKind) {
  const Vec3q n{Rational(1), Rational(2), Rational(3)};
  FacetedPyramid in = faceted_pyramid(n, Rational(1, 5), 8, PyramidKind::inner);
  EXPECT_TRUE(verify_pyramid(in, n, Rational(1, 5)));
  in.kind = PyramidKind::outer;  // an inscribed pyramid's facets cut the cone
  EXPECT_FALSE(verify_pyramid(in, n, Rational(1, 5)));
  FacetedPyramid out = faceted_pyramid(n, Rational(1, 5), 8, PyramidKind::outer);
  out.kind = PyramidKind::inner;  // a circumscribed pyramid's generators leave it
  EXPECT_FALSE(verify_pyramid(out, n, Rational(1, 5)));
}

TEST(FacetedPyramid, BrokenPreconditionsAreRefused) {
  const Vec3q n{Rational(0), Rational(0), Rational(1)};
  EXPECT_THROW(faceted_pyramid(n, Rational(0), 8, PyramidKind::inner), PreconditionError);
  EXPECT_THROW(faceted_pyramid(n, Rational(1, 5), 2, PyramidKind::inner), PreconditionError);
  EXPECT_THROW(faceted_pyramid(Vec3q{}, Rational(1, 5), 8, PyramidKind::outer), PreconditionError);
}

// Inner faceted P± ⊆ true P± ⊆ outer faceted P±, point by point, with the exact locate of each. A missing
// facet in the inner H-representation or a wrong one in the outer would show as a violation.
TEST(FacetedVolume, SandwichedAroundTheTrueUnionVolume) {
  std::mt19937_64 engine(5);
  std::size_t counts[3] = {0, 0, 0};  // inside inner, inside true only, inside outer only
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Polyhedron p = random_convex_polyhedron(seed, 12, 20);
    for (const Rational& mu : {Rational(1, 5), Rational(1, 2)})
      for (std::size_t face = 0; face < p.faces.size(); face += 3) {
        const UnionVolume u(p, face, mu);
        for (std::size_t m : {4u, 8u}) {
          const FacetedPyramid pin = faceted_pyramid(p.faces[face].normal, mu, m, PyramidKind::inner);
          const FacetedPyramid pout = faceted_pyramid(p.faces[face].normal, mu, m, PyramidKind::outer);
          for (Side side : {Side::above, Side::below}) {
            const FacetedVolume in = faceted_volume(p, face, side, pin), out = faceted_volume(p, face, side, pout);
            const Vec3q centre = face_vertex(p, face, 0);
            for (int k = 0; k < 150; ++k) {
              SCOPED_TRACE("seed " + std::to_string(seed) + " face " + std::to_string(face) + " k " + std::to_string(k));
              const Vec3q x = centre + Vec3q{random_rational(engine, 30, 5), random_rational(engine, 30, 5),
                                             random_rational(engine, 30, 5)};
              const Location li = locate(in, x), lt = u.locate(x, side), lo = locate(out, x);
              if (li != Location::outside) EXPECT_NE(lt, Location::outside);
              if (li == Location::inside) EXPECT_EQ(lt, Location::inside);
              if (lt != Location::outside) EXPECT_NE(lo, Location::outside);
              if (lt == Location::inside) EXPECT_EQ(lo, Location::inside);
              counts[0] += li == Location::inside;
              counts[1] += lt == Location::inside && li != Location::inside;
              counts[2] += lo == Location::inside && lt != Location::inside;
            }
          }
        }
      }
  }
  EXPECT_GT(counts[0], 200u);
  EXPECT_GT(counts[1], 20u);
  EXPECT_GT(counts[2], 20u);
}

// Every polygon corner is on the boundary of F ⊕ sC (it lies on the face plane), and each half-space is tight
// at some corner: the H-representation has no facet that misses the polygon.
TEST(FacetedVolume, CornersOnTheBoundaryAndEveryFacetTight) {
  const Polyhedron p = random_convex_polyhedron(3, 10, 15);
  for (std::size_t face = 0; face < p.faces.size(); ++face)
    for (PyramidKind kind : {PyramidKind::inner, PyramidKind::outer})
      for (Side side : {Side::above, Side::below}) {
        SCOPED_TRACE("face " + std::to_string(face));
        const FacetedVolume v =
            faceted_volume(p, face, side, faceted_pyramid(p.faces[face].normal, Rational(1, 4), 6, kind));
        for (std::size_t k = 0; k < p.faces[face].vertices.size(); ++k)
          EXPECT_EQ(locate(v, face_vertex(p, face, k)), Location::boundary);
        for (const HalfSpace& h : v.halfspaces) {
          bool tight = false;
          for (std::size_t k = 0; k < p.faces[face].vertices.size(); ++k)
            tight = tight || dot(h.normal, face_vertex(p, face, k)) == h.offset;
          EXPECT_TRUE(tight);
        }
      }
}

}  // namespace
