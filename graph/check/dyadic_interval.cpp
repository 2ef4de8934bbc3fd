#include "graph/check/dyadic_interval.h"

#include "core/precondition.h"
#include "graph/check/integer_polynomial.h"

#include <algorithm>

namespace regrasp {
namespace {

long bit_length(const Integer& x) { return x == 0 ? 0 : static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)); }

Integer shifted_left(const Integer& x, long bits) {
  Integer r;
  mpz_mul_2exp(r.get_mpz_t(), x.get_mpz_t(), static_cast<mp_bitcnt_t>(bits));
  return r;
}

}  // namespace

DyadicInterval::DyadicInterval(Integer lo, Integer hi, long exponent)
    : lo_(std::move(lo)), hi_(std::move(hi)), exponent_(exponent) {
  REGRASP_PRECONDITION(lo_ <= hi_, "an interval lists its lower end first");
}

DyadicInterval DyadicInterval::enclosing(const Integer& lower, const Integer& upper, const Integer& d, long bits) {
  REGRASP_PRECONDITION(d > 0 && lower <= upper, "a positive denominator and lower <= upper");
  Integer lo = shifted_left(lower, bits), hi = shifted_left(upper, bits);
  mpz_fdiv_q(lo.get_mpz_t(), lo.get_mpz_t(), d.get_mpz_t());
  mpz_cdiv_q(hi.get_mpz_t(), hi.get_mpz_t(), d.get_mpz_t());
  return {std::move(lo), std::move(hi), -bits};
}

namespace {

Rational times_power_of_two(const Integer& x, long exponent) {
  Rational r(x);
  if (exponent >= 0)
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(exponent));
  else
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-exponent));
  return r;
}

}  // namespace

Rational DyadicInterval::lower() const { return times_power_of_two(lo_, exponent_); }
Rational DyadicInterval::upper() const { return times_power_of_two(hi_, exponent_); }

int DyadicInterval::sign() const {
  if (sgn(lo_) > 0) return 1;
  if (sgn(hi_) < 0) return -1;
  return 0;
}

DyadicInterval DyadicInterval::rounded(long bits) const {
  const long excess = std::max(bit_length(lo_), bit_length(hi_)) - bits;
  if (excess <= 0) return *this;
  DyadicInterval r = *this;
  mpz_fdiv_q_2exp(r.lo_.get_mpz_t(), lo_.get_mpz_t(), static_cast<mp_bitcnt_t>(excess));
  mpz_cdiv_q_2exp(r.hi_.get_mpz_t(), hi_.get_mpz_t(), static_cast<mp_bitcnt_t>(excess));
  r.exponent_ += excess;
  return r;
}

DyadicInterval operator+(const DyadicInterval& a, const DyadicInterval& b) {
  const long e = std::min(a.exponent_, b.exponent_);
  return {shifted_left(a.lo_, a.exponent_ - e) + shifted_left(b.lo_, b.exponent_ - e),
          shifted_left(a.hi_, a.exponent_ - e) + shifted_left(b.hi_, b.exponent_ - e), e};
}

DyadicInterval operator*(const DyadicInterval& a, const DyadicInterval& b) {
  const long e = a.exponent_ + b.exponent_;
  if (sgn(a.lo_) >= 0 && sgn(b.lo_) >= 0) return {a.lo_ * b.lo_, a.hi_ * b.hi_, e};
  const Integer p[4] = {a.lo_ * b.lo_, a.lo_ * b.hi_, a.hi_ * b.lo_, a.hi_ * b.hi_};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4), e};
}

DyadicInterval evaluate(const IntegerPolynomial& p, const DyadicInterval& x, long bits) {
  const std::vector<Integer>& c = p.coefficients();
  if (c.empty()) return DyadicInterval::point(0);
  DyadicInterval value = DyadicInterval::point(c.back()).rounded(bits);
  for (std::size_t k = c.size() - 1; k-- > 0;)
    value = (value * x + DyadicInterval::point(c[k]).rounded(bits)).rounded(bits);
  return value;
}

}  // namespace regrasp
