// The patches of P± = F ⊕ (±K): membership decided from the patches agrees with core's UnionVolume,
// constructed boundary points lie on exactly the patches they were built on (also after exact rigid
// motions), strips are tangent to cones along generator rays, and a line crosses a piece's boundary in
// algebraic points that the patches place exactly.
#include "quadric/boundary_patches.h"

#include "core/make_polyhedron.h"
#include "core/precondition.h"
#include "core/random_polyhedron.h"
#include "core/union_volume.h"
#include "quadric/algebraic_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace regrasp;

namespace {

const Side kSides[] = {Side::above, Side::below};

auto at(const Vec3q& x) {
  return [&x](const Quadric& q) { return sign_at(q, x); };
}

Polyhedron cube(int size) {
  std::vector<Vec3q> v = {{0, 0, 0}, {size, 0, 0}, {size, size, 0}, {0, size, 0},
                          {0, 0, size}, {size, 0, size}, {size, size, size}, {0, size, size}};
  return make_polyhedron(v, {{4, 5, 6, 7}, {0, 3, 2, 1}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}}, "cube");
}

// The names of every patch and curve of `b` that contains x.
std::set<std::string> containing(const PieceBoundary& b, const Vec3q& x) {
  std::set<std::string> names;
  if (patch_contains(b.face_patch, at(x))) names.insert("face");
  for (const Patch& p : b.strips)
    if (patch_contains(p, at(x))) names.insert("strip " + std::to_string(p.index));
  for (const Patch& p : b.cones)
    if (patch_contains(p, at(x))) names.insert("cone " + std::to_string(p.index));
  for (const BoundaryCurve& c : b.curves)
    if (curve_contains(c, at(x)))
      names.insert((c.kind == CurveKind::face_edge ? "edge " : "ray ") + std::to_string(c.index) +
                   (c.kind == CurveKind::generator_ray ? (c.strip == c.index ? " after" : " before") : ""));
  return names;
}

Rational exact_sqrt(const Rational& q) {
  Integer n = q.get_num(), d = q.get_den();
  EXPECT_TRUE(mpz_perfect_square_p(n.get_mpz_t()) && mpz_perfect_square_p(d.get_mpz_t()));
  mpz_sqrt(n.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(d.get_mpz_t(), d.get_mpz_t());
  return Rational(n, d);
}

// n/d in lowest terms (mpq_class(n, d) is not reduced, and GMP's arithmetic needs reduced operands).
Rational fraction(long n, long d) {
  Rational q(n, d);
  q.canonicalize();
  return q;
}

Vec3q unit(const Vec3q& v) { return Rational(1) / exact_sqrt(squared_length(v)) * v; }

}  // namespace

TEST(PieceBoundary, LocatingByPatchesAgreesWithTheUnionVolume) {
  std::mt19937_64 engine(4);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Polyhedron p = random_convex_polyhedron(seed, 10, 30);
    for (const Rational& mu : {Rational(1, 5), Rational(1, 3)})
      for (std::size_t f = 0; f < p.faces.size(); ++f) {
        const UnionVolume u(p, f, mu);
        for (Side side : kSides) {
          SCOPED_TRACE("seed " + std::to_string(seed) + " face " + std::to_string(f));
          const PieceBoundary b = piece_boundary(p, f, mu, side);
          const Vec3q v0 = face_vertex(p, f, 0), e1 = face_vertex(p, f, 1) - v0, e2 = face_vertex(p, f, 2) - v0;
          for (int i = 0; i < 150; ++i) {
            // Around the face, and half of them exactly in its plane (on F or beside it).
            const Rational a = random_rational(engine, 3, 8) / 2, c = random_rational(engine, 3, 8) / 2;
            Vec3q x = v0 + a * e1 + c * e2;
            if (i % 2) x = x + Rational(1, 4) * Vec3q{random_rational(engine, 20, 5), random_rational(engine, 20, 5),
                                                      random_rational(engine, 20, 5)};
            EXPECT_EQ(locate_in_piece(b, at(x)), u.locate(x, side));
          }
        }
      }
  }
}

TEST(PieceBoundary, ConstructedBoundaryPointsLieOnTheirPatches) {
  std::mt19937_64 engine(7);
  const Polyhedron c = cube(4);
  for (int motion_id = 0; motion_id < 4; ++motion_id) {
    const RigidMotion motion = motion_id == 0 ? RigidMotion{} : random_rigid_motion(engine);
    const Polyhedron p = moved(c, motion);
    for (const Rational& mu : {Rational(1, 5), Rational(3, 10)})
      for (Side side : kSides) {
        SCOPED_TRACE("motion " + std::to_string(motion_id));
        const std::size_t f = 0;  // the top face: rational edge lengths, so rational unit frames
        const PieceBoundary b = piece_boundary(p, f, mu, side);
        const UnionVolume u(p, f, mu);
        const std::size_t n = b.vertices.size();
        const Rational s = side == Side::above ? 1 : -1;
        const Vec3q up = s * unit(b.normal);
        const Vec3q u1 = unit(b.vertices[1] - b.vertices[0]), u2 = cross(unit(b.normal), u1);
        auto check = [&](const Vec3q& x, std::set<std::string> expected) {
          EXPECT_EQ(containing(b, x), expected);
          EXPECT_EQ(locate_in_piece(b, at(x)), Location::boundary);
          EXPECT_EQ(u.locate(x, side), Location::boundary);
        };
        check(Rational(1, 4) * (b.vertices[0] + b.vertices[1] + b.vertices[2] + b.vertices[3]), {"face"});
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t before = (k + n - 1) % n;
          const Vec3q& v = b.vertices[k];
          const Vec3q e = b.vertices[(k + 1) % n] - v;
          const Vec3q m = unit(cross(b.normal, e)), m_before = unit(cross(b.normal, v - b.vertices[before]));
          const std::string K = std::to_string(k), B = std::to_string(before);
          const Rational t = fraction(uniform_integer(engine, 1, 40), 7), lambda = fraction(uniform_integer(engine, 1, 9), 10);
          check(v + lambda * e + t * (mu * m + up), {"strip " + K});
          check(v + lambda * e, {"face", "strip " + K, "edge " + K});
          check(v + t * (mu * m + up), {"cone " + K, "strip " + K, "ray " + K + " after"});
          check(v + t * (mu * m_before + up), {"cone " + K, "strip " + B, "ray " + K + " before"});
          check(v, {"face", "cone " + K, "strip " + K, "strip " + B, "edge " + K, "edge " + B, "ray " + K + " after",
                    "ray " + K + " before"});
          // A rational direction w in the open wedge of v_k: the cone sector's interior.
          for (int r = 1; r < 12; ++r) {
            const Rational g = fraction(r, 3), cosine = (1 - g * g) / (1 + g * g), sine = 2 * g / (1 + g * g);
            for (const Vec3q& w : {cosine * u1 + sine * u2, cosine * u1 - sine * u2}) {
              if (!(sgn(dot(w, e)) < 0 && sgn(dot(w, v - b.vertices[before])) > 0)) continue;
              check(v + t * (mu * w + up), {"cone " + K});
              // The other nappe and the other plane of the strip pair: on the surface, not the patch.
              const Vec3q other_nappe = v + t * (mu * w - up);
              EXPECT_EQ(sign_at(b.cones[k].surface, other_nappe), 0);
              EXPECT_TRUE(containing(b, other_nappe).empty());
              EXPECT_EQ(locate_in_piece(b, at(other_nappe)), Location::outside);
            }
          }
          const Vec3q other_plane = v + lambda * e + t * (-mu * m + up);
          EXPECT_EQ(sign_at(b.strips[k].surface, other_plane), 0);
          EXPECT_TRUE(containing(b, other_plane).empty());
          EXPECT_EQ(locate_in_piece(b, at(other_plane)), u.locate(other_plane, side));
          // Along the generator ray the strip is tangent to the cone: parallel, non-zero gradients.
          const Vec3q on_ray = v + t * (mu * m + up);
          const Vec3q gc = b.cones[k].surface.gradient(on_ray), gs = b.strips[k].surface.gradient(on_ray);
          EXPECT_EQ(cross(gc, gs), (Vec3q{0, 0, 0}));
          EXPECT_FALSE(gc == (Vec3q{0, 0, 0}));
          EXPECT_GT(dot(gc, gs), 0);  // and P^s on the same side (Q ≤ 0) of both
        }
      }
  }
}

TEST(PieceBoundary, EdgeStripsArePlanePairsThroughTheEdge) {
  const Polyhedron p = random_convex_polyhedron(5, 10, 30);
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const PieceBoundary b = piece_boundary(p, f, Rational(1, 5), Side::below);
    for (std::size_t k = 0; k < b.strips.size(); ++k) {
      const Vec3q e = b.vertices[(k + 1) % b.vertices.size()] - b.vertices[k];
      const Quadric& q = b.strips[k].surface;
      // Singular along the edge line (a pair of planes through it), vanishing at both ends.
      EXPECT_EQ(q.gradient(b.vertices[k] + Rational(1, 3) * e), (Vec3q{0, 0, 0}));
      EXPECT_EQ(q(b.vertices[(k + 1) % b.vertices.size()]), 0);
    }
  }
  EXPECT_THROW(piece_boundary(p, 0, 0, Side::above), PreconditionError);
}

TEST(PieceBoundary, ALineCrossesTheBoundaryWhereThePatchesSay) {
  // Where a rational line meets each patch's surface: the points inside their patch are exactly the
  // points the patches locate on the boundary; the convex piece meets the line in one segment, whose
  // rational points are inside per the UnionVolume.
  std::mt19937_64 engine(11);
  const Polyhedron p = random_convex_polyhedron(8, 10, 30);
  const Rational mu(1, 4);
  for (std::size_t f = 0; f < 3; ++f)
    for (Side side : kSides) {
      const PieceBoundary b = piece_boundary(p, f, mu, side);
      const UnionVolume u(p, f, mu);
      for (int trial = 0; trial < 8; ++trial) {
        SCOPED_TRACE("face " + std::to_string(f) + " trial " + std::to_string(trial));
        const Vec3q centre = Rational(1, 3) * (b.vertices[0] + b.vertices[1] + b.vertices[2]);
        const Vec3q through = centre + Rational(3) * (side == Side::above ? 1 : -1) * b.normal;
        const Vec3q d{random_rational(engine, 9, 1), random_rational(engine, 9, 1), random_rational(engine, 9, 1)};
        std::vector<Patch> patches = b.strips;
        patches.insert(patches.end(), b.cones.begin(), b.cones.end());
        patches.push_back(b.face_patch);
        std::vector<Rational> crossings;  // the line parameter, approximately, of each boundary point
        for (const Patch& patch : patches)
          for (const AlgebraicPoint& x : intersect(patch.surface, through, d)) {
            auto sign_of = [&x](const Quadric& q) { return x.sign(q); };
            const bool on_patch = patch_contains(patch, sign_of);
            EXPECT_EQ(on_patch, locate_in_piece(b, sign_of) == Location::boundary);
            if (on_patch) {
              const auto box = x.enclosure(25);
              const Vec3q mid{(box[0].lower + box[0].upper) / 2, (box[1].lower + box[1].upper) / 2,
                              (box[2].lower + box[2].upper) / 2};
              crossings.push_back(dot(mid - through, d) / squared_length(d));
            }
          }
        std::sort(crossings.begin(), crossings.end());
        ASSERT_FALSE(crossings.empty());  // the line passes through an interior point
        // Distinct crossings are two (a tangent patch pair may report one point twice).
        const Rational lo = crossings.front(), hi = crossings.back();
        for (const Rational& c : crossings) EXPECT_TRUE(c - lo < Rational(1, 1000000) || hi - c < Rational(1, 1000000));
        EXPECT_EQ(u.locate(through + (lo + hi) / 2 * d, side), Location::inside);
        EXPECT_EQ(u.locate(through + (lo - Rational(1, 100)) * d, side), Location::outside);
        EXPECT_EQ(u.locate(through + (hi + Rational(1, 100)) * d, side), Location::outside);
      }
    }
}
