#include "quadric/quadric_predicates.h"

namespace regrasp {

bool contains_line(const Quadric& q, const Vec3q& p, const Vec3q& d) {
  const auto c = restrict_to_line(q, p, d);
  return sgn(c[0]) == 0 && sgn(c[1]) == 0 && sgn(c[2]) == 0;
}

bool cylinder_along(const Quadric& q, const Vec3q& e) {
  for (int i = 0; i < 3; ++i)
    if (sgn(q.A[i][0] * e.x + q.A[i][1] * e.y + q.A[i][2] * e.z) != 0) return false;
  return sgn(dot(q.b, e)) == 0;
}

std::array<Vec3q, 2> orthogonal_basis(const Vec3q& d) {
  const Vec3q x{Rational(1), Rational(0), Rational(0)}, y{Rational(0), Rational(1), Rational(0)};
  const Vec3q u = cross(d, x) == Vec3q{} ? cross(d, y) : cross(d, x);
  return {u, cross(d, u)};
}

bool no_common_zero(const Quadric& q1, const Quadric& q2, const Vec3q& p, const Vec3q& u, const Vec3q& w) {
  struct Form {
    Rational a, b, c, d, f;  // a s² + b st + c t² + d s + f t
  };
  auto form = [&](const Quadric& q) {
    auto quad = [&](const Vec3q& x, const Vec3q& y) {
      Rational v = 0;
      const Rational xs[3] = {x.x, x.y, x.z}, ys[3] = {y.x, y.y, y.z};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) v += xs[i] * q.A[i][j] * ys[j];
      return v;
    };
    const Vec3q g = q.gradient(p);
    return Form{quad(u, u), 2 * quad(u, w), quad(w, w), dot(g, u), dot(g, w)};
  };
  const Form f1 = form(q1), f2 = form(q2);
  auto linear = [](const Form& f) { return sgn(f.a) == 0 && sgn(f.b) == 0 && sgn(f.c) == 0; };
  auto quadratic = [](const Form& f) { return sgn(f.d) == 0 && sgn(f.f) == 0; };
  auto linear_quadratic = [](const Form& l, const Form& q) {
    // the quadratic form at the zero direction (s, t) = (f, −d) of the linear one
    return sgn(q.a * l.f * l.f - q.b * l.f * l.d + q.c * l.d * l.d) != 0;
  };
  if (linear(f1) && linear(f2)) return sgn(f1.d * f2.f - f1.f * f2.d) != 0;
  if (linear(f1) && quadratic(f2)) return linear_quadratic(f1, f2);
  if (linear(f2) && quadratic(f1)) return linear_quadratic(f2, f1);
  if (quadratic(f1) && quadratic(f2)) {
    const Rational r = (f1.a * f2.c - f2.a * f1.c) * (f1.a * f2.c - f2.a * f1.c) -
                       (f1.a * f2.b - f2.a * f1.b) * (f1.b * f2.c - f2.b * f1.c);
    return sgn(r) != 0;
  }
  return false;
}

bool meet_exactly_in_line(const Quadric& q1, const Quadric& q2, const Vec3q& p, const Vec3q& e) {
  const auto [u, w] = orthogonal_basis(e);
  return no_common_zero(q1, q2, p, u, w);
}

bool homogeneous_about(const Quadric& q, const Vec3q& v) {
  if (sgn(q(v)) != 0) return false;
  return q.is_affine() || q.gradient(v) == Vec3q{};
}

std::array<Quadric, 4> normal_products(const Quadric& q1, const Quadric& q2) {
  // ∇Q = 2Ax + b: row i as an affine quadric.
  auto grad = [](const Quadric& q, int i) {
    Quadric g;
    g.b = {2 * q.A[i][0], 2 * q.A[i][1], 2 * q.A[i][2]};
    const Rational bs[3] = {q.b.x, q.b.y, q.b.z};
    g.c = bs[i];
    return g;
  };
  std::array<Quadric, 3> g1, g2;
  for (int i = 0; i < 3; ++i) {
    g1[i] = grad(q1, i);
    g2[i] = grad(q2, i);
  }
  std::array<Quadric, 4> out;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    out[i] = product(g1[j], g2[k]) + Rational(-1) * product(g1[k], g2[j]);
  }
  out[3] = product(g1[0], g2[0]) + product(g1[1], g2[1]) + product(g1[2], g2[2]);
  return out;
}

}  // namespace regrasp
