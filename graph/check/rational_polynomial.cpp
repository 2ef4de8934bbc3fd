#include "graph/check/rational_polynomial.h"

#include "core/precondition.h"
#include "graph/check/dyadic_interval.h"

#include <algorithm>
#include <stdexcept>

namespace regrasp {

RationalPolynomial::RationalPolynomial(std::vector<Rational> coefficients) : c_(std::move(coefficients)) { trim(); }

RationalPolynomial RationalPolynomial::from_integers(const std::vector<Integer>& coefficients) {
  std::vector<Rational> c(coefficients.begin(), coefficients.end());
  return RationalPolynomial(std::move(c));
}

RationalPolynomial RationalPolynomial::constant(const Rational& c) { return RationalPolynomial({c}); }

void RationalPolynomial::trim() {
  while (!c_.empty() && c_.back() == 0) c_.pop_back();
}

Rational RationalPolynomial::operator()(const Rational& t) const {
  Rational value = 0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) value = value * t + *it;
  return value;
}

RationalPolynomial RationalPolynomial::derivative() const {
  std::vector<Rational> d;
  for (std::size_t k = 1; k < c_.size(); ++k) d.push_back(Rational(static_cast<long>(k)) * c_[k]);
  return RationalPolynomial(std::move(d));
}

RationalPolynomial operator+(const RationalPolynomial& a, const RationalPolynomial& b) {
  std::vector<Rational> c(std::max(a.c_.size(), b.c_.size()));
  for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] += a.c_[k];
  for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] += b.c_[k];
  return RationalPolynomial(std::move(c));
}

RationalPolynomial operator-(const RationalPolynomial& a, const RationalPolynomial& b) { return a + Rational(-1) * b; }

RationalPolynomial operator*(const RationalPolynomial& a, const RationalPolynomial& b) {
  if (a.is_zero() || b.is_zero()) return {};
  std::vector<Rational> c(a.c_.size() + b.c_.size() - 1);
  for (std::size_t i = 0; i < a.c_.size(); ++i)
    for (std::size_t j = 0; j < b.c_.size(); ++j) c[i + j] += a.c_[i] * b.c_[j];
  return RationalPolynomial(std::move(c));
}

RationalPolynomial operator*(const Rational& s, const RationalPolynomial& a) {
  std::vector<Rational> c = a.c_;
  for (Rational& x : c) x *= s;
  return RationalPolynomial(std::move(c));
}

std::pair<RationalPolynomial, RationalPolynomial> divide(const RationalPolynomial& a, const RationalPolynomial& b) {
  REGRASP_PRECONDITION(!b.is_zero(), "no division by the zero polynomial");
  std::vector<Rational> r = a.coefficients();
  const std::vector<Rational>& d = b.coefficients();
  const std::size_t n = d.size();
  if (r.size() < n) return {RationalPolynomial(), a};
  std::vector<Rational> q(r.size() - n + 1);
  for (std::size_t k = r.size(); k-- >= n;) {
    const Rational f = r[k] / d.back();
    q[k - n + 1] = f;
    if (f != 0)
      for (std::size_t j = 0; j < n; ++j) r[k - n + 1 + j] -= f * d[j];
  }
  r.resize(n - 1);
  return {RationalPolynomial(std::move(q)), RationalPolynomial(std::move(r))};
}

RationalPolynomial remainder(const RationalPolynomial& a, const RationalPolynomial& b) { return divide(a, b).second; }

RationalPolynomial gcd(RationalPolynomial a, RationalPolynomial b) {
  while (!b.is_zero()) {
    RationalPolynomial r = remainder(a, b);
    a = std::move(b);
    b = std::move(r);
  }
  if (a.is_zero()) return a;
  return Rational(1) / a.leading() * a;
}

int sign(const Rational& q) { return sgn(q); }

std::vector<RationalPolynomial> sturm_sequence(const RationalPolynomial& p) {
  std::vector<RationalPolynomial> s;
  if (p.is_zero()) return s;
  s.push_back(p);
  RationalPolynomial next = p.derivative();
  while (!next.is_zero()) {
    // Scaling by 1/|leading| (> 0) keeps every sign and keeps the coefficients small.
    next = Rational(1) / abs(next.leading()) * next;
    s.push_back(next);
    next = Rational(-1) * remainder(s[s.size() - 2], s.back());
  }
  return s;
}

namespace {

std::size_t sign_changes(const std::vector<RationalPolynomial>& sturm, const Rational& t) {
  std::size_t changes = 0;
  int last = 0;
  for (const RationalPolynomial& p : sturm) {
    // A positive multiple with integer coefficients has the same sign, without a gcd per Horner step.
    const int s = sign_at(IntegerPolynomial::positive_multiple(p), t);
    if (s == 0) continue;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  return changes;
}

Rational quotient(const Integer& n, const Integer& d) {
  Rational q(n, d);
  q.canonicalize();
  return q;
}

long bit_length(const Integer& x) { return x == 0 ? 0 : static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)); }

// Bisections a sign may spend on its interval bound before the exact route decides it (each halves the
// interval; the refinement is kept for later signs), and the largest extra precision of a bound.
constexpr long kBisectionBudget = 256;
constexpr long kLargestExtraBits = 1024;

}  // namespace

std::size_t count_real_roots(const std::vector<RationalPolynomial>& sturm, const Rational& a, const Rational& b) {
  REGRASP_PRECONDITION(!sturm.empty(), "not the zero polynomial");
  // Only a < b is checked: every caller has just computed the signs of sturm[0] at a and b.
  REGRASP_PRECONDITION(a < b, "an open interval (a, b)");
  return sign_changes(sturm, a) - sign_changes(sturm, b);
}

IsolatedRoot::IsolatedRoot(RationalPolynomial m, const Rational& lower, const Rational& upper)
    : m_(std::move(m)), m_integer_(IntegerPolynomial::positive_multiple(m_)) {
  mpz_lcm(d_.get_mpz_t(), lower.get_den_mpz_t(), upper.get_den_mpz_t());
  lower_ = lower.get_num() * (d_ / lower.get_den());
  upper_ = upper.get_num() * (d_ / upper.get_den());
  sign_at_lower_ = sign_at(m_integer_, lower_, d_);
}

Rational IsolatedRoot::lower() const { return quotient(lower_, d_); }
Rational IsolatedRoot::upper() const { return quotient(upper_, d_); }

std::pair<std::optional<IsolatedRoot>, std::string> IsolatedRoot::make(const RationalPolynomial& polynomial,
                                                                       const Rational& lower, const Rational& upper) {
  if (polynomial.degree() < 1) return {std::nullopt, "the polynomial has degree < 1"};
  if (!(lower < upper)) return {std::nullopt, "the interval is empty (lower >= upper)"};
  const IntegerPolynomial m = IntegerPolynomial::positive_multiple(polynomial);
  if (sign_at(m, lower) == 0) return {std::nullopt, "the polynomial vanishes at lower"};
  if (sign_at(m, upper) == 0) return {std::nullopt, "the polynomial vanishes at upper"};
  if (gcd(polynomial, polynomial.derivative()).degree() > 0) return {std::nullopt, "the polynomial is not square-free"};
  const std::size_t roots = count_real_roots(sturm_sequence(polynomial), lower, upper);
  if (roots != 1)
    return {std::nullopt, "the polynomial has " + std::to_string(roots) + " roots in (lower, upper), not exactly one"};
  return {IsolatedRoot(polynomial, lower, upper), ""};
}

void IsolatedRoot::bisect() {
  // (lower + upper) / 2 over the doubled common denominator.
  Integer mid = lower_ + upper_;
  lower_ *= 2;
  upper_ *= 2;
  d_ *= 2;
  ++bisections_;
  const int s = sign_at(m_integer_, mid, d_);
  if (s == 0) {
    exact_ = quotient(mid, d_);
  } else if (s == sign_at_lower_) {
    lower_ = std::move(mid);  // a simple root is the only sign change in the interval
  } else {
    upper_ = std::move(mid);
  }
}

int IsolatedRoot::bounded_sign(const IntegerPolynomial& p, long extra) const {
  // α's enclosure rounded outwards 32 bits below the interval's width; p's Horner scheme `extra` bits beyond.
  const long bits = std::max(0L, bit_length(d_) - bit_length(upper_ - lower_)) + 32;
  return evaluate(p, DyadicInterval::enclosing(lower_, upper_, d_, bits), bits + extra).sign();
}

int IsolatedRoot::sign(const IntegerPolynomial& p) {
  if (p.is_zero()) return 0;
  if (exact_) return sign_at(p, *exact_);
  // Every value of p on the closed interval has the bound's sign, α's among them: a proof. The bound fails
  // near a zero of p; then p(α) = 0 when m divides p, else the interval shrinks and the bound sharpens.
  bool divisible_tested = false;
  for (long extra = 64;; extra *= 2) {
    if (const int s = bounded_sign(p, extra); s != 0) return s;
    if (!divisible_tested) {
      if (pseudo_remainder(p, m_integer_).is_zero()) return 0;
      divisible_tested = true;
    }
    if (bisections_ >= kBisectionBudget || extra >= kLargestExtraBits) break;
    for (int i = 0; i < 32 && !exact_ && bisections_ < kBisectionBudget; ++i) bisect();
    if (exact_) return sign_at(p, *exact_);
  }
  // A zero of p at α on a factor of a reducible m, or p(α) too small for the budget.
  return sign_by_sturm(p.to_rational());
}

int IsolatedRoot::sign_by_sturm(const RationalPolynomial& p) {
  if (exact_) return regrasp::sign(p(*exact_));
  const RationalPolynomial r = remainder(p, m_);
  if (r.is_zero()) return 0;
  // Every root of g = gcd(r, m) is a root of m, and α is m's only root in the interval.
  const RationalPolynomial g = gcd(r, m_);
  if (g.degree() > 0 && count_real_roots(sturm_sequence(g), lower(), upper()) > 0) return 0;
  const std::vector<RationalPolynomial> sturm = sturm_sequence(r);
  const IntegerPolynomial r_integer = IntegerPolynomial::positive_multiple(r);
  // r(α) != 0: once the interval is small enough r has no root in it, and its sign there is r(α)'s.
  for (;;) {
    if (exact_) return regrasp::sign(r(*exact_));
    const int at_lower = sign_at(r_integer, lower_, d_);
    if (at_lower != 0 && sign_at(r_integer, upper_, d_) != 0 && count_real_roots(sturm, lower(), upper()) == 0)
      return at_lower;
    bisect();
  }
}

std::pair<Rational, Rational> IsolatedRoot::interval(const Rational& width) {
  while (!exact_ && quotient(upper_ - lower_, d_) > width) bisect();
  if (exact_) return {*exact_, *exact_};
  return {lower(), upper()};
}

}  // namespace regrasp
