// A 3-vector over any number type: Rational for decisions, double or Interval for filters.
// Only the operations the predicates need; no normalisation (that would leave the rationals).
#pragma once

#include "core/rational.h"

namespace regrasp {

template <class NT>
struct Vec3 {
  NT x{}, y{}, z{};

  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(const NT& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

template <class NT>
NT dot(const Vec3<NT>& a, const Vec3<NT>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class NT>
Vec3<NT> cross(const Vec3<NT>& a, const Vec3<NT>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class NT>
NT squared_length(const Vec3<NT>& a) {
  return dot(a, a);
}

// det[a b c] = a · (b × c).
template <class NT>
NT determinant(const Vec3<NT>& a, const Vec3<NT>& b, const Vec3<NT>& c) {
  return dot(a, cross(b, c));
}

// Converts componentwise, e.g. Rational to double for a filter.
template <class To, class From, class Convert>
Vec3<To> convert(const Vec3<From>& v, Convert f) {
  return {f(v.x), f(v.y), f(v.z)};
}

using Vec3q = Vec3<Rational>;
using Vec3d = Vec3<double>;

}  // namespace regrasp
