#include "quadric/boundary_patches.h"

#include "core/precondition.h"

#include <string>

namespace regrasp {
namespace {

Mat3q outer(const Vec3q& a, const Vec3q& b, const Rational& s) {
  return {{{s * a.x * b.x, s * a.x * b.y, s * a.x * b.z},
           {s * a.y * b.x, s * a.y * b.y, s * a.y * b.z},
           {s * a.z * b.x, s * a.z * b.y, s * a.z * b.z}}};
}

Mat3q plus(const Mat3q& P, const Mat3q& Q) {
  Mat3q R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = P[i][j] + Q[i][j];
  return R;
}

Quadric negated(const Quadric& q) { return Rational(-1) * q; }

}  // namespace

PieceBoundary piece_boundary(const Polyhedron& p, std::size_t face, const Rational& mu, Side side) {
  REGRASP_PRECONDITION(face < p.faces.size(), "face " + std::to_string(face) + " does not exist");
  REGRASP_PRECONDITION(sgn(mu) > 0, "mu must be > 0, got " + to_string(mu));
  PieceBoundary b;
  b.face = face;
  b.side = side;
  b.mu = mu;
  b.normal = p.faces[face].normal;
  const std::size_t n = p.faces[face].vertices.size();
  for (std::size_t k = 0; k < n; ++k) b.vertices.push_back(face_vertex(p, face, k));
  const Vec3q& N = b.normal;
  const Rational s = side == Side::above ? 1 : -1;
  const Rational N2 = squared_length(N);
  const Rational mu2 = mu * mu;
  b.height = affine(s * N, b.vertices[0]);

  for (std::size_t k = 0; k < n; ++k) {
    const Vec3q& v = b.vertices[k];
    const Vec3q& w = b.vertices[(k + 1) % n];
    const Vec3q e = w - v;
    const Vec3q m = cross(N, e);
    b.outward.push_back(affine(m, v));
    b.from_start.push_back(affine(e, v));
    b.to_end.push_back(affine(-e, w));
  }

  b.face_patch = {PatchKind::face, 0, negated(b.height), {}};
  for (std::size_t k = 0; k < n; ++k) b.face_patch.bounds.push_back(negated(b.outward[k]));

  // Cone k: |π(x) − v|² = mu² h², i.e. |N|²|x−v|² − (1+mu²)((x−v)·N)² = 0, on its vertex region.
  const Mat3q cone_matrix = plus(outer({1, 0, 0}, {1, 0, 0}, N2), plus(outer({0, 1, 0}, {0, 1, 0}, N2),
      plus(outer({0, 0, 1}, {0, 0, 1}, N2), outer(N, N, -(1 + mu2)))));
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t before = (k + n - 1) % n;
    b.cones.push_back({PatchKind::vertex_cone, k, centred(cone_matrix, b.vertices[k]),
                       {b.height, negated(b.to_end[before]), negated(b.from_start[k])}});
  }
  // Strip k: dist(π(x), edge line) = mu h, i.e. ((x−v)·m)² − mu²|e|²((x−v)·N)² = 0 (|m|² = |N|²|e|²),
  // on the half where (x−v)·m ≥ 0 and s h ≥ 0, between the perpendicular planes at the edge's ends.
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3q e = b.vertices[(k + 1) % n] - b.vertices[k];
    const Vec3q m = cross(N, e);
    const Mat3q strip_matrix = plus(outer(m, m, 1), outer(N, N, -mu2 * squared_length(e)));
    b.strips.push_back({PatchKind::edge_strip, k, centred(strip_matrix, b.vertices[k]),
                        {b.height, b.outward[k], b.from_start[k], b.to_end[k]}});
  }
  // Face edge k = face plane ∩ the plane through the edge perpendicular to F. The rays at v_k lie in the
  // planes through v_k perpendicular to e_{k−1} and e_k, each cutting the cone in two generator lines.
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t before = (k + n - 1) % n;
    b.curves.push_back({CurveKind::face_edge, k, k, {b.height, b.outward[k]}, {b.from_start[k], b.to_end[k]}});
    b.curves.push_back({CurveKind::generator_ray, k, before, {b.cones[k].surface, b.to_end[before]},
                        {b.height, b.outward[before]}});
    b.curves.push_back({CurveKind::generator_ray, k, k, {b.cones[k].surface, b.from_start[k]},
                        {b.height, b.outward[k]}});
  }
  return b;
}

}  // namespace regrasp
