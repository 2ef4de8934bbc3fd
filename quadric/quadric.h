// Rational quadrics Q(x) = xᵀAx + b·x + c (planes are quadrics with A = 0): exact value and gradient.
// The one surface type of the exact path: cones, strip plane pairs, face planes and critical surfaces.
#pragma once

#include "core/rational.h"
#include "core/vec3.h"

#include <array>

namespace regrasp {

using Mat3q = std::array<std::array<Rational, 3>, 3>;

struct Quadric {
  Mat3q A{};   // symmetric
  Vec3q b{};
  Rational c{};

  Rational operator()(const Vec3q& x) const;  // Q(x)
  Vec3q gradient(const Vec3q& x) const;       // 2Ax + b
  bool is_affine() const;                     // A = 0: a plane (or a constant)
  friend bool operator==(const Quadric&, const Quadric&) = default;
};

// sign(Q(x)) as -1, 0, +1.
int sign_at(const Quadric& q, const Vec3q& x);

// The affine function a·(x − p).
Quadric affine(const Vec3q& a, const Vec3q& p);
// (x − v)ᵀ A (x − v): a quadric centred at v (the apex of a cone, a point of a plane pair's axis).
Quadric centred(const Mat3q& A, const Vec3q& v);
// ℓ1·ℓ2 for affine ℓ1, ℓ2 (a plane pair).
Quadric product(const Quadric& l1, const Quadric& l2);
// Q1 + Q2 and s Q.
Quadric operator+(const Quadric& q1, const Quadric& q2);
Quadric operator*(const Rational& s, const Quadric& q);

// det(c, ∇Q1(x), ∇Q2(x)), itself a quadric: its zeros on {Q1 = Q2 = 0} are the critical points of the
// linear function c·x on that curve, together with every point where ∇Q1, ∇Q2 are dependent.
Quadric critical_quadric(const Vec3q& c, const Quadric& q1, const Quadric& q2);

// Q(p + t d) = a t² + b t + c as {c, b, a}: the restriction of Q to a rational line.
std::array<Rational, 3> restrict_to_line(const Quadric& q, const Vec3q& p, const Vec3q& d);

}  // namespace regrasp
