#include "core/face_regions.h"

#include "core/errors.h"
#include "core/face_geometry.h"
#include "core/precondition.h"
#include "core/rational_math.h"

#include <array>
#include <stdexcept>
#include <string>

namespace regrasp {

IntegerPoint integer_point(const Vec3q& x) {
  IntegerPoint p;
  p.d = common_denominator(x);
  p.x = x.x.get_num() * (p.d / x.x.get_den());
  p.y = x.y.get_num() * (p.d / x.y.get_den());
  p.z = x.z.get_num() * (p.d / x.z.get_den());
  return p;
}

IntegerForm integer_form(const Vec3q& c, const Rational& o) {
  const Integer l = common_denominator(std::array<Rational, 4>{c.x, c.y, c.z, o});
  Integer g = 0;
  auto scaled = [&l](const Rational& q) { return Integer(q.get_num() * (l / q.get_den())); };
  IntegerForm f{scaled(c.x), scaled(c.y), scaled(c.z), scaled(o), 0};
  for (const Integer* z : {&f.cx, &f.cy, &f.cz, &f.offset}) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z->get_mpz_t());
  if (g > 1)
    for (Integer* z : {&f.cx, &f.cy, &f.cz, &f.offset}) *z /= g;
  f.scale = Rational(l, g == 0 ? Integer(1) : g);
  f.scale.canonicalize();
  return f;
}

FacePolygon face_polygon(const Polyhedron& polyhedron, std::size_t face) {
  REGRASP_PRECONDITION(face < polyhedron.faces.size(), "no face " + std::to_string(face));
  const Face& input = polyhedron.faces[face];
  const std::string where = "face " + std::to_string(face) + ": ";
  const std::size_t k = input.vertices.size();
  if (k < 3) throw InputError(where + "fewer than 3 vertices");
  FacePolygon f;
  for (std::size_t i = 0; i < k; ++i) f.corners.push_back(face_vertex(polyhedron, face, i));
  f.normal = input.normal;
  f.normal_sq = squared_length(f.normal);
  // The regions below rely on N pointing against the right-hand (Newell) normal of the vertex order.
  const Vec3q newell = newell_normal(f.corners);
  if (f.normal_sq == 0 || !(cross(newell, f.normal) == Vec3q{}) || dot(newell, f.normal) >= 0)
    throw InputError(where + "the internal normal is not opposite to the normal of the counter-clockwise vertex order");
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3q& prev = f.corners[(i + k - 1) % k];
    const Vec3q& next = f.corners[(i + 1) % k];
    if (sgn(Rational(dot(cross(f.corners[i] - prev, next - f.corners[i]), f.normal))) >= 0)
      throw InputError(where + "corner " + std::to_string(i) + " is not strictly convex");
  }
  f.height = integer_form(f.normal, dot(f.normal, f.corners[0]));
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3q& v = f.corners[i];
    const Vec3q& next = f.corners[(i + 1) % k];
    const Vec3q e = next - v;
    const Vec3q m = cross(e, f.normal);
    f.edges.push_back(e);
    f.edge_sq.push_back(squared_length(e));
    f.inward.push_back(integer_form(m, dot(m, v)));
    f.along.push_back(integer_form(e, dot(e, v)));
    f.along_end.push_back(integer_form(e, dot(e, next)));
  }
  for (std::size_t i = 0; i < k; ++i) f.back.push_back(integer_form(f.edges[(i + k - 1) % k], dot(f.edges[(i + k - 1) % k], f.corners[i])));
  return f;
}

Rational scaled_height(const FacePolygon& f, const Vec3q& x) { return dot(f.normal, x - f.corners[0]); }

PlaneRegion plane_region(const FacePolygon& f, const IntegerPoint& x) {
  const std::size_t k = f.corners.size();
  // Corner i's wedge (the normal cone at v_i), tested once its first side (x - v_i)·e_i <= 0 is known.
  auto in_wedge = [&](std::size_t i) { return sgn(f.back[i](x)) >= 0; };
  // A point of a wedge other than its corner lies beyond one of the corner's two edges (the wedge
  // and the polygon's tangent cone there are polar), so looking beyond each edge finds it.
  bool interior = true;
  for (std::size_t i = 0; i < k; ++i) {
    if (sgn(f.inward[i](x)) > 0) continue;  // a_i > 0
    interior = false;
    if (sgn(f.along[i](x)) <= 0) {
      if (in_wedge(i)) return {PlaneRegion::Kind::vertex, i};
    } else if (sgn(f.along_end[i](x)) < 0) {
      return {PlaneRegion::Kind::edge, i};
    } else {
      const std::size_t next = (i + 1) % k;
      if (sgn(f.along[next](x)) <= 0 && in_wedge(next)) return {PlaneRegion::Kind::vertex, next};
    }
  }
  if (interior) return {PlaneRegion::Kind::interior, 0};
  // Unreachable for a convex polygon: the nearest point of F is a corner or inside an edge.
  throw std::logic_error("plane_region: no Voronoi region holds the point (face not convex?)");
}

Vec3q nearest_point(const FacePolygon& f, const Vec3q& x, const PlaneRegion& region) {
  const std::size_t i = region.index;
  switch (region.kind) {
    case PlaneRegion::Kind::interior:
      return x - Rational(scaled_height(f, x) / f.normal_sq) * f.normal;
    case PlaneRegion::Kind::edge: {
      const Rational t = dot(f.edges[i], x - f.corners[i]) / f.edge_sq[i];
      return f.corners[i] + t * f.edges[i];
    }
    case PlaneRegion::Kind::vertex:
      return f.corners[i];
  }
  throw std::logic_error("nearest_point: bad region");
}

}  // namespace regrasp
