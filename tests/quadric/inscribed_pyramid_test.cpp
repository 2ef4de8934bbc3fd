// The converging inner pyramids against facts independent of their construction: the cone test written
// out again (pyramid ⊆ K), the convergence bound of papers/exact-method.md §6.4 on directions sampled
// right at the shrunk circle (K shrunk by 1 − delta ⊆ pyramid), and the strips' exact cone generators.
#include "core/face_geometry.h"
#include "core/read_polyhedron.h"
#include "core/rigid_motion.h"
#include "quadric/faceted/inscribed_pyramid.h"

#include "tests/support/piece_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace {

using namespace regrasp;

// angle(d, N) <= atan mu, as cos^2 >= 1 / (1 + mu^2) with d·N > 0.
bool within_cone(const Vec3q& d, const Vec3q& n, const Rational& mu) {
  const Rational c = dot(d, n);
  return c > 0 && c * c * (1 + mu * mu) >= dot(d, d) * dot(n, n);
}

bool in_pyramid(const FacetedPyramid& p, const Vec3q& d) {
  for (const Vec3q& f : p.facet_normals)
    if (dot(f, d) < 0) return false;
  return true;
}

Vec3d as_double(const Vec3q& v) { return convert<double>(v, [](const Rational& q) { return q.get_d(); }); }

// On every face of two objects, for several rings and mu: every generator is in K, and every k = N + y,
// y ⊥ N, |y| <= (1 − delta) mu |N| is in the pyramid, delta as the header states; the y are drawn at
// radius (1 − 10^-9)(1 − delta) mu |N| in doubles, projected exactly onto N⊥ and kept if exactly within.
TEST(InscribedPyramid, InsideTheConeAndWithinTheConvergenceBound) {
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
  for (const char* name : {"truncated-octahedron.off", "random-20.off"}) {
    const Polyhedron p = regrasp::testing::bundled_object(name);
    for (const Rational& mu : {Rational(1, 10), Rational(1, 5), Rational(3, 4)})
      for (std::size_t ring : {8u, 32u, 128u}) {
        const int b = inscribed_pyramid_bits(ring);
        const double shrink = (1 - std::ldexp(1.0, -b)) * std::cos(std::numbers::pi / ring + std::ldexp(1.0, 1 - b));
        const Rational rho = rational_from_double(shrink * (1 - 1e-12));  // below the bound despite rounding
        for (std::size_t f = 0; f < p.faces.size(); ++f) {
          SCOPED_TRACE(std::string(name) + " face " + std::to_string(f) + " mu " + mu.get_str() + " ring " +
                       std::to_string(ring));
          const Vec3q& N = p.faces[f].normal;
          const FacetedPyramid pyramid = inscribed_pyramid(p, f, mu, ring);
          EXPECT_EQ(pyramid.kind, PyramidKind::inner);
          EXPECT_GE(pyramid.generators.size(), ring / 2);
          for (const Vec3q& g : pyramid.generators) EXPECT_TRUE(within_cone(g, N, mu));
          // An orthonormal pair ⊥ N in doubles: only to place samples, which are then exact rationals.
          const Vec3d n = as_double(N);
          const double len = std::sqrt(dot(n, n));
          Vec3d u = cross(n, std::abs(n.x) < 0.5 * len ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
          u = (1 / std::sqrt(dot(u, u))) * u;
          const Vec3d w = (1 / len) * cross(n, u);
          const double radius = (1 - 1e-9) * shrink * mu.get_d() * len;
          int kept = 0;
          for (int sample = 0; sample < 64; ++sample) {
            const double a = angle(engine);
            const Vec3d yd = radius * (std::cos(a) * u + std::sin(a) * w);
            Vec3q y{rational_from_double(yd.x), rational_from_double(yd.y), rational_from_double(yd.z)};
            y = y - (dot(y, N) / dot(N, N)) * N;
            if (dot(y, y) > rho * rho * mu * mu * dot(N, N)) continue;
            ++kept;
            EXPECT_TRUE(in_pyramid(pyramid, N + y)) << "sample " << sample;
          }
          EXPECT_GE(kept, 48);
        }
      }
  }
}

// Edges of rational length (every edge of a cube, also after an exact rational rotation, which keeps the
// generators of the ring off the strips): the strip's generators |e| N ± mu (e × N) lie exactly on ∂K and
// are generators of the pyramid, so the inner volume's wall at that edge is the true strip plane.
TEST(InscribedPyramid, HoldsTheExactStripGeneratorsOfRationalEdges) {
  RigidMotion turn;
  turn.rotation = quaternion_rotation(2, 1, 4, 3);
  const Polyhedron p = moved(regrasp::testing::bundled_object("cube.off"), turn);
  const Rational mu(1, 5);
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const FacetedPyramid pyramid = inscribed_pyramid(p, f, mu, 8);
    const Vec3q& N = p.faces[f].normal;
    for (std::size_t k = 0; k < p.faces[f].vertices.size(); ++k) {
      const Vec3q e = face_vertex(p, f, k + 1) - face_vertex(p, f, k);
      const Rational length = rational_from_double(std::sqrt(dot(e, e).get_d()));  // the cube's edge: 2
      ASSERT_EQ(length * length, dot(e, e));
      for (int s : {1, -1}) {
        const Vec3q g = primitive_integer_vector(length * N + Rational(s) * mu * cross(e, N));
        SCOPED_TRACE("face " + std::to_string(f) + " edge " + std::to_string(k) + " sign " + std::to_string(s));
        EXPECT_EQ((1 + mu * mu) * dot(g, N) * dot(g, N), dot(g, g) * dot(N, N));  // on ∂K
        EXPECT_NE(std::find(pyramid.generators.begin(), pyramid.generators.end(), g), pyramid.generators.end());
      }
    }
  }
}

}  // namespace
