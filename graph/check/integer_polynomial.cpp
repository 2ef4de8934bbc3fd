#include "graph/check/integer_polynomial.h"

#include "core/precondition.h"
#include "graph/check/rational_polynomial.h"

#include <algorithm>
#include <stdexcept>

namespace regrasp {

IntegerPolynomial::IntegerPolynomial(std::vector<Integer> coefficients) : c_(std::move(coefficients)) { trim(); }

void IntegerPolynomial::trim() {
  while (!c_.empty() && c_.back() == 0) c_.pop_back();
}

IntegerPolynomial IntegerPolynomial::positive_multiple(const RationalPolynomial& p) {
  Integer denominators = 1, content = 0;
  for (const Rational& c : p.coefficients()) mpz_lcm(denominators.get_mpz_t(), denominators.get_mpz_t(), c.get_den_mpz_t());
  std::vector<Integer> c;
  c.reserve(p.coefficients().size());
  for (const Rational& q : p.coefficients()) {
    c.push_back(q.get_num() * (denominators / q.get_den()));
    mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), c.back().get_mpz_t());
  }
  if (content > 1)
    for (Integer& x : c) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), content.get_mpz_t());
  return IntegerPolynomial(std::move(c));
}

RationalPolynomial IntegerPolynomial::to_rational() const { return RationalPolynomial::from_integers(c_); }

IntegerPolynomial operator+(const IntegerPolynomial& a, const IntegerPolynomial& b) {
  std::vector<Integer> c(std::max(a.c_.size(), b.c_.size()));
  for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] += a.c_[k];
  for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] += b.c_[k];
  return IntegerPolynomial(std::move(c));
}

IntegerPolynomial operator-(const IntegerPolynomial& a, const IntegerPolynomial& b) {
  std::vector<Integer> c(std::max(a.c_.size(), b.c_.size()));
  for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] += a.c_[k];
  for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] -= b.c_[k];
  return IntegerPolynomial(std::move(c));
}

IntegerPolynomial operator*(const IntegerPolynomial& a, const IntegerPolynomial& b) {
  if (a.is_zero() || b.is_zero()) return {};
  std::vector<Integer> c(a.c_.size() + b.c_.size() - 1);
  for (std::size_t i = 0; i < a.c_.size(); ++i)
    for (std::size_t j = 0; j < b.c_.size(); ++j) mpz_addmul(c[i + j].get_mpz_t(), a.c_[i].get_mpz_t(), b.c_[j].get_mpz_t());
  return IntegerPolynomial(std::move(c));
}

IntegerPolynomial operator*(const Integer& s, const IntegerPolynomial& a) {
  std::vector<Integer> c = a.c_;
  for (Integer& x : c) x *= s;
  return IntegerPolynomial(std::move(c));
}

int sign_at(const IntegerPolynomial& p, const Integer& numerator, const Integer& denominator) {
  const std::vector<Integer>& c = p.coefficients();
  if (c.empty()) return 0;
  // v_k = sum_{i >= k} c_i numerator^(i-k) denominator^(deg-i): v_k = v_{k+1} numerator + c_k denominator^(deg-k).
  Integer value = c.back(), power = 1;
  for (std::size_t k = c.size() - 1; k-- > 0;) {
    power *= denominator;
    value *= numerator;
    mpz_addmul(value.get_mpz_t(), c[k].get_mpz_t(), power.get_mpz_t());
  }
  return sgn(value);
}

int sign_at(const IntegerPolynomial& p, const Rational& t) { return sign_at(p, t.get_num(), t.get_den()); }

IntegerPolynomial pseudo_remainder(const IntegerPolynomial& a, const IntegerPolynomial& b) {
  REGRASP_PRECONDITION(!b.is_zero(), "no pseudo-division by the zero polynomial");
  std::vector<Integer> r = a.coefficients();
  const std::vector<Integer>& d = b.coefficients();
  const Integer lead = abs(d.back());
  const int lead_sign = sgn(d.back());
  // r <- |lc| r - sign(lc) r_top x^(deg r - deg b) b cancels r's top coefficient.
  while (r.size() >= d.size()) {
    const Integer top = lead_sign * r.back();
    const std::size_t shift = r.size() - d.size();
    for (std::size_t j = 0; j + 1 < r.size(); ++j) r[j] *= lead;
    for (std::size_t j = 0; j + 1 < d.size(); ++j) mpz_submul(r[shift + j].get_mpz_t(), top.get_mpz_t(), d[j].get_mpz_t());
    r.pop_back();
    while (!r.empty() && r.back() == 0) r.pop_back();
  }
  return IntegerPolynomial(std::move(r));
}

}  // namespace regrasp
