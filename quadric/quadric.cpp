#include "quadric/quadric.h"

#include "core/precondition.h"

#include <stdexcept>

namespace regrasp {
namespace {

Vec3q times(const Mat3q& A, const Vec3q& x) {
  return {A[0][0] * x.x + A[0][1] * x.y + A[0][2] * x.z, A[1][0] * x.x + A[1][1] * x.y + A[1][2] * x.z,
          A[2][0] * x.x + A[2][1] * x.y + A[2][2] * x.z};
}

Vec3q column(const Mat3q& A, int j) { return {A[0][j], A[1][j], A[2][j]}; }

}  // namespace

Rational Quadric::operator()(const Vec3q& x) const {
  return dot(x, times(A, x)) + dot(b, x) + c;
}

Vec3q Quadric::gradient(const Vec3q& x) const { return Rational(2) * times(A, x) + b; }

bool Quadric::is_affine() const {
  for (const auto& row : A)
    for (const Rational& a : row)
      if (sgn(a) != 0) return false;
  return true;
}

int sign_at(const Quadric& q, const Vec3q& x) { return sgn(q(x)); }

Quadric affine(const Vec3q& a, const Vec3q& p) { return Quadric{{}, a, -dot(a, p)}; }

Quadric centred(const Mat3q& A, const Vec3q& v) {
  // (x−v)ᵀA(x−v) = xᵀAx − 2(Av)·x + vᵀAv, A symmetric.
  const Vec3q Av = times(A, v);
  return Quadric{A, Rational(-2) * Av, dot(v, Av)};
}

Quadric product(const Quadric& l1, const Quadric& l2) {
  REGRASP_PRECONDITION(l1.is_affine() && l2.is_affine(), "the factors must be affine");
  const Vec3q& a = l1.b;
  const Vec3q& b = l2.b;
  const Rational av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z};
  Quadric r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.A[i][j] = (av[i] * bv[j] + av[j] * bv[i]) / 2;
  r.b = l2.c * a + l1.c * b;
  r.c = l1.c * l2.c;
  return r;
}

Quadric operator+(const Quadric& q1, const Quadric& q2) {
  Quadric r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.A[i][j] = q1.A[i][j] + q2.A[i][j];
  r.b = q1.b + q2.b;
  r.c = q1.c + q2.c;
  return r;
}

Quadric operator*(const Rational& s, const Quadric& q) {
  Quadric r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.A[i][j] = s * q.A[i][j];
  r.b = s * q.b;
  r.c = s * q.c;
  return r;
}

Quadric critical_quadric(const Vec3q& c, const Quadric& q1, const Quadric& q2) {
  // ∇Qk(x) = Uk x + bk with Uk = 2Ak; det(c, U1x + b1, U2x + b2) is bilinear in the two gradients.
  Mat3q U1, U2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      U1[i][j] = 2 * q1.A[i][j];
      U2[i][j] = 2 * q2.A[i][j];
    }
  Quadric r;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      // xᵀBx with B_jk = det(c, U1 e_j, U2 e_k); A is its symmetric part.
      const Rational B_jk = determinant(c, column(U1, j), column(U2, k));
      r.A[j][k] += B_jk / 2;
      r.A[k][j] += B_jk / 2;
    }
  r.b = {determinant(c, column(U1, 0), q2.b) + determinant(c, q1.b, column(U2, 0)),
         determinant(c, column(U1, 1), q2.b) + determinant(c, q1.b, column(U2, 1)),
         determinant(c, column(U1, 2), q2.b) + determinant(c, q1.b, column(U2, 2))};
  r.c = determinant(c, q1.b, q2.b);
  return r;
}

std::array<Rational, 3> restrict_to_line(const Quadric& q, const Vec3q& p, const Vec3q& d) {
  const Vec3q Ad = times(q.A, d);
  return {q(p), 2 * dot(p, Ad) + dot(q.b, d), dot(d, Ad)};
}

}  // namespace regrasp
