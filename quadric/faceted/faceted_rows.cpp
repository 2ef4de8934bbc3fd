#include "quadric/faceted/faceted_rows.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regrasp {
namespace {

constexpr double kMargin = 0x1p-20;  // the pyramid's distance from the cone, relative
constexpr double kTolerance = 1e-12;

Vec3d to_double(const Vec3q& v) { return {v.x.get_d(), v.y.get_d(), v.z.get_d()}; }
Vec3d unit(const Vec3d& v) { return (1 / std::sqrt(dot(v, v))) * v; }

}  // namespace

FacetedRows faceted_rows(const LpFrame& frame, const Polyhedron& polyhedron, std::size_t face, Side side, double mu,
                         std::size_t m, PyramidKind kind) {
  const double s = static_cast<double>(side);
  const Face& f = polyhedron.faces[face];
  std::vector<Vec3d> corners;  // in the frame: x' = (x - c) / L
  for (std::size_t k = 0; k < f.vertices.size(); ++k)
    corners.push_back((1 / frame.scale_d) * (to_double(face_vertex(polyhedron, face, k)) - frame.centre_d));
  const Vec3d n = unit(to_double(f.normal));
  Vec3d axis{1, 0, 0};
  if (std::fabs(n.y) <= std::fabs(n.x) && std::fabs(n.y) <= std::fabs(n.z)) axis = {0, 1, 0};
  else if (std::fabs(n.z) <= std::fabs(n.x) && std::fabs(n.z) <= std::fabs(n.y)) axis = {0, 0, 1};
  const Vec3d u = unit(cross(n, axis)), w = cross(n, u);
  const double pi = std::numbers::pi;
  const double rho = kind == PyramidKind::inner ? mu * (1 - kMargin) : mu / std::cos(pi / static_cast<double>(m)) * (1 + kMargin);
  std::vector<Vec3d> gen;  // generators of sC
  for (std::size_t k = 0; k < m; ++k) {
    const double phi = 2 * pi * static_cast<double>(k) / static_cast<double>(m);
    gen.push_back(s * (n + rho * (std::cos(phi) * u + std::sin(phi) * w)));
  }
  FacetedRows out;
  auto add = [&](Vec3d g, RowKind kind) {  // g·x' >= min_F g·v, scaled to |g|_1 = 1
    g = (1 / (std::fabs(g.x) + std::fabs(g.y) + std::fabs(g.z))) * g;
    double b = dot(g, corners[0]);
    for (const Vec3d& v : corners) b = std::min(b, dot(g, v));
    out.rows.push_back({{g.x, g.y, g.z}, b});
    out.kinds.push_back(kind);
  };
  add(s * n, {RowKind::Type::face_plane});
  for (std::size_t k = 0; k < m; ++k) {
    Vec3d g = cross(gen[k], gen[(k + 1) % m]);
    if (dot(g, s * n) < 0) g = -g;
    add(g, {RowKind::Type::facet});
  }
  // Generator x edge planes supporting both sC and F (the edge minimises g). A plane through the extreme
  // ray r_j supports the convex cone sC iff both neighbouring generators lie strictly on its side (a
  // neighbour on the plane makes it a pyramid facet, listed already).
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Vec3d e = corners[(k + 1) % corners.size()] - corners[k];
      Vec3d g = unit(cross(gen[j], e));
      const double before = dot(g, unit(gen[(j + m - 1) % m])), after = dot(g, unit(gen[(j + 1) % m]));
      if (before < 0 && after < 0) g = -g;
      else if (!(before > 0 && after > 0)) continue;
      if (std::fmin(std::fabs(before), std::fabs(after)) <= kTolerance) continue;
      const double b = dot(g, corners[k]);
      bool minimal = true;
      for (const Vec3d& v : corners) minimal = minimal && dot(g, v) >= b - kTolerance * (1 + std::fabs(b));
      if (minimal) add(g, {RowKind::Type::edge, k});
    }
  return out;
}

HalfSpace exact_row(const LpRow& row, const RowKind& kind, const Polyhedron& polyhedron, std::size_t face, Side side) {
  const Face& f = polyhedron.faces[face];
  Vec3q g{rational_from_double(row.a[0]), rational_from_double(row.a[1]), rational_from_double(row.a[2])};
  if (kind.type == RowKind::Type::face_plane) {
    g = Rational(static_cast<int>(side)) * f.normal;
  } else if (kind.type == RowKind::Type::edge) {
    const Vec3q e = face_vertex(polyhedron, face, kind.edge + 1) - face_vertex(polyhedron, face, kind.edge);
    g = g - Rational(dot(g, e) / squared_length(e)) * e;
  }
  Rational b = dot(g, face_vertex(polyhedron, face, 0));
  for (std::size_t k = 1; k < f.vertices.size(); ++k) b = std::min(b, Rational(dot(g, face_vertex(polyhedron, face, k))));
  return {g, b};
}

}  // namespace regrasp
