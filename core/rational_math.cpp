#include "core/rational_math.h"

#include <array>
#include <cstddef>

namespace regrasp {

std::optional<Rational> rational_sqrt(const Rational& q) {
  if (sgn(q) < 0 || !mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t()))
    return std::nullopt;
  Integer n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
  Rational r(n, d);
  r.canonicalize();  // already in lowest terms when q is
  return r;
}

namespace {

// root / scale in lowest terms.
Rational over(const Integer& root, const Integer& scale) {
  Rational r(root, scale);
  r.canonicalize();
  return r;
}

}  // namespace

// With x = q scale²: ⌊√x⌋ = ⌊√⌊x⌋⌋ and ⌈√x⌉ = ⌈√⌈x⌉⌉ for rational x ≥ 0, so integer roots suffice.
Rational sqrt_below(const Rational& q, const Integer& scale) {
  const Rational x = q * scale * scale;
  Integer n, root;
  mpz_fdiv_q(n.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
  mpz_sqrt(root.get_mpz_t(), n.get_mpz_t());
  return over(root, scale);
}

Rational sqrt_above(const Rational& q, const Integer& scale) {
  const Rational x = q * scale * scale;
  Integer n, root;
  mpz_cdiv_q(n.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
  mpz_sqrt(root.get_mpz_t(), n.get_mpz_t());
  if (root * root < n) root += 1;
  return over(root, scale);
}

std::pair<Rational, Rational> sqrt_bracket(const Rational& q, unsigned bits) {
  Integer scale = q.get_den();
  mpz_mul_2exp(scale.get_mpz_t(), scale.get_mpz_t(), bits);
  const Rational lo = sqrt_below(q, scale);
  return {lo, lo + Rational(1) / Rational(scale)};
}

std::string to_decimal(const Rational& q, int digits, Rounding rounding) {
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  Integer n;  // q·10^digits rounded, signed
  if (rounding == Rounding::nearest) {
    const Rational half_up = abs(q) * scale + Rational(1, 2);
    mpz_fdiv_q(n.get_mpz_t(), half_up.get_num_mpz_t(), half_up.get_den_mpz_t());
    if (sgn(q) < 0) n = -n;
  } else {
    const Rational s = q * scale;
    if (rounding == Rounding::up)
      mpz_cdiv_q(n.get_mpz_t(), s.get_num_mpz_t(), s.get_den_mpz_t());
    else
      mpz_fdiv_q(n.get_mpz_t(), s.get_num_mpz_t(), s.get_den_mpz_t());
  }
  std::string t = Integer(abs(n)).get_str();
  if (static_cast<int>(t.size()) <= digits) t.insert(0, static_cast<std::size_t>(digits) + 1 - t.size(), '0');
  t.insert(t.size() - static_cast<std::size_t>(digits), ".");
  return (sgn(n) < 0 ? "-" : "") + t;
}

Integer common_denominator(const Vec3q& v) { return common_denominator(std::array<Rational, 3>{v.x, v.y, v.z}); }

}  // namespace regrasp
