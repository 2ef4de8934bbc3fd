// Univariate polynomials with integer coefficients (plain GMP) for `regrasp check`: ring arithmetic,
// exact signs at rationals by homogeneous Horner, and the pseudo-remainder that tests divisibility.
#pragma once
//
// Integers instead of rationals because every rational operation canonicalises by a gcd, and the
// coefficients of exact points run to thousands of bits (papers/graph-check.md §2).

#include "core/rational.h"

#include <vector>

namespace regrasp {

class RationalPolynomial;

class IntegerPolynomial {
 public:
  IntegerPolynomial() = default;  // the zero polynomial
  // Coefficients lowest degree first; trailing zeros are dropped.
  explicit IntegerPolynomial(std::vector<Integer> coefficients);
  // The primitive multiple c p with c > 0 rational (same signs everywhere), or zero.
  static IntegerPolynomial positive_multiple(const RationalPolynomial& p);

  bool is_zero() const { return c_.empty(); }
  int degree() const { return static_cast<int>(c_.size()) - 1; }  // -1 for zero
  const std::vector<Integer>& coefficients() const { return c_; }
  RationalPolynomial to_rational() const;

  friend IntegerPolynomial operator+(const IntegerPolynomial& a, const IntegerPolynomial& b);
  friend IntegerPolynomial operator-(const IntegerPolynomial& a, const IntegerPolynomial& b);
  friend IntegerPolynomial operator*(const IntegerPolynomial& a, const IntegerPolynomial& b);
  friend IntegerPolynomial operator*(const Integer& s, const IntegerPolynomial& a);
  friend bool operator==(const IntegerPolynomial&, const IntegerPolynomial&) = default;

 private:
  void trim();
  std::vector<Integer> c_;
};

// The sign of p(numerator / denominator), denominator > 0: the sign of the integer
// sum_i c_i numerator^i denominator^(deg - i).
int sign_at(const IntegerPolynomial& p, const Integer& numerator, const Integer& denominator);
int sign_at(const IntegerPolynomial& p, const Rational& t);

// r with |lc(b)|^k a = q b + r for some k >= 0 and deg r < deg b: r is zero iff b divides a over Q.
// Precondition: b not zero.
IntegerPolynomial pseudo_remainder(const IntegerPolynomial& a, const IntegerPolynomial& b);

}  // namespace regrasp
