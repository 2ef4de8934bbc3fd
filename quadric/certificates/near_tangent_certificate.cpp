#include "quadric/certificates/near_tangent_certificate.h"

#include "core/rational_math.h"

namespace regrasp {
namespace {

// √q when it is rational, else the least k / (den(q) 2^64) above it (k integer), for rational q ≥ 0.
Rational sqrt_above(const Rational& q) {
  if (const std::optional<Rational> r = rational_sqrt(q)) return *r;
  return sqrt_bracket(q, 64).second;
}

// h − t s N with t ≥ mu|h|/|N|: in the polar cone of sK ((1+mu²)(w·N)² ≥ mu²|w|²|N|² ⟺ t|N| ≥ mu|h|).
Vec3q polar_generator(const Vec3q& h, const Vec3q& N, const Rational& mu, Side side) {
  const Rational t = mu * sqrt_above(dot(h, h) / dot(N, N));
  return h - (t * Rational(static_cast<int>(side))) * N;
}

}  // namespace

std::optional<DualCertificate> near_tangent_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                        const std::vector<PieceFace>& piece) {
  for (std::size_t i = 0; i < piece.size(); ++i)
    for (std::size_t j = 0; j < piece.size(); ++j) {
      if (piece[i].face == piece[j].face) continue;
      const Face &fi = polyhedron.faces[piece[i].face], &fj = polyhedron.faces[piece[j].face];
      const Vec3q& N = fi.normal;
      std::vector<Vec3q> aims;  // azimuths h ⊥ N: edge normals of F_i, and F_i's corners towards F_j's
      const std::size_t n = fi.vertices.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3q& v = polyhedron.vertices[fi.vertices[k]];
        aims.push_back(cross(N, polyhedron.vertices[fi.vertices[(k + 1) % n]] - v));
        for (std::size_t u : fj.vertices) {
          const Vec3q d = polyhedron.vertices[u] - v;
          aims.push_back(d - (dot(d, N) / dot(N, N)) * N);
        }
      }
      for (const Vec3q& h : aims) {
        if (h == Vec3q{}) continue;
        DualCertificate c{std::vector<Vec3q>(piece.size())};
        c.w[i] = polar_generator(h, N, mu, piece[i].side);
        c.w[j] = -c.w[i];
        if (check_dual_certificate(polyhedron, mu, piece, c) == DualCheck::proves_empty) return c;
      }
    }
  return std::nullopt;
}

}  // namespace regrasp
