// Interval evaluation (CGAL::Interval_nt, rounding upward) of the conditions of check_dual_certificate.
#include "quadric/certificates/certificate_filter.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

namespace regrasp {
namespace {

using Interval = CGAL::Interval_nt<false>;  // needs CGAL::Protect_FPU_rounding in scope

}  // namespace

DualCertificate dual_certificate(const std::vector<IntegerVector>& w) {
  DualCertificate c;
  for (const IntegerVector& v : w)
    c.w.push_back({Rational(static_cast<long>(v[0])), Rational(static_cast<long>(v[1])), Rational(static_cast<long>(v[2]))});
  return c;
}

DualCertificateFilter::DualCertificateFilter(const Polyhedron& polyhedron, const Rational& mu) {
  auto bounds = [](const Rational& q) {
    const std::pair<double, double> i = CGAL::to_interval(q);
    return Bounds{i.first, i.second};
  };
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f) {
    const Face& face = polyhedron.faces[f];
    FaceData d;
    d.normal = {bounds(face.normal.x), bounds(face.normal.y), bounds(face.normal.z)};
    d.normal_sq = bounds(squared_length(face.normal));
    for (std::size_t k = 0; k < face.vertices.size(); ++k) {
      const Vec3q& v = face_vertex(polyhedron, f, k);
      d.corners.push_back({bounds(v.x), bounds(v.y), bounds(v.z)});
    }
    faces_.push_back(std::move(d));
  }
  mu_sq_ = bounds(mu * mu);
  one_plus_mu_sq_ = bounds(1 + mu * mu);
}

bool DualCertificateFilter::proves_empty(const std::vector<PieceFace>& piece, const std::vector<IntegerVector>& w) const {
  if (w.size() != piece.size() || piece.empty()) return false;
  for (int c = 0; c < 3; ++c) {
    std::int64_t total = 0;
    for (const IntegerVector& v : w) total += v[c];
    if (total != 0) return false;
  }
  auto interval = [](const Bounds& b) { return Interval(b.lo, b.hi); };
  CGAL::Protect_FPU_rounding<true> upward;
  Interval sigma(0);
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const FaceData& f = faces_[piece[i].face];
    const Interval wx(static_cast<double>(w[i][0])), wy(static_cast<double>(w[i][1])), wz(static_cast<double>(w[i][2]));
    const Interval wn = wx * interval(f.normal[0]) + wy * interval(f.normal[1]) + wz * interval(f.normal[2]);
    // Polar cone of s K: -s w·N >= 0 and (1 + mu^2)(w·N)^2 >= mu^2 |w|^2 |N|^2.
    const Interval side = piece[i].side == Side::above ? -wn : wn;
    if (!(side.inf() >= 0)) return false;
    const Interval polar = interval(one_plus_mu_sq_) * CGAL::square(wn) -
                           interval(mu_sq_) * (CGAL::square(wx) + CGAL::square(wy) + CGAL::square(wz)) *
                               interval(f.normal_sq);
    if (!(polar.inf() >= 0)) return false;
    Interval best = wx * interval(f.corners[0][0]) + wy * interval(f.corners[0][1]) + wz * interval(f.corners[0][2]);
    for (std::size_t k = 1; k < f.corners.size(); ++k)
      best = CGAL::max(best, wx * interval(f.corners[k][0]) + wy * interval(f.corners[k][1]) +
                                 wz * interval(f.corners[k][2]));
    sigma += best;
  }
  return sigma.sup() < 0;
}

}  // namespace regrasp
