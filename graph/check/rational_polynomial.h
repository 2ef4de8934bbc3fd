// Univariate polynomials over the rationals, Sturm sequences, and a real algebraic number isolated by an
// interval with the exact sign of any rational polynomial at it: plain GMP, for `regrasp check`.
#pragma once
//
// Independent of CGAL on purpose: the checker re-verifies what the builders computed with CGAL's
// algebraic kernel using nothing but rational arithmetic (papers/graph-check.md §2).

#include "core/rational.h"
#include "graph/check/integer_polynomial.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace regrasp {

class RationalPolynomial {
 public:
  RationalPolynomial() = default;  // the zero polynomial
  // Coefficients lowest degree first; trailing zeros are dropped.
  explicit RationalPolynomial(std::vector<Rational> coefficients);
  static RationalPolynomial from_integers(const std::vector<Integer>& coefficients);
  static RationalPolynomial constant(const Rational& c);

  bool is_zero() const { return c_.empty(); }
  int degree() const { return static_cast<int>(c_.size()) - 1; }  // -1 for zero
  const std::vector<Rational>& coefficients() const { return c_; }
  const Rational& leading() const { return c_.back(); }  // precondition: not zero

  Rational operator()(const Rational& t) const;  // Horner
  RationalPolynomial derivative() const;

  friend RationalPolynomial operator+(const RationalPolynomial& a, const RationalPolynomial& b);
  friend RationalPolynomial operator-(const RationalPolynomial& a, const RationalPolynomial& b);
  friend RationalPolynomial operator*(const RationalPolynomial& a, const RationalPolynomial& b);
  friend RationalPolynomial operator*(const Rational& s, const RationalPolynomial& a);
  friend bool operator==(const RationalPolynomial&, const RationalPolynomial&) = default;

 private:
  void trim();
  std::vector<Rational> c_;
};

// Euclidean division a = q b + r, deg r < deg b. Precondition: b not zero.
std::pair<RationalPolynomial, RationalPolynomial> divide(const RationalPolynomial& a, const RationalPolynomial& b);
RationalPolynomial remainder(const RationalPolynomial& a, const RationalPolynomial& b);
// The monic greatest common divisor (zero only when both are zero).
RationalPolynomial gcd(RationalPolynomial a, RationalPolynomial b);

int sign(const Rational& q);

// p, p', then negated remainders, each scaled by a positive constant (which keeps the sign changes).
std::vector<RationalPolynomial> sturm_sequence(const RationalPolynomial& p);
// The number of distinct real roots of sturm[0] in the open interval (a, b), by Sturm's theorem.
// Precondition: a < b and sturm[0](a), sturm[0](b) non-zero.
std::size_t count_real_roots(const std::vector<RationalPolynomial>& sturm, const Rational& a, const Rational& b);

// α, the only root of `polynomial` in (lower, upper), as AlgebraicPointData describes it. Validated by
// make(): the polynomial is square-free with degree >= 1, lower < upper, neither is a root, and Sturm
// counts exactly one root between them. sign() refines the interval by bisection (hence not const-safe
// across threads); the refinement is kept for later signs.
class IsolatedRoot {
 public:
  // The root, or why the data do not describe one (a phrase for a message).
  static std::pair<std::optional<IsolatedRoot>, std::string> make(const RationalPolynomial& polynomial,
                                                                  const Rational& lower, const Rational& upper);

  // The exact sign of p(α). Proven by an exact dyadic interval bound of p over the isolating interval when
  // it excludes 0 (the interval is refined by bisection, within a budget); p(α) = 0 when the polynomial
  // divides p; otherwise decided by sign_by_sturm.
  int sign(const IntegerPolynomial& p);
  int sign(const RationalPolynomial& p) { return sign(IntegerPolynomial::positive_multiple(p)); }
  // The same sign by exact algebra alone: p is reduced modulo the polynomial; p(α) = 0 iff gcd(p, polynomial)
  // has a root in the interval; otherwise bisection until p has no root in the closed interval.
  int sign_by_sturm(const RationalPolynomial& p);
  // A rational interval of width <= `width` containing α (α itself when it was found to be rational).
  std::pair<Rational, Rational> interval(const Rational& width);
  const RationalPolynomial& polynomial() const { return m_; }

 private:
  IsolatedRoot(RationalPolynomial m, const Rational& lower, const Rational& upper);
  void bisect();
  // The sign of p on the closed interval by a dyadic bound with `extra` bits beyond its width, or 0.
  int bounded_sign(const IntegerPolynomial& p, long extra) const;
  Rational lower() const;
  Rational upper() const;

  RationalPolynomial m_;
  IntegerPolynomial m_integer_;  // a positive multiple of m_
  Integer lower_, upper_, d_;    // α in (lower_ / d_, upper_ / d_): bisection in integers
  int sign_at_lower_ = 0;
  long bisections_ = 0;
  std::optional<Rational> exact_;  // set when a bisection point is the root
};

}  // namespace regrasp
