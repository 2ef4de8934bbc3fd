#include "quadric/faceted/halfspace_filter.h"

#include "quadric/faceted/double_piece_lp.h"

#include <cmath>

namespace regrasp {
namespace {

// Outward relaxation and acceptance margin of the proposer (frame units, object in [-1, 1]^3). They
// decide nothing exact: a relaxed region is a superset, so "likely non-empty" only keeps work.
constexpr double kRelax = 1e-6;
constexpr double kRobust = 1e-7;

// g·x >= b in frame coordinates x = c + L x', scaled to |a|_1 = 1 and moved outwards by kRelax.
LpRow relaxed_row(const LpFrame& frame, const HalfSpace& h) {
  const Rational l1 = abs(h.normal.x) + abs(h.normal.y) + abs(h.normal.z);
  const Rational rhs = (h.offset - dot(h.normal, frame.centre)) / (frame.scale * l1);
  const double n = l1.get_d();
  return {{h.normal.x.get_d() / n, h.normal.y.get_d() / n, h.normal.z.get_d() / n}, rhs.get_d() - kRelax};
}

Rational det3(const Vec3q& a, const Vec3q& b, const Vec3q& c) { return dot(a, cross(b, c)); }

// The null vector y of the four exact normals of the basis (cofactors: sum y_i g_i = 0 identically),
// signed to be >= 0; empty is proved when sum y_i b_i > 0 (then 0 = sum y_i g_i·x >= sum y_i b_i > 0).
bool farkas_from_basis(const std::vector<HalfSpace>& h, const std::array<int, 4>& basis) {
  for (int k : basis)
    if (k < 0) return false;  // the row t <= 1 is in the basis: no Farkas combination of the rows
  const Vec3q* g[4];
  for (int i = 0; i < 4; ++i) g[i] = &h[static_cast<std::size_t>(basis[i])].normal;
  Rational y[4] = {det3(*g[1], *g[2], *g[3]), -det3(*g[0], *g[2], *g[3]), det3(*g[0], *g[1], *g[3]),
                   -det3(*g[0], *g[1], *g[2])};
  int sign = 0;
  for (const Rational& v : y) {
    if (sgn(v) == 0) continue;
    if (sign == 0) sign = sgn(v);
    if (sgn(v) != sign) return false;
  }
  if (sign == 0) return false;
  Rational sum = 0;
  for (int i = 0; i < 4; ++i) sum += y[i] * h[static_cast<std::size_t>(basis[i])].offset;
  return sgn(sum) * sign > 0;
}

}  // namespace

HalfSpaceFilter filter_halfspaces(const LpFrame& frame, const std::vector<HalfSpace>& halfspaces) {
  thread_local std::vector<LpRow> rows;
  rows.clear();
  for (const HalfSpace& h : halfspaces) rows.push_back(relaxed_row(frame, h));
  const DoubleLpSolution s = solve_piece_lp(rows, -kRobust);
  if (!s.solved) return HalfSpaceFilter::unknown;
  if (!s.early && s.t > kRobust) return HalfSpaceFilter::nonempty_likely;
  if (s.t < 0 && farkas_from_basis(halfspaces, s.basis)) return HalfSpaceFilter::empty;
  return HalfSpaceFilter::unknown;
}

}  // namespace regrasp
