#include "core/face_crossing.h"

#include "core/face_geometry.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <limits>
#include <tuple>

namespace regrasp {
namespace {

using FaceBox = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

std::vector<Vec3q> points_of(const std::vector<Vec3q>& vertices, const Face& f) {
  std::vector<Vec3q> p;
  for (std::size_t v : f.vertices) p.push_back(vertices[v]);
  return p;
}

bool is_edge_of(const Face& f, std::size_t u, std::size_t v) {
  const auto& vs = f.vertices;
  for (std::size_t k = 0; k < vs.size(); ++k) {
    const std::size_t a = vs[k], b = vs[(k + 1) % vs.size()];
    if ((a == u && b == v) || (a == v && b == u)) return true;
  }
  return false;
}

// Whether polygon f (points p) lies on one closed side of the plane (normal, through on_plane) and
// meets it at shared vertices only; then it meets any face in that plane at most there.
bool touches_plane_only_at(const std::vector<Vec3q>& p, const Face& f, const std::vector<std::size_t>& shared,
                           const Vec3q& normal, const Vec3q& on_plane) {
  int side = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int s = sgn(dot(normal, p[k] - on_plane));
    if (s == 0) {
      if (std::find(shared.begin(), shared.end(), f.vertices[k]) == shared.end()) return false;
    } else if (side == -s) {
      return false;
    } else {
      side = s;
    }
  }
  return side != 0;
}

struct Interval {
  Rational lo, hi;
};

// The values of direction·x over the part of polygon `p` on the plane (normal, through `on_plane`),
// or nullopt if the polygon misses the plane. (The part is a segment: the polygon is convex.)
std::optional<Interval> cut_by_plane(const std::vector<Vec3q>& p, const Vec3q& normal, const Vec3q& on_plane,
                                     const Vec3q& direction) {
  std::vector<Rational> height;
  for (const Vec3q& x : p) height.push_back(dot(normal, x - on_plane));
  std::optional<Interval> cut;
  auto add = [&](const Vec3q& x) {
    const Rational s = dot(direction, x);
    if (!cut) cut = Interval{s, s};
    cut->lo = std::min(cut->lo, s);
    cut->hi = std::max(cut->hi, s);
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t l = (k + 1) % p.size();
    if (sgn(height[k]) == 0) add(p[k]);
    if (sgn(height[k]) * sgn(height[l]) < 0) {
      const Rational t = height[k] / (height[k] - height[l]);
      add(p[k] + t * (p[l] - p[k]));
    }
  }
  return cut;
}

// The values of axis·x over the polygon.
Interval extent(const std::vector<Vec3q>& polygon, const Vec3q& axis) {
  Interval range;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    Rational s = dot(axis, polygon[k]);
    if (k == 0 || s < range.lo) range.lo = s;
    if (k == 0 || s > range.hi) range.hi = std::move(s);
  }
  return range;
}

// Coplanar convex polygons: their interiors are disjoint iff some edge line of either polygon has
// the two on opposite closed sides (the Minkowski difference's edges are parallel to their edges).
// `strict` asks for an open gap instead (the polygons do not even touch).
bool coplanar_separated(const std::vector<Vec3q>& p, const std::vector<Vec3q>& q, const Vec3q& normal, bool strict) {
  for (const auto* polygon : {&p, &q})
    for (std::size_t k = 0; k < polygon->size(); ++k) {
      const Vec3q axis = cross(normal, (*polygon)[(k + 1) % polygon->size()] - (*polygon)[k]);
      const Interval pi = extent(p, axis), qi = extent(q, axis);
      if (strict ? (pi.hi < qi.lo || qi.hi < pi.lo) : (pi.hi <= qi.lo || qi.hi <= pi.lo)) return true;
    }
  return false;
}

// A double box enclosing the face (CGAL's to_interval rounds outward): candidate pairs only, every
// decision is exact.
FaceBox box_of(const std::vector<Vec3q>& vertices, const Face& f, std::size_t id) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = std::numeric_limits<double>::infinity(), hi[k] = -lo[k];
  for (std::size_t v : f.vertices) {
    const Vec3q& x = vertices[v];
    const Rational* c[3] = {&x.x, &x.y, &x.z};
    for (int k = 0; k < 3; ++k) {
      const auto [l, h] = CGAL::to_interval(*c[k]);
      lo[k] = std::min(lo[k], l);
      hi[k] = std::max(hi[k], h);
    }
  }
  return FaceBox(lo, hi, id);
}

}  // namespace

bool faces_cross(const std::vector<Vec3q>& vertices, const Face& a, const Face& b) {
  std::vector<std::size_t> shared;
  for (std::size_t v : a.vertices)
    if (std::find(b.vertices.begin(), b.vertices.end(), v) != b.vertices.end()) shared.push_back(v);
  if (shared.size() > 2 || (shared.size() == 2 && !(is_edge_of(a, shared[0], shared[1]) && is_edge_of(b, shared[0], shared[1]))))
    return true;
  // Strictly convex faces sharing an edge meet in exactly that edge (they lie on opposite sides of
  // it, or in different planes through it); folds are excluded by the precondition.
  if (shared.size() == 2) return false;
  const std::vector<Vec3q> p = points_of(vertices, a), q = points_of(vertices, b);
  const Vec3q line = cross(a.normal, b.normal);
  if (is_zero(line)) {
    if (sgn(dot(a.normal, q[0] - p[0])) != 0) return false;  // parallel planes
    return !coplanar_separated(p, q, a.normal, shared.empty());
  }
  if (touches_plane_only_at(p, a, shared, b.normal, q[0]) || touches_plane_only_at(q, b, shared, a.normal, p[0]))
    return false;
  const auto cut_a = cut_by_plane(p, b.normal, q[0], line);
  const auto cut_b = cut_by_plane(q, a.normal, p[0], line);
  if (!cut_a || !cut_b) return false;
  const Rational lo = std::max(cut_a->lo, cut_b->lo), hi = std::min(cut_a->hi, cut_b->hi);
  if (lo > hi) return false;
  // Both planes hold the shared vertices, so they lie on the line; the faces may meet in their hull.
  if (shared.empty()) return true;
  Rational s_lo = dot(line, vertices[shared[0]]), s_hi = s_lo;
  for (std::size_t v : shared) s_lo = std::min(s_lo, dot(line, vertices[v])), s_hi = std::max(s_hi, dot(line, vertices[v]));
  return lo < s_lo || hi > s_hi;
}

std::optional<std::pair<std::size_t, std::size_t>> first_face_crossing(const std::vector<Vec3q>& vertices,
                                                                       const std::vector<Face>& faces) {
  std::vector<FaceBox> boxes;
  for (std::size_t f = 0; f < faces.size(); ++f) boxes.push_back(box_of(vertices, faces[f], f));
  std::optional<std::pair<std::size_t, std::size_t>> first;
  auto test_pair = [&](const FaceBox& a, const FaceBox& b) {
    const std::size_t i = std::min(a.info(), b.info()), j = std::max(a.info(), b.info());
    if (first && std::tie(j, i) >= std::tie(first->second, first->first)) return;
    if (faces_cross(vertices, faces[i], faces[j])) first = std::pair{i, j};
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test_pair, std::ptrdiff_t(10),
                                CGAL::Box_intersection_d::CLOSED);
  return first;
}

}  // namespace regrasp
