#include "core/rational.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace regrasp {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

Integer integer_from_digits(std::string_view digits) {
  return Integer(std::string(digits), 10);
}

// Optional sign, digits, optional fraction, optional exponent: the decimal grammar.
std::optional<Rational> parse_decimal(std::string_view s) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    std::string_view exp_text = s.substr(e + 1);
    s = s.substr(0, e);
    bool exp_negative = false;
    if (!exp_text.empty() && (exp_text[0] == '+' || exp_text[0] == '-')) {
      exp_negative = exp_text[0] == '-';
      exp_text.remove_prefix(1);
    }
    // Exponents beyond a few thousand are not coordinates; refuse them rather than allocate.
    if (!all_digits(exp_text) || exp_text.size() > 4) return std::nullopt;
    exponent = std::stol(std::string(exp_text));
    if (exp_negative) exponent = -exponent;
  }
  std::string_view whole = s, fraction;
  if (auto dot = s.find('.'); dot != std::string_view::npos) {
    whole = s.substr(0, dot);
    fraction = s.substr(dot + 1);
  }
  if (whole.empty() && fraction.empty()) return std::nullopt;
  if (!whole.empty() && !all_digits(whole)) return std::nullopt;
  if (!fraction.empty() && !all_digits(fraction)) return std::nullopt;
  std::string digits = std::string(whole) + std::string(fraction);
  exponent -= static_cast<long>(fraction.size());
  Rational value(integer_from_digits(digits));
  Integer ten_power;
  mpz_ui_pow_ui(ten_power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
  if (exponent >= 0)
    value *= ten_power;
  else
    value /= ten_power;
  value.canonicalize();
  return negative ? Rational(-value) : value;
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text) {
  if (auto slash = text.find('/'); slash != std::string_view::npos) {
    std::string_view num = text.substr(0, slash), den = text.substr(slash + 1);
    bool negative = false;
    if (!num.empty() && (num[0] == '+' || num[0] == '-')) {
      negative = num[0] == '-';
      num.remove_prefix(1);
    }
    if (!all_digits(num) || !all_digits(den)) return std::nullopt;
    Integer d = integer_from_digits(den);
    if (d == 0) return std::nullopt;
    Rational q(integer_from_digits(num), d);
    q.canonicalize();
    return negative ? Rational(-q) : q;
  }
  return parse_decimal(text);
}

std::string to_string(const Rational& q) {
  Rational r = q;
  r.canonicalize();
  return r.get_str(10);
}

Rational rational_from_double(double d) {
  if (!std::isfinite(d)) throw std::invalid_argument("rational_from_double: not a finite number");
  Rational q;
  mpq_set_d(q.get_mpq_t(), d);  // exact: mpq_set_d converts without rounding
  return q;
}

}  // namespace regrasp
