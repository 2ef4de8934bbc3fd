#include "graph/check/square_root_sum.h"

#include "core/precondition.h"

namespace regrasp {
namespace {

using Coefficients = std::vector<Rational>;  // indexed by subset of the first k radicals

// a * b with sqrt(q_i)^2 = q_i: subsets multiply by symmetric difference.
Coefficients multiply(const Coefficients& a, const Coefficients& b, const std::vector<Rational>& q) {
  Coefficients c(a.size());
  for (unsigned s = 0; s < a.size(); ++s) {
    if (a[s] == 0) continue;
    for (unsigned t = 0; t < b.size(); ++t) {
      if (b[t] == 0) continue;
      Rational term = a[s] * b[t];
      for (unsigned i = 0, both = s & t; both != 0; ++i, both >>= 1)
        if (both & 1u) term *= q[i];
      c[s ^ t] += term;
    }
  }
  return c;
}

// The sign of sum c_S prod sqrt(q_i) over the first k radicals (c has 2^k entries). Write it as
// P + Q sqrt(q) in the last radical: the signs of P and Q settle it unless they differ, and then
// P^2 - Q^2 q, free of that radical, has the sign of |P| - |Q| sqrt(q).
int sign_of(const Coefficients& c, const std::vector<Rational>& q, std::size_t k) {
  if (k == 0) return sgn(c[0]);
  const std::size_t half = std::size_t{1} << (k - 1);
  Coefficients p(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(half));
  Coefficients r(c.begin() + static_cast<std::ptrdiff_t>(half), c.end());
  const int sp = sign_of(p, q, k - 1);
  const int sr = q[k - 1] == 0 ? 0 : sign_of(r, q, k - 1);
  if (sr == 0) return sp;
  if (sp == 0 || sp == sr) return sp == 0 ? sr : sp;
  Coefficients diff = multiply(p, p, q);
  const Coefficients rr = multiply(r, r, q);
  for (std::size_t s = 0; s < half; ++s) diff[s] -= rr[s] * q[k - 1];
  return sp * sign_of(diff, q, k - 1);
}

}  // namespace

SquareRootSum::SquareRootSum(std::vector<Rational> radicands) : radicands_(std::move(radicands)) {
  REGRASP_PRECONDITION(radicands_.size() <= 16, "at most 16 radicals");
  for (const Rational& q : radicands_) REGRASP_PRECONDITION(q >= 0, "a negative radicand " + to_string(q));
  coefficients_.assign(std::size_t{1} << radicands_.size(), Rational(0));
}

void SquareRootSum::add(unsigned subset, const Rational& c) { coefficients_.at(subset) += c; }

int SquareRootSum::sign() const { return sign_of(coefficients_, radicands_, radicands_.size()); }

}  // namespace regrasp
