#include "quadric/certificates/no_interior_certificate.h"

#include "core/rational_math.h"
#include "quadric/certificates/dual_certificate.h"
#include "quadric/faceted/piece_lp.h"

#include <algorithm>
#include <cmath>

namespace regrasp {

std::optional<DualCertificate> same_face_certificate(const Polyhedron& polyhedron, const std::vector<PieceFace>& piece) {
  for (std::size_t i = 0; i < piece.size(); ++i)
    for (std::size_t j = i + 1; j < piece.size(); ++j)
      if (piece[i].face == piece[j].face && piece[i].side != piece[j].side) {
        DualCertificate c;
        c.w.assign(piece.size(), Vec3q{});
        const Vec3q& n = polyhedron.faces[piece[i].face].normal;
        c.w[i] = Rational(-static_cast<int>(piece[i].side)) * n;
        c.w[j] = Rational(-static_cast<int>(piece[j].side)) * n;
        return c;
      }
  return std::nullopt;
}

std::optional<DualCertificate> two_face_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                    const std::vector<PieceFace>& piece) {
  const Rational mu2 = mu * mu;
  for (std::size_t i = 0; i < piece.size(); ++i)
    for (std::size_t j = i + 1; j < piece.size(); ++j) {
      if (piece[i].face == piece[j].face) continue;
      const Face &fi = polyhedron.faces[piece[i].face], &fj = polyhedron.faces[piece[j].face];
      const bool share = std::any_of(fi.vertices.begin(), fi.vertices.end(), [&](std::size_t v) {
        return std::any_of(fj.vertices.begin(), fj.vertices.end(),
                           [&](std::size_t u) { return polyhedron.vertices[u] == polyhedron.vertices[v]; });
      });
      if (!share) continue;
      const Vec3q &Ni = fi.normal, &Nj = fj.normal;
      // (1+mu²)(w·N)² − mu²|w|²|N|² as c0 + c1 t + c2 t², for N = Ni, Nj.
      std::vector<Rational> roots_exact;
      std::vector<double> roots;
      for (const Vec3q* N : {&Ni, &Nj}) {
        const Rational a = dot(Ni, *N), b = dot(Nj, *N), nn = dot(*N, *N);
        const Rational c0 = (1 + mu2) * a * a - mu2 * dot(Ni, Ni) * nn;
        const Rational c1 = (1 + mu2) * 2 * a * b - mu2 * 2 * dot(Ni, Nj) * nn;
        const Rational c2 = (1 + mu2) * b * b - mu2 * dot(Nj, Nj) * nn;
        if (sgn(b) != 0) roots_exact.push_back(-a / b);  // the linear condition's root, w·N = 0
        if (sgn(c2) == 0) {
          if (sgn(c1) != 0) roots_exact.push_back(-c0 / c1);
          continue;
        }
        const Rational disc = c1 * c1 - 4 * c2 * c0;
        if (sgn(disc) < 0) continue;
        if (const std::optional<Rational> r = rational_sqrt(disc)) {
          for (const Rational& sq : {*r, Rational(-*r)}) roots_exact.push_back((-c1 + sq) / (2 * c2));
        } else {
          const double sd = std::sqrt(disc.get_d());
          for (double sq : {sd, -sd}) roots.push_back((-c1.get_d() + sq) / (2 * c2.get_d()));
        }
      }
      for (const Rational& r : roots_exact) roots.push_back(r.get_d());
      std::sort(roots.begin(), roots.end());
      std::vector<Rational> ts = roots_exact;
      for (std::size_t k = 0; k + 1 < roots.size(); ++k) ts.push_back(Rational((roots[k] + roots[k + 1]) / 2));
      if (!roots.empty()) {
        ts.push_back(Rational(roots.front() - 1));
        ts.push_back(Rational(roots.back() + 1));
      }
      std::vector<Vec3q> ws = {Nj, -Nj};
      for (const Rational& t : ts)
        for (int sign : {1, -1}) ws.push_back(Rational(sign) * (Ni + t * Nj));
      for (const Vec3q& w : ws) {
        if (w == Vec3q{}) continue;
        DualCertificate c{std::vector<Vec3q>(piece.size())};
        c.w[i] = w;
        c.w[j] = -w;
        if (check_dual_certificate(polyhedron, mu, piece, c) != DualCheck::invalid) return c;
      }
    }
  return std::nullopt;
}

std::optional<DualCertificate> outer_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                 const std::vector<FacetedUnionVolumes>& outer, DualCheck want,
                                                 const std::vector<PieceFace>& piece) {
  for (const FacetedUnionVolumes& level : outer) {
    std::vector<const FacetedVolume*> volumes;
    for (const PieceFace& f : piece) volumes.push_back(&level.volume(f.face, f.side));
    const PieceSolution s = solve_piece(volumes);
    if (s.status == PieceStatus::interior) return std::nullopt;  // finer pyramids could still settle it, but
    if (want == DualCheck::proves_empty && s.status != PieceStatus::empty) continue;
    const DualCertificate c = dual_certificate(volumes, s.multipliers);
    if (check_dual_certificate(polyhedron, mu, piece, c) == want) return c;
  }
  return std::nullopt;
}

std::optional<DualCertificate> no_interior_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                       const std::vector<FacetedUnionVolumes>& outer,
                                                       const std::vector<PieceFace>& piece) {
  if (auto c = same_face_certificate(polyhedron, piece))
    if (check_dual_certificate(polyhedron, mu, piece, *c) == DualCheck::proves_no_interior) return c;
  if (auto c = two_face_certificate(polyhedron, mu, piece)) return c;
  return outer_certificate(polyhedron, mu, outer, DualCheck::proves_no_interior, piece);
}

std::optional<DualCertificate> tangent_plane_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                         const std::vector<TangentPlane>& planes,
                                                         const std::vector<PieceFace>& piece) {
  for (const TangentPlane& t : planes)
    for (std::size_t i = 0; i < piece.size(); ++i)
      for (std::size_t j = 0; j < piece.size(); ++j) {
        if (piece[i].face != t.first || piece[j].face != t.second) continue;
        for (int sign : {1, -1}) {
          DualCertificate c{std::vector<Vec3q>(piece.size())};
          c.w[i] = Rational(sign) * t.normal;
          c.w[j] = Rational(-sign) * t.normal;
          if (check_dual_certificate(polyhedron, mu, piece, c) == DualCheck::proves_no_interior) return c;
        }
      }
  return std::nullopt;
}

}  // namespace regrasp
