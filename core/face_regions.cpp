#include "core/face_regions.h"

#include "core/face_geometry.h"
#include "core/input_error.h"

#include <stdexcept>
#include <string>

namespace regrasp {

FacePolygon face_polygon(const Polyhedron& polyhedron, std::size_t face) {
  if (face >= polyhedron.faces.size()) throw std::out_of_range("face_polygon: no face " + std::to_string(face));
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
  f.height_offset = dot(f.normal, f.corners[0]);
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3q& v = f.corners[i];
    const Vec3q e = f.corners[(i + 1) % k] - v;
    const Vec3q m = cross(e, f.normal);
    f.edges.push_back(e);
    f.edge_sq.push_back(squared_length(e));
    f.inward.push_back(m);
    f.inward_offset.push_back(dot(m, v));
    f.along_offset.push_back(dot(e, v));
  }
  for (std::size_t i = 0; i < k; ++i) f.back_offset.push_back(dot(f.edges[(i + k - 1) % k], f.corners[i]));
  return f;
}

Rational scaled_height(const FacePolygon& f, const Vec3q& x) { return dot(f.normal, x) - f.height_offset; }

PlaneRegion plane_region(const FacePolygon& f, const Vec3q& x) {
  const std::size_t k = f.corners.size();
  // Corner i's wedge (the normal cone at v_i), tested once its first side (x - v_i)·e_i <= 0 is known.
  auto in_wedge = [&](std::size_t i) { return dot(f.edges[(i + k - 1) % k], x) >= f.back_offset[i]; };
  // A point of a wedge other than its corner lies beyond one of the corner's two edges (the wedge
  // and the polygon's tangent cone there are polar), so looking beyond each edge finds it.
  bool interior = true;
  for (std::size_t i = 0; i < k; ++i) {
    if (dot(f.inward[i], x) > f.inward_offset[i]) continue;  // a_i > 0
    interior = false;
    const Rational t = dot(f.edges[i], x) - f.along_offset[i];  // (x - v_i)·e_i
    if (sgn(t) <= 0) {
      if (in_wedge(i)) return {PlaneRegion::Kind::vertex, i};
    } else if (t < f.edge_sq[i]) {
      return {PlaneRegion::Kind::edge, i};
    } else {
      const std::size_t next = (i + 1) % k;
      if (dot(f.edges[next], x) <= f.along_offset[next] && in_wedge(next)) return {PlaneRegion::Kind::vertex, next};
    }
  }
  if (interior) return {PlaneRegion::Kind::interior, 0};
  // Unreachable for a convex polygon: the nearest point of F is a corner or inside an edge.
  throw std::logic_error("plane_region: no Voronoi region holds the point (face not convex?)");
}

Rational scaled_squared_distance(const FacePolygon& f, const Vec3q& x, const PlaneRegion& region) {
  const std::size_t i = region.index;
  switch (region.kind) {
    case PlaneRegion::Kind::interior:
      return 0;
    case PlaneRegion::Kind::edge: {
      const Rational a = dot(f.inward[i], x) - f.inward_offset[i];
      return a * a / f.edge_sq[i];
    }
    case PlaneRegion::Kind::vertex: {
      const Rational h = scaled_height(f, x);
      return squared_length(x - f.corners[i]) * f.normal_sq - h * h;
    }
  }
  throw std::logic_error("scaled_squared_distance: bad region");
}

Vec3q nearest_point(const FacePolygon& f, const Vec3q& x, const PlaneRegion& region) {
  const std::size_t i = region.index;
  switch (region.kind) {
    case PlaneRegion::Kind::interior:
      return x - Rational(scaled_height(f, x) / f.normal_sq) * f.normal;
    case PlaneRegion::Kind::edge: {
      const Rational t = (dot(f.edges[i], x) - f.along_offset[i]) / f.edge_sq[i];
      return f.corners[i] + t * f.edges[i];
    }
    case PlaneRegion::Kind::vertex:
      return f.corners[i];
  }
  throw std::logic_error("nearest_point: bad region");
}

}  // namespace regrasp
