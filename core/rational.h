// Exact rational numbers (GMP's mpq_class, named here once) and their strict text form.
// Decimal text is read exactly: "0.1" is 1/10, never the double nearest to it.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

namespace regrasp {

using Rational = mpq_class;
using Integer = mpz_class;

// Parses "12", "-3/4", "0.1", ".5", "1e-3", "2.5E+2", "+7" exactly into lowest terms.
// Returns nullopt for anything else: empty text, junk, a zero denominator, inf or nan.
std::optional<Rational> parse_rational(std::string_view text);

// "p/q" in lowest terms, or "p" when q = 1.
std::string to_string(const Rational& q);

// The exact value of a finite double (every double is a dyadic rational).
Rational rational_from_double(double d);

}  // namespace regrasp
