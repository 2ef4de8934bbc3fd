#include "core/face_geometry.h"

#include "core/rational_math.h"

#include <cstdlib>

namespace regrasp {
namespace {

bool all_collinear(const std::vector<Vec3q>& polygon) {
  for (std::size_t k = 2; k < polygon.size(); ++k)
    if (!is_zero(cross(polygon[1] - polygon[0], polygon[k] - polygon[0]))) return false;
  return true;
}

std::string vertex_name(const std::vector<std::size_t>& ids, std::size_t k) {
  return "vertex " + std::to_string(ids[k]);
}

}  // namespace

bool is_zero(const Vec3q& v) { return sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.z) == 0; }

Vec3q newell_normal(const std::vector<Vec3q>& polygon) {
  Vec3q sum;
  for (std::size_t k = 0; k < polygon.size(); ++k) sum = sum + cross(polygon[k], polygon[(k + 1) % polygon.size()]);
  return sum;
}

Vec3q primitive_integer_vector(const Vec3q& v) {
  const Integer den_lcm = common_denominator(v);
  Integer n[3] = {v.x.get_num() * (den_lcm / v.x.get_den()), v.y.get_num() * (den_lcm / v.y.get_den()),
                  v.z.get_num() * (den_lcm / v.z.get_den())};
  Integer g = 0;
  for (const Integer& c : n) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  return {Rational(n[0] / g), Rational(n[1] / g), Rational(n[2] / g)};
}

std::optional<std::string> convex_polygon_defect(const std::vector<Vec3q>& polygon,
                                                 const std::vector<std::size_t>& ids) {
  const std::size_t m = polygon.size();
  const Vec3q normal = newell_normal(polygon);
  if (is_zero(normal))
    return all_collinear(polygon) ? "all vertices are collinear (zero area)"
                                  : "zero signed area (the polygon overlaps itself)";
  // Planar iff every vertex lies on the plane of p_0, p_1 and the first p_b off their line (it
  // exists: the points are distinct and not all collinear); the message names four non-coplanar ones.
  const std::size_t a = 1;
  std::size_t b = 2;
  while (is_zero(cross(polygon[a] - polygon[0], polygon[b] - polygon[0]))) ++b;
  const Vec3q plane_normal = cross(polygon[a] - polygon[0], polygon[b] - polygon[0]);
  for (std::size_t k = 1; k < m; ++k)
    if (sgn(dot(plane_normal, polygon[k] - polygon[0])) != 0)
      return "not planar (vertices " + std::to_string(ids[0]) + ", " + std::to_string(ids[a]) + ", " +
             std::to_string(ids[b]) + " and " + std::to_string(ids[k]) + " are not coplanar)";
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3q& prev = polygon[(k + m - 1) % m];
    const Vec3q& next = polygon[(k + 1) % m];
    const Vec3q in = polygon[k] - prev, out = next - polygon[k];
    const int turn = sgn(dot(cross(in, out), normal));
    if (turn < 0) return "not convex (reflex angle at " + vertex_name(ids, k) + ")";
    if (turn == 0)
      return sgn(dot(in, out)) > 0
                 ? "not strictly convex (" + vertex_name(ids, k) + " lies on the straight edge between " +
                       vertex_name(ids, (k + m - 1) % m) + " and " + vertex_name(ids, (k + 1) % m) + ")"
                 : "not convex (the boundary folds back at " + vertex_name(ids, k) + ")";
  }
  // All turns are strict left turns; the boundary is convex iff it winds once, i.e. iff every vertex
  // lies strictly left of every edge (a pentagram fails this). Stars need >= 5 vertices.
  if (m >= 5)
    for (std::size_t e = 0; e < m; ++e) {
      const Vec3q& a = polygon[e];
      const Vec3q edge = polygon[(e + 1) % m] - a;
      for (std::size_t k = 0; k < m; ++k)
        if (k != e && k != (e + 1) % m && sgn(dot(cross(edge, polygon[k] - a), normal)) <= 0)
          return "not convex (the boundary winds around more than once)";
    }
  return std::nullopt;
}

}  // namespace regrasp
