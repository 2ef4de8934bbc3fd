// Closed intervals [lo 2^exponent, hi 2^exponent] with integers lo <= hi: exact interval arithmetic whose
// endpoints are rounded outwards to a chosen number of bits, so every enclosure it returns is a proof.
#pragma once
//
// `regrasp check` bounds a polynomial over an isolating interval of an algebraic number with it: when the
// bound excludes 0 it proves the sign (papers/graph-check.md §2). Plain GMP, no floating point.

#include "core/rational.h"

namespace regrasp {

class IntegerPolynomial;

class DyadicInterval {
 public:
  // Precondition: lo <= hi.
  DyadicInterval(Integer lo, Integer hi, long exponent);
  static DyadicInterval point(const Integer& c) { return {c, c, 0}; }
  // [floor(2^bits lower / d), ceil(2^bits upper / d)] 2^-bits, which contains [lower / d, upper / d].
  // Precondition: d > 0, lower <= upper.
  static DyadicInterval enclosing(const Integer& lower, const Integer& upper, const Integer& d, long bits);

  Rational lower() const;
  Rational upper() const;
  // +1 when every element is > 0, -1 when every element is < 0, 0 when it contains 0.
  int sign() const;
  // A superset whose endpoints have at most `bits` significant bits.
  DyadicInterval rounded(long bits) const;

  friend DyadicInterval operator+(const DyadicInterval& a, const DyadicInterval& b);
  friend DyadicInterval operator*(const DyadicInterval& a, const DyadicInterval& b);

 private:
  Integer lo_, hi_;
  long exponent_;
};

// An enclosure of {p(t) : t in x}: Horner's scheme with every intermediate rounded outwards to `bits` bits.
DyadicInterval evaluate(const IntegerPolynomial& p, const DyadicInterval& x, long bits);

}  // namespace regrasp
