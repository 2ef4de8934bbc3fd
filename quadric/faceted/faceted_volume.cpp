// The H-representation of F ⊕ sC for a convex polygon F and a pyramid C (papers/faceted.md §2).
#include "quadric/faceted/faceted_volume.h"

#include "core/face_geometry.h"

#include <algorithm>

namespace regrasp {
namespace {

Rational min_over(const std::vector<Vec3q>& corners, const Vec3q& g) {
  Rational m = dot(g, corners[0]);
  for (const Vec3q& v : corners) m = std::min(m, Rational(dot(g, v)));
  return m;
}

Vec3q scaled(int s, const Vec3q& v) { return s > 0 ? v : -v; }

// g in the dual cone of sC: g·(s r) >= 0 for every generator r.
bool in_dual(const Vec3q& g, int s, const std::vector<Vec3q>& generators) {
  for (const Vec3q& r : generators)
    if (s * sgn(dot(g, r)) < 0) return false;
  return true;
}

}  // namespace

FacetedVolume faceted_volume(const Polyhedron& polyhedron, std::size_t face, Side side,
                             const FacetedPyramid& pyramid) {
  const int s = static_cast<int>(side);
  const Face& f = polyhedron.faces[face];
  std::vector<Vec3q> corners;
  for (std::size_t k = 0; k < f.vertices.size(); ++k) corners.push_back(face_vertex(polyhedron, face, k));
  FacetedVolume out{face, side, {}};
  // The face plane: s N·x >= s N·v_0.
  const Vec3q plane = scaled(s, f.normal);
  out.halfspaces.push_back({plane, dot(plane, corners[0])});
  // Pyramid facets translated to the polygon's extreme vertex.
  for (const Vec3q& fn : pyramid.facet_normals) {
    const Vec3q g = scaled(s, fn);
    out.halfspaces.push_back({g, min_over(corners, g)});
  }
  // Generator × edge planes that support both C and F (the prisms' walls between pyramid facets).
  for (const Vec3q& r : pyramid.generators) {
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Vec3q e = corners[(k + 1) % corners.size()] - corners[k];
      Vec3q g = cross(r, e);  // never zero: r·N != 0 and e·N = 0
      if (!in_dual(g, s, pyramid.generators)) g = -g;
      if (!in_dual(g, s, pyramid.generators)) continue;
      const Rational b = dot(g, corners[k]);
      if (min_over(corners, g) != b) continue;
      // g is a facet normal of C when it is orthogonal to a second generator: already listed.
      std::size_t orthogonal = 0;
      for (const Vec3q& q : pyramid.generators) orthogonal += sgn(dot(g, q)) == 0;
      if (orthogonal > 1) continue;
      const Vec3q p = primitive_integer_vector(g);
      out.halfspaces.push_back({p, dot(p, corners[k])});
    }
  }
  return out;
}

Location locate(const FacetedVolume& volume, const Vec3q& x) {
  bool tight = false;
  for (const HalfSpace& h : volume.halfspaces) {
    const int c = cmp(dot(h.normal, x), h.offset);
    if (c < 0) return Location::outside;
    tight = tight || c == 0;
  }
  return tight ? Location::boundary : Location::inside;
}

FacetedUnionVolumes::FacetedUnionVolumes(const Polyhedron& polyhedron, const Rational& mu, std::size_t facets,
                                         PyramidKind kind)
    : facets_(facets), kind_(kind) {
  for (std::size_t i = 0; i < polyhedron.faces.size(); ++i) {
    const FacetedPyramid pyramid = faceted_pyramid(polyhedron.faces[i].normal, mu, facets, kind);
    volumes_.push_back(faceted_volume(polyhedron, i, Side::above, pyramid));
    volumes_.push_back(faceted_volume(polyhedron, i, Side::below, pyramid));
  }
}

}  // namespace regrasp
