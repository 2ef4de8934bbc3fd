// sigma = min over facets of |D| / |sum_j L_j C_j| (papers/theta-spanning.md), in CGAL intervals.
#include "core/spanning_margin.h"

#include "core/combos.h"
#include "core/tetrahedron_facets.h"
#include "core/theta_spanning.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <stdexcept>

namespace regrasp {
namespace {

using Interval = CGAL::Interval_nt<false>;
using Vec3i = Vec3<Interval>;

struct IntervalNormal {
  Vec3i n;
  Interval length;
};

IntervalNormal interval_normal(const Vec3q& n) {
  IntervalNormal r;
  r.n = convert<Interval>(n, [](const Rational& q) { return Interval(CGAL::to_interval(q)); });
  Interval p(CGAL::to_interval(Rational(squared_length(n))));
  CGAL::Protect_FPU_rounding<true> upward;
  r.length = CGAL::sqrt(p);
  return r;
}

// Distance from the origin to the plane through the unit vectors of a, b, c.
Interval facet_distance(const IntervalNormal& a, const IntervalNormal& b, const IntervalNormal& c) {
  Vec3i ca = cross(b.n, c.n), cb = cross(c.n, a.n), cc = cross(a.n, b.n);
  Vec3i w = a.length * ca + b.length * cb + c.length * cc;
  return CGAL::abs(dot(a.n, ca)) / CGAL::sqrt(squared_length(w));
}

// sigma, or an interval whose upper end is below `stop_below` once a facet shows it.
Interval sigma(const std::array<const IntervalNormal*, 4>& n, double stop_below) {
  CGAL::Protect_FPU_rounding<true> upward;
  Interval s(1);
  for (const auto& f : kTetrahedronFacets) {
    s = CGAL::min(s, facet_distance(*n[f[0]], *n[f[1]], *n[f[2]]));
    if (s.sup() < stop_below) break;
  }
  return s;
}

RationalBounds rational_bounds(const Interval& x) {
  return {rational_from_double(x.inf()), rational_from_double(x.sup())};
}

}  // namespace

RationalBounds facet_distance_bounds(const std::array<Vec3q, 4>& normals) {
  if (!positively_spans(normals[0], normals[1], normals[2], normals[3]))
    throw std::invalid_argument("facet_distance_bounds: the normals do not positively span");
  std::array<IntervalNormal, 4> n;
  for (int k = 0; k < 4; ++k) n[k] = interval_normal(normals[k]);
  return rational_bounds(sigma({&n[0], &n[1], &n[2], &n[3]}, 0));
}

std::optional<RationalBounds> largest_mu_bounds(const std::vector<Vec3q>& normals) {
  std::vector<IntervalNormal> n;
  for (const Vec3q& v : normals) n.push_back(interval_normal(v));
  // sigma* lies in [max of the lower ends, max of the upper ends]; a quadruple whose upper end is
  // below the best lower end so far changes neither.
  bool any = false;
  double best_lo = 0, best_hi = 0;
  for_each_combo(normals, 0, ComboMethod::range_tree, [&](const Combo& c) {
    Interval s = sigma({&n[c[0]], &n[c[1]], &n[c[2]], &n[c[3]]}, best_lo);
    any = true;
    best_lo = std::max(best_lo, s.inf());
    best_hi = std::max(best_hi, s.sup());
  });
  if (!any) return std::nullopt;
  // tan(asin s) = s / sqrt(1 - s^2) is increasing: evaluate it at both ends, outward.
  auto tan_asin = [](double s) {
    CGAL::Protect_FPU_rounding<true> upward;
    Interval x(s);
    return x / CGAL::sqrt(1 - x * x);
  };
  double lo = tan_asin(best_lo).inf(), hi = tan_asin(best_hi).sup();
  return RationalBounds{rational_from_double(lo), rational_from_double(hi)};
}

}  // namespace regrasp
