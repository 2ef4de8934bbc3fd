// Converging inner pyramids of a friction cone: exact rational points on an ellipse inside K's circle and
// the strips' cone generators, their convex hull (CGAL), verified exactly (papers/exact-method.md §6.4).
#include "quadric/faceted/inscribed_pyramid.h"

#include "core/face_geometry.h"
#include "core/precondition.h"
#include "core/rational_math.h"

#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/mpq_class.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

namespace regrasp {
namespace {

using Kernel = CGAL::Simple_cartesian<Rational>;
using Point = Kernel::Point_2;

std::size_t bit_length(const Integer& z) { return mpz_sizeinbase(z.get_mpz_t(), 2); }

// A rational r with (1 - 2^-b) sqrt(q) <= r <= sqrt(q) (`upper`: sqrt(q) <= r <= (1 + 2^-b) sqrt(q)),
// r = sqrt(q) when q is the square of a rational; q > 0.
Rational sqrt_bound(const Rational& q, int b, bool upper) {
  if (const std::optional<Rational> r = rational_sqrt(q)) return *r;
  // q 4^k >= 4^b, so the integer root r >= 2^b and r <= sqrt(q) 2^k < r + 1.
  const long need = 2L * b + 1 + static_cast<long>(bit_length(q.get_den())) - static_cast<long>(bit_length(q.get_num()));
  const unsigned long k = static_cast<unsigned long>(std::max(0L, (need + 1) / 2));
  Integer scale = 1;
  mpz_mul_2exp(scale.get_mpz_t(), scale.get_mpz_t(), k);
  return upper ? sqrt_above(q, scale) : sqrt_below(q, scale);  // √q 2^k is not an integer: q is no square
}

// An exact rational point (c, s) on the unit circle at an angle within 2^-b of phi:
// ((1 - t^2), 2t) / (1 + t^2) for t = tan(phi / 2) on the grid 2^-b, |t| <= 1 (else the opposite point).
std::pair<Rational, Rational> on_unit_circle(double phi, int b) {
  const bool opposite = std::cos(phi) < 0;
  const double half = opposite ? (phi - std::numbers::pi) / 2 : phi / 2;
  Rational t(Integer(std::nearbyint(std::ldexp(std::tan(half), b))), Integer(1) << b);
  t.canonicalize();
  const Rational d = 1 + t * t;
  Rational c = (1 - t * t) / d, s = 2 * t / d;
  if (opposite) return {-c, -s};
  return {c, s};
}

}  // namespace

int inscribed_pyramid_bits(std::size_t ring) {
  int log = 0;
  while ((std::size_t{1} << log) < ring) ++log;
  return 2 * log + 8;
}

FacetedPyramid inscribed_pyramid(const Polyhedron& polyhedron, std::size_t face, const Rational& mu,
                                 std::size_t ring) {
  REGRASP_PRECONDITION(ring >= 4, "at least 4 ring generators");
  const int b = inscribed_pyramid_bits(ring);
  const Vec3q& N = polyhedron.faces[face].normal;
  // u, w ⊥ N with u × w ∝ N, |w| = |N||u|; u from the axis least aligned with N, so |N| / |u| <= sqrt(3/2).
  Vec3q axis{1, 0, 0};
  if (abs(N.y) <= abs(N.x) && abs(N.y) <= abs(N.z)) axis = {0, 1, 0};
  else if (abs(N.z) <= abs(N.x) && abs(N.z) <= abs(N.y)) axis = {0, 0, 1};
  const Vec3q u = cross(N, axis), w = cross(N, u);
  const Rational uu = squared_length(u), ww = squared_length(w), NN = squared_length(N);
  // The generator N + alpha u + beta w is in K iff (alpha |u|)^2 + (beta |w|)^2 <= mu^2 |N|^2.
  std::vector<Point> points;  // (alpha, beta)
  // The ring: alpha = mu c A, beta = mu s B, A <= |N| / |u|, B <= 1 / |u|, (c, s) on the unit circle.
  const Rational A = sqrt_bound(NN / uu, b, false), B = sqrt_bound(1 / uu, b, false);
  for (std::size_t j = 0; j < ring; ++j) {
    const auto [c, s] = on_unit_circle(2 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(ring), b);
    points.emplace_back(mu * c * A, mu * s * B);
  }
  // The strips' generators N ± (mu / hi)(e × N): their tangent is mu |e| / hi <= mu.
  const Face& f = polyhedron.faces[face];
  for (std::size_t k = 0; k < f.vertices.size(); ++k) {
    const Vec3q e = face_vertex(polyhedron, face, k + 1) - face_vertex(polyhedron, face, k);
    const Vec3q o = (mu / sqrt_bound(squared_length(e), b, true)) * cross(e, N);
    for (const Vec3q& y : {o, -o}) points.emplace_back(dot(y, u) / uu, dot(y, w) / ww);
  }
  // The extreme points, counter-clockwise (convexity is kept by the linear map (alpha, beta) -> y).
  std::vector<std::size_t> index(points.size()), hull;
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  using Traits = CGAL::Convex_hull_traits_adapter_2<Kernel, CGAL::Pointer_property_map<Point>::type>;
  CGAL::convex_hull_2(index.begin(), index.end(), std::back_inserter(hull), Traits(CGAL::make_property_map(points)));

  FacetedPyramid p{PyramidKind::inner, {}, {}};
  for (std::size_t i : hull) p.generators.push_back(primitive_integer_vector(N + points[i].x() * u + points[i].y() * w));
  p.facet_normals = pyramid_facet_normals(p.generators, N);
  if (!verify_pyramid(p, N, mu)) throw std::logic_error("inscribed_pyramid: the construction failed its check");
  return p;
}

}  // namespace regrasp
