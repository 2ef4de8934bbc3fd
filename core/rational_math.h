// Exact helpers on rationals that several modules need: the square root when it is rational, bounds of
// it otherwise, decimal text rounded in a stated direction, and the common denominator of a list.
#pragma once

#include "core/rational.h"
#include "core/vec3.h"

#include <optional>
#include <string>
#include <utility>

namespace regrasp {

// √q when q ≥ 0 is the square of a rational (in lowest terms), else none.
std::optional<Rational> rational_sqrt(const Rational& q);

// ⌊√q · scale⌋ / scale and ⌈√q · scale⌉ / scale, for rational q ≥ 0 and an integer scale > 0: the nearest
// multiples of 1/scale below and above √q (both √q when it is one). The callers choose the scale: a
// power of two for a relative precision, den(q) 2^bits for an absolute one.
Rational sqrt_below(const Rational& q, const Integer& scale);
Rational sqrt_above(const Rational& q, const Integer& scale);

// Rationals lo ≤ √q < hi with hi − lo = 2^-bits / den(q), for rational q ≥ 0: lo = sqrt_below(q, D) and
// hi = lo + 1/D for D = den(q) 2^bits (hi > √q even when lo = √q).
std::pair<Rational, Rational> sqrt_bracket(const Rational& q, unsigned bits);

enum class Rounding { down, up, nearest };  // towards −∞, towards +∞, half away from zero

// q with exactly `digits` decimals ("-0.50", "3.000"), rounded as asked; no "-" on a zero result.
std::string to_decimal(const Rational& q, int digits, Rounding rounding);

// The least common multiple of the denominators of `values` (rationals): the least positive integer
// making every one of them an integer.
template <class Range>
Integer common_denominator(const Range& values) {
  Integer lcm = 1;
  for (const Rational& a : values) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), a.get_den_mpz_t());
  return lcm;
}
Integer common_denominator(const Vec3q& v);

}  // namespace regrasp
