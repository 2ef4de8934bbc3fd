// theta-positive spanning: the facet-distance criterion (papers/theta-spanning.md) with an interval
// filter in front and an exact test in Q(sqrt x, sqrt y) (CGAL's nested Sqrt_extension) behind it.
#include "core/theta_spanning.h"

#include "core/errors.h"
#include "core/tetrahedron_facets.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/Sqrt_extension.h>
#include <CGAL/mpq_class.h>

#include <optional>

namespace regrasp {
namespace {

using Interval = CGAL::Interval_nt<false>;  // needs CGAL::Protect_FPU_rounding in scope
using Vec3i = Vec3<Interval>;
using QuadraticQ = CGAL::Sqrt_extension<Rational, Rational>;       // a + b sqrt(x)
using BiquadraticQ = CGAL::Sqrt_extension<QuadraticQ, Rational>;   // A + B sqrt(y), A, B in Q(sqrt x)

// The cofactors lambda_k = (-1)^k det(the normals other than k, in increasing order).
template <class NT>
std::array<NT, 4> cofactors(const std::array<Vec3<NT>, 4>& n) {
  std::array<NT, 4> lambda;
  for (int k = 0; k < 4; ++k) {
    const auto& f = kTetrahedronFacets[k];
    NT d = determinant(n[f[0]], n[f[1]], n[f[2]]);
    lambda[k] = (k % 2 == 0) ? d : NT(-d);
  }
  return lambda;
}

// Facet {a, b, c} of unit normals N_j / L_j lies on {x : u.x = 1} with u = sum_j L_j C_j / D,
// C_a = N_b x N_c (cyclic), D = det(N_a, N_b, N_c). Its distance 1/|u| exceeds sin theta iff
// S = mu^2 |sum_j L_j C_j|^2 - (1 + mu^2) D^2 < 0. This is S in intervals.
Interval facet_excess(const Vec3i& na, const Vec3i& nb, const Vec3i& nc, const Interval& la,
                      const Interval& lb, const Interval& lc, const Interval& mu2) {
  Vec3i ca = cross(nb, nc), cb = cross(nc, na), cc = cross(na, nb);
  Interval d = dot(na, ca);
  Vec3i w = la * ca + lb * cb + lc * cc;
  return mu2 * squared_length(w) - (1 + mu2) * d * d;
}

// The same S exactly: |sum L_j C_j|^2 = sum p_j |C_j|^2 + 2 sum_{j<k} (C_j.C_k) sqrt(p_j p_k),
// p_j = |N_j|^2. With x = p_a p_b, y = p_b p_c one has sqrt(p_a p_c) = sqrt(x) sqrt(y) / p_b,
// so S = A + B sqrt(y) with A, B in Q(sqrt x), and its sign is exact in CGAL's Sqrt_extension.
bool facet_beyond_sin_theta(const Vec3q& na, const Vec3q& nb, const Vec3q& nc, const Rational& pa,
                            const Rational& pb, const Rational& pc, const Rational& mu2) {
  Vec3q ca = cross(nb, nc), cb = cross(nc, na), cc = cross(na, nb);
  Rational d = dot(na, ca);
  Rational r0 = mu2 * (pa * squared_length(ca) + pb * squared_length(cb) + pc * squared_length(cc)) -
                (1 + mu2) * d * d;
  Rational two_mu2 = 2 * mu2;
  Rational c_ab = two_mu2 * dot(ca, cb), c_bc = two_mu2 * dot(cb, cc), c_ac = two_mu2 * dot(ca, cc);
  Rational x = pa * pb, y = pb * pc;
  QuadraticQ a_part(r0, c_ab, x);
  QuadraticQ b_part(c_bc, Rational(c_ac / pb), x);
  return BiquadraticQ(a_part, b_part, y).sign() == CGAL::NEGATIVE;
}

bool all_one_sign(const std::array<Rational, 4>& lambda) {
  int s = sgn(lambda[0]);
  if (s == 0) return false;
  for (const Rational& l : lambda)
    if (sgn(l) != s) return false;
  return true;
}

bool exact_theta_spanning(const std::array<Vec3q, 4>& n, const std::array<Rational, 4>& sq,
                          const Rational& mu2) {
  if (!all_one_sign(cofactors(n))) return false;
  if (mu2 == 0) return true;
  for (const auto& f : kTetrahedronFacets)
    if (!facet_beyond_sin_theta(n[f[0]], n[f[1]], n[f[2]], sq[f[0]], sq[f[1]], sq[f[2]], mu2))
      return false;
  return true;
}

}  // namespace

bool positively_spans(const Vec3q& a, const Vec3q& b, const Vec3q& c, const Vec3q& d) {
  return all_one_sign(cofactors(std::array<Vec3q, 4>{a, b, c, d}));
}

bool theta_positively_spans(const std::array<Vec3q, 4>& normals, const Rational& mu) {
  std::array<Rational, 4> sq;
  for (int k = 0; k < 4; ++k) sq[k] = squared_length(normals[k]);
  return exact_theta_spanning(normals, sq, mu * mu);
}

struct ThetaSpanning::Data {
  std::vector<Vec3q> normals;
  std::vector<Rational> squared_lengths;  // p_j = |N_j|^2
  std::vector<Vec3i> interval_normals;
  std::vector<Interval> lengths;          // an interval around sqrt(p_j)
  Rational mu2;
  Interval interval_mu2;

  // nullopt when the intervals cannot decide.
  std::optional<bool> filtered(const std::array<std::size_t, 4>& id) const {
    CGAL::Protect_FPU_rounding<true> upward;
    std::array<Vec3i, 4> n;
    for (int k = 0; k < 4; ++k) n[k] = interval_normals[id[k]];
    std::array<Interval, 4> lambda = cofactors(n);
    // Positive spanning needs one strict sign: opposite certain signs or a certain zero say "no".
    bool has_positive = false, has_negative = false, uncertain = false;
    for (const Interval& l : lambda) {
      if (l.inf() > 0) has_positive = true;
      else if (l.sup() < 0) has_negative = true;
      else if (l.is_point()) return false;
      else uncertain = true;
    }
    if (has_positive && has_negative) return false;
    if (uncertain) return std::nullopt;
    bool undecided = false;
    for (const auto& f : kTetrahedronFacets) {
      Interval s = facet_excess(n[f[0]], n[f[1]], n[f[2]], lengths[id[f[0]]], lengths[id[f[1]]],
                                lengths[id[f[2]]], interval_mu2);
      if (s.inf() >= 0) return false;
      if (s.sup() >= 0) undecided = true;
    }
    if (undecided) return std::nullopt;
    return true;
  }
};

ThetaSpanning::ThetaSpanning(std::vector<Vec3q> normals, Rational mu) {
  if (mu < 0) throw InputError("friction coefficient mu = " + to_string(mu) + " is negative");
  auto data = std::make_shared<Data>();
  data->mu2 = mu * mu;
  data->interval_mu2 = CGAL::to_interval(data->mu2);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Vec3q& n = normals[i];
    Rational p = squared_length(n);
    if (p == 0) throw InputError("normal " + std::to_string(i) + " is the zero vector");
    data->squared_lengths.push_back(p);
    data->interval_normals.push_back(
        convert<Interval>(n, [](const Rational& q) { return Interval(CGAL::to_interval(q)); }));
    Interval interval_p(CGAL::to_interval(p));
    CGAL::Protect_FPU_rounding<true> upward;
    data->lengths.push_back(CGAL::sqrt(interval_p));
  }
  data->normals = std::move(normals);
  data_ = std::move(data);
}

bool ThetaSpanning::operator()(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const {
  const Data& data = *data_;
  std::array<std::size_t, 4> id{a, b, c, d};
  if (std::optional<bool> decided = data.filtered(id)) return *decided;
  std::array<Vec3q, 4> n;
  std::array<Rational, 4> sq;
  for (int k = 0; k < 4; ++k) {
    n[k] = data.normals[id[k]];
    sq[k] = data.squared_lengths[id[k]];
  }
  return exact_theta_spanning(n, sq, data.mu2);
}

std::size_t ThetaSpanning::size() const { return data_->normals.size(); }

}  // namespace regrasp
