#include "quadric/certificates/edge_certificate.h"

#include "core/rational_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regrasp {
namespace {

Vec3d to_double(const Vec3q& v) { return {v.x.get_d(), v.y.get_d(), v.z.get_d()}; }
Vec3d unit(const Vec3d& v) { return (1 / std::sqrt(dot(v, v))) * v; }

// The shared edge of two faces as polyhedron vertex indices, if they share exactly two vertices.
std::optional<std::pair<std::size_t, std::size_t>> shared_edge(const Polyhedron& p, std::size_t a, std::size_t b) {
  std::vector<std::size_t> common;
  for (std::size_t u : p.faces[a].vertices)
    if (std::find(p.faces[b].vertices.begin(), p.faces[b].vertices.end(), u) != p.faces[b].vertices.end())
      common.push_back(u);
  if (common.size() != 2) return std::nullopt;
  return std::pair{common[0], common[1]};
}

// A point of face f off the line of its edge (p, q): a corner that is neither.
Vec3q off_edge_corner(const Polyhedron& poly, std::size_t f, std::size_t p, std::size_t q) {
  for (std::size_t v : poly.faces[f].vertices)
    if (v != p && v != q) return poly.vertices[v];
  return poly.vertices[p];
}

// w = cos g u + sin g v scaled by 2^30 and rounded to integers.
Vec3q rounded_direction(const Vec3d& d) {
  auto r = [](double c) { return Rational(std::nearbyint(std::ldexp(c, 30))); };
  return {r(d.x), r(d.y), r(d.z)};
}

// The middle of the arc of directions w ⊥ e admissible for (i, j): inside both polar cones and with both
// face conditions, each an arc cos(g - centre) >= c; nullopt if the arcs leave (numerically) nothing.
std::optional<Vec3d> admissible_middle(const Vec3d& ni, int si, const Vec3d& nj, int sj, const Vec3d& di,
                                       const Vec3d& dj, const Vec3d& e, double mu) {
  const Vec3d u = unit(ni), v = unit(cross(unit(e), u));
  const double sin_theta = mu / std::sqrt(1 + mu * mu);
  auto angle = [&](const Vec3d& d) { return std::atan2(dot(d, v), dot(d, u)); };
  // (centre direction, cosine bound): angle(w, -s_i N_i) <= 90° - theta, angle(w, s_j N_j) <= 90° - theta,
  // w·d_i <= 0, w·d_j >= 0.
  const std::pair<Vec3d, double> arcs[] = {
      {-static_cast<double>(si) * ni, sin_theta}, {static_cast<double>(sj) * nj, sin_theta}, {-di, 0.0}, {dj, 0.0}};
  const double reference = angle(arcs[0].first);
  double lo = -1e300, hi = 1e300;
  for (const auto& [centre, c] : arcs) {
    double offset = angle(centre) - reference;
    while (offset > std::numbers::pi) offset -= 2 * std::numbers::pi;
    while (offset <= -std::numbers::pi) offset += 2 * std::numbers::pi;
    const double half = std::acos(c);
    lo = std::max(lo, offset - half);
    hi = std::min(hi, offset + half);
  }
  if (!(hi - lo > 1e-9)) return std::nullopt;
  const double g = reference + (lo + hi) / 2;
  return std::cos(g) * u + std::sin(g) * v;
}

}  // namespace

std::optional<DualCertificate> edge_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                const std::vector<PieceFace>& piece) {
  for (std::size_t i = 0; i < piece.size(); ++i)
    for (std::size_t j = i + 1; j < piece.size(); ++j) {
      const std::size_t fi = piece[i].face, fj = piece[j].face;
      if (fi == fj) continue;
      const auto edge = shared_edge(polyhedron, fi, fj);
      if (!edge) continue;
      const Vec3q& p = polyhedron.vertices[edge->first];
      const Vec3q e = polyhedron.vertices[edge->second] - p;
      const Vec3q &ni = polyhedron.faces[fi].normal, &nj = polyhedron.faces[fj].normal;
      std::vector<Vec3q> candidates{ni, -ni, nj, -nj};
      const Rational e2 = squared_length(e);
      if (const std::optional<Rational> root = rational_sqrt(e2)) {
        const Rational& length = *root;
        for (const Vec3q* n : {&ni, &nj})
          for (int s : {1, -1}) {
            const Vec3q w = Rational(mu * length) * *n + Rational(s) * cross(*n, e);
            candidates.push_back(w);
            candidates.push_back(-w);
          }
      }
      // In-plane directions into each face, away from the edge.
      Vec3q di = cross(e, ni), dj = cross(e, nj);
      if (sgn(dot(di, off_edge_corner(polyhedron, fi, edge->first, edge->second) - p)) < 0) di = -di;
      if (sgn(dot(dj, off_edge_corner(polyhedron, fj, edge->first, edge->second) - p)) < 0) dj = -dj;
      if (const auto middle = admissible_middle(to_double(ni), static_cast<int>(piece[i].side), to_double(nj),
                                                static_cast<int>(piece[j].side), to_double(di), to_double(dj),
                                                to_double(e), mu.get_d()))
        candidates.push_back(rounded_direction(*middle));
      for (const Vec3q& w : candidates) {
        DualCertificate c;
        c.w.assign(piece.size(), Vec3q{});
        c.w[i] = w;
        c.w[j] = -w;
        if (check_dual_certificate(polyhedron, mu, piece, c) == DualCheck::proves_no_interior) return c;
      }
    }
  return std::nullopt;
}

}  // namespace regrasp
