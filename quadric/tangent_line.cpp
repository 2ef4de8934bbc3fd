#include "quadric/tangent_line.h"

#include <array>

namespace regrasp {
namespace {

// Two vectors spanning g⊥ (g ≠ 0).
std::array<Vec3q, 2> plane_basis(const Vec3q& g) {
  const Vec3q x{Rational(1), Rational(0), Rational(0)}, y{Rational(0), Rational(1), Rational(0)};
  const Vec3q u = cross(g, x) == Vec3q{} ? cross(g, y) : cross(g, x);
  return {u, cross(g, u)};
}

// xᵀAy, A the quadratic part of q.
Rational bilinear(const Quadric& q, const Vec3q& x, const Vec3q& y) {
  const Rational xs[3] = {x.x, x.y, x.z}, ys[3] = {y.x, y.y, y.z};
  Rational v = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v += xs[i] * q.A[i][j] * ys[j];
  return v;
}

bool vanishes_on_line(const Quadric& q, const Vec3q& p, const Vec3q& d) {
  const auto c = restrict_to_line(q, p, d);
  return sgn(c[0]) == 0 && sgn(c[1]) == 0 && sgn(c[2]) == 0;
}

Vec3q axis(int i) {
  Vec3q e{};
  (i == 0 ? e.x : i == 1 ? e.y : e.z) = 1;
  return e;
}

// q smooth at b, r a cone with apex b (r(b) = 0, ∇r(b) = 0): the tangent plane T of q at b is tangent
// to r along a line L iff r restricted to T is a non-zero square (its root direction is L); then q must
// contain L with ∇q ∥ ∇r along it. q − λ r vanishes on T (both restrictions are multiples of one
// square), so it is ℓ_T times an affine ℓ_Π, read off from values at four points off T and checked.
std::optional<TangentLine> tangent_at(const Quadric& q, const Quadric& r, const Vec3q& b, std::size_t residual) {
  if (r.is_affine() || sgn(r(b)) != 0 || r.gradient(b) != Vec3q{} || sgn(q(b)) != 0) return std::nullopt;
  const Vec3q g = q.gradient(b);
  if (g == Vec3q{}) return std::nullopt;  // a common apex: papers/exact-method.md §6.2, shared apexes
  const auto [u, w] = plane_basis(g);
  const Rational al = bilinear(r, u, u), be = 2 * bilinear(r, u, w), ga = bilinear(r, w, w);
  if (sgn(al) == 0 && sgn(be) == 0 && sgn(ga) == 0) return std::nullopt;  // r contains T
  if (be * be != 4 * al * ga) return std::nullopt;
  const Vec3q d = sgn(al) != 0 ? (-be) * u + (2 * al) * w : u;
  if (!vanishes_on_line(q, b, d)) return std::nullopt;
  // The cross product of the gradients is quadratic in t and zero at t = 0 (∇r(b) = 0).
  for (int t : {1, 2}) {
    const Vec3q x = b + Rational(t) * d;
    if (cross(q.gradient(x), r.gradient(x)) != Vec3q{}) return std::nullopt;
  }
  const Quadric lT = affine(g, b);
  const Vec3q x0 = b + cross(g, d);  // on T, off L: r(x0) ≠ 0
  const Rational lambda = q(x0) / r(x0);
  const Quadric D = q + Rational(-lambda) * r;
  const Vec3q p0 = b + g;  // ℓ_T(p0) = |g|² > 0
  const Rational v0 = D(p0) / lT(p0);
  Vec3q m{};
  for (int i = 0; i < 3; ++i) {
    // ℓ_T(p0 + k e_i) = |g|² + k g_i is zero for at most one k of {1, 2}
    const Rational k = sgn(lT(p0 + axis(i))) != 0 ? 1 : 2;
    const Vec3q x = p0 + k * axis(i);
    const Rational mi = (D(x) / lT(x) - v0) / k;
    (i == 0 ? m.x : i == 1 ? m.y : m.z) = mi;
  }
  const Quadric lP = affine(m, p0) + Quadric{Mat3q{}, Vec3q{}, v0};
  if (lP.b == Vec3q{} && sgn(lP.c) == 0) return std::nullopt;  // q = λ r: one surface
  if (!(product(lT, lP) == D)) return std::nullopt;
  TangentLine out{b, d, lT, residual, lambda, std::nullopt};
  if (lP.b != Vec3q{}) out.residual_plane = lP;
  return out;
}

}  // namespace

std::optional<TangentLine> tangent_line(const Quadric& q1, const Quadric& q2, const std::vector<Vec3q>& apexes) {
  for (const Vec3q& b : apexes) {
    if (auto t = tangent_at(q1, q2, b, 1)) return t;
    if (auto t = tangent_at(q2, q1, b, 0)) return t;
  }
  return std::nullopt;
}

std::optional<std::pair<Vec3q, Vec3q>> plane_intersection(const Quadric& l1, const Quadric& l2) {
  // n1·x = h1, n2·x = h2: x = (h1 (n2 × d) + h2 (d × n1)) / |d|² with d = n1 × n2 (then also d·x = 0).
  const Vec3q d = cross(l1.b, l2.b);
  if (d == Vec3q{}) return std::nullopt;
  const Rational h1 = -l1.c, h2 = -l2.c;
  const Vec3q x = Rational(1) / dot(d, d) * (h1 * cross(l2.b, d) + h2 * cross(d, l1.b));
  return std::pair{x, d};
}

}  // namespace regrasp
