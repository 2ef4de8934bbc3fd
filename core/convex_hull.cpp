#include "core/convex_hull.h"

#include "core/errors.h"
#include "core/make_polyhedron.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <map>

namespace regrasp {
namespace {

// mpq_class itself as the field: input rationals enter CGAL and leave it unchanged.
using Kernel = CGAL::Simple_cartesian<Rational>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Facets = std::vector<std::vector<std::size_t>>;

bool lexicographically_less(const Vec3q& a, const Vec3q& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// Four affinely independent points exist iff the hull is a solid; checked before CGAL is asked,
// because convex_hull_3 answers a coplanar set with a flat mesh rather than an error.
bool spans_volume(const std::vector<Vec3q>& points) {
  if (points.size() < 4) return false;
  const Vec3q& o = points[0];
  std::size_t i = 1;
  while (i < points.size() && points[i] == o) ++i;
  if (i == points.size()) return false;
  const Vec3q u = points[i] - o;
  std::size_t j = i + 1;
  while (j < points.size() && squared_length(cross(u, points[j] - o)) == 0) ++j;
  if (j == points.size()) return false;
  const Vec3q n = cross(u, points[j] - o);
  for (std::size_t k = j + 1; k < points.size(); ++k)
    if (dot(n, points[k] - o) != 0) return true;
  return false;
}

// Rotates each facet to start at its smallest vertex (keeping the cyclic order), then sorts them:
// a canonical facet list that does not depend on how CGAL triangulated or ordered the hull.
Facets canonical(Facets facets) {
  for (auto& f : facets) std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  std::sort(facets.begin(), facets.end());
  return facets;
}

}  // namespace

Polyhedron convex_hull_polyhedron(const std::vector<Vec3q>& points) {
  if (!spans_volume(points))
    throw InputError("convex hull: " + std::to_string(points.size()) +
                     " points do not span a volume (fewer than four, or all coplanar)");
  std::vector<Point> cgal_points;
  cgal_points.reserve(points.size());
  for (const Vec3q& p : points) cgal_points.emplace_back(p.x, p.y, p.z);
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);

  // Hull vertices numbered by their first occurrence in the input.
  auto by_coordinates = [](const Vec3q& a, const Vec3q& b) { return lexicographically_less(a, b); };
  std::map<Vec3q, std::size_t, decltype(by_coordinates)> first_index(by_coordinates);
  for (std::size_t i = 0; i < points.size(); ++i) first_index.emplace(points[i], i);
  std::vector<std::size_t> input_index;  // per mesh vertex
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    input_index.push_back(first_index.at(Vec3q{p.x(), p.y(), p.z()}));
  }
  std::vector<std::size_t> order(input_index);
  std::sort(order.begin(), order.end());
  std::vector<Vec3q> vertices;
  for (std::size_t i : order) vertices.push_back(points[i]);
  auto hull_index = [&](Mesh::Vertex_index v) {
    return static_cast<std::size_t>(
        std::lower_bound(order.begin(), order.end(), input_index[v.idx()]) - order.begin());
  };

  Facets triangles;
  for (Mesh::Face_index f : mesh.faces()) {
    std::vector<std::size_t> triangle;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      triangle.push_back(hull_index(v));
    triangles.push_back(std::move(triangle));
  }
  const Polyhedron merged =
      make_polyhedron(vertices, canonical(std::move(triangles)), "convex hull", {.merge_coplanar = true});
  Facets polygons;
  for (const Face& face : merged.faces) polygons.push_back(face.vertices);
  return make_polyhedron(merged.vertices, canonical(std::move(polygons)), "convex hull");
}

}  // namespace regrasp
