// The checker's plain arithmetic against known roots and values: polynomial division and gcd, Sturm
// counts, isolated roots and exact signs at them, and signs of sums of square roots.
#include "core/input_error.h"
#include "graph/rational_polynomial.h"
#include "graph/square_root_sum.h"

#include <gtest/gtest.h>

using namespace regrasp;

namespace {

RationalPolynomial poly(std::vector<Rational> c) { return RationalPolynomial(std::move(c)); }

const RationalPolynomial x2_minus_2 = poly({-2, 0, 1});
const RationalPolynomial x3_minus_2 = poly({-2, 0, 0, 1});

IsolatedRoot root(const RationalPolynomial& p, const Rational& lo, const Rational& hi) {
  auto [r, why] = IsolatedRoot::make(p, lo, hi);
  EXPECT_TRUE(r) << why;
  return *r;
}

std::string refusal(const RationalPolynomial& p, const Rational& lo, const Rational& hi) {
  auto [r, why] = IsolatedRoot::make(p, lo, hi);
  EXPECT_FALSE(r);
  return why;
}

}  // namespace

TEST(RationalPolynomial, ArithmeticDivisionAndGcd) {
  const RationalPolynomial a = poly({1, 1});   // x + 1
  const RationalPolynomial b = poly({-1, 1});  // x - 1
  EXPECT_EQ(a * b, poly({-1, 0, 1}));
  EXPECT_EQ(a - a, RationalPolynomial());
  EXPECT_EQ((a * b)(Rational(3)), Rational(8));
  auto [q, r] = divide(x3_minus_2, x2_minus_2);  // x^3 - 2 = x (x^2 - 2) + (2x - 2)
  EXPECT_EQ(q, poly({0, 1}));
  EXPECT_EQ(r, poly({-2, 2}));
  EXPECT_EQ(gcd(a * b * b, b * poly({5, 0, 1})), b);  // monic
  EXPECT_EQ(gcd(a, b), poly({1}));
  EXPECT_EQ(poly({1, 0, 3, 0}).degree(), 2);  // trailing zeros dropped
  EXPECT_EQ(poly({0, 0}).degree(), -1);
  EXPECT_EQ(x3_minus_2.derivative(), poly({0, 0, 3}));
}

TEST(RationalPolynomial, SturmCountsKnownRoots) {
  const auto s = sturm_sequence(x2_minus_2);
  EXPECT_EQ(count_real_roots(s, 1, 2), 1u);  // √2
  EXPECT_EQ(count_real_roots(s, 2, 3), 0u);
  EXPECT_EQ(count_real_roots(s, -2, 2), 2u);  // ±√2
  EXPECT_EQ(count_real_roots(s, Rational(1414, 1000), Rational(1415, 1000)), 1u);
  EXPECT_EQ(count_real_roots(s, Rational(1415, 1000), 2), 0u);
  // (x - 1)(x - 2)(x - 3)(x^2 + 1): three real roots; a double root counts once.
  const RationalPolynomial p = poly({-1, 1}) * poly({-2, 1}) * poly({-3, 1}) * poly({1, 0, 1});
  EXPECT_EQ(count_real_roots(sturm_sequence(p), 0, 10), 3u);
  EXPECT_EQ(count_real_roots(sturm_sequence(p), Rational(3, 2), Rational(5, 2)), 1u);
  EXPECT_EQ(count_real_roots(sturm_sequence(p * poly({-2, 1})), 0, 10), 3u);
}

TEST(IsolatedRoot, RefusesWhatIsNotAnIsolatingInterval) {
  EXPECT_NE(refusal(x2_minus_2, 2, 3).find("0 roots in (lower, upper)"), std::string::npos);
  EXPECT_NE(refusal(x2_minus_2, -2, 2).find("2 roots"), std::string::npos);
  EXPECT_NE(refusal(x2_minus_2, 2, 1).find("empty"), std::string::npos);
  EXPECT_NE(refusal(poly({-4, 0, 1}), 2, 3).find("vanishes at lower"), std::string::npos);
  EXPECT_NE(refusal(poly({-4, 0, 1}), 1, 2).find("vanishes at upper"), std::string::npos);
  EXPECT_NE(refusal(poly({-1, 1}) * poly({-1, 1}) * poly({3, 1}), 0, 2).find("not square-free"), std::string::npos);
  EXPECT_NE(refusal(poly({5}), 0, 2).find("degree < 1"), std::string::npos);
}

TEST(IsolatedRoot, SignsAtSqrt2) {
  IsolatedRoot r = root(x2_minus_2, 1, 2);
  EXPECT_EQ(r.sign(x2_minus_2), 0);
  EXPECT_EQ(r.sign(x3_minus_2), 1);             // 2√2 - 2 > 0
  EXPECT_EQ(r.sign(poly({-3, 2})), -1);         // 2√2 - 3 < 0 (8 < 9)
  EXPECT_EQ(r.sign(poly({0, 0, 0, 0, 1})), 1);  // α^4 = 4
  EXPECT_EQ(r.sign(poly({-4, 0, 0, 0, 1})), 0);
  // √2 = 1.41421356237309504880...: rationals 10^-20 apart on either side.
  const Rational below(Integer("141421356237309504880"), Integer("100000000000000000000"));
  const Rational above = below + Rational(Integer(1), Integer("100000000000000000000"));
  EXPECT_EQ(r.sign(poly({-below, 1})), 1);
  EXPECT_EQ(r.sign(poly({-above, 1})), -1);
  auto [lo, hi] = r.interval(Rational(1, 1000000));
  EXPECT_LE(hi - lo, Rational(1, 1000000));
  EXPECT_LT(lo * lo, 2);
  EXPECT_GT(hi * hi, 2);
}

TEST(IsolatedRoot, SignsAtTheCubeRootOf2) {
  IsolatedRoot r = root(x3_minus_2, 1, 2);
  EXPECT_EQ(r.sign(x2_minus_2), -1);                            // 2^(2/3) ≈ 1.587 < 2
  EXPECT_EQ(r.sign(poly({-1, 0, 0, 0, 0, 0, 0, 0, 0, 1})), 1);  // α^9 - 1 = 7
  EXPECT_EQ(r.sign(poly({-8, 0, 0, 0, 0, 0, 0, 0, 0, 1})), 0);
  EXPECT_EQ(r.sign(poly({Rational(-63, 50), 1})), -1);  // α ≈ 1.2599 < 1.26
}

TEST(IsolatedRoot, ZeroOnAFactorOfAReduciblePolynomial) {
  // m = (x^2 - 2)(x - 3) is square-free; (1, 2) isolates √2. p = (x^2 - 2)(x + 7) is not 0 mod m, but
  // vanishes at √2 (their gcd x^2 - 2 has its root there); x - 3 vanishes at m's other root only.
  const RationalPolynomial m = x2_minus_2 * poly({-3, 1});
  IsolatedRoot r = root(m, 1, 2);
  EXPECT_EQ(r.sign(x2_minus_2 * poly({7, 1})), 0);
  EXPECT_EQ(r.sign(poly({-3, 1})), -1);
  EXPECT_EQ(r.sign(poly({-3, 1}) * poly({1, 1})), -1);
}

TEST(IsolatedRoot, RationalRootMetByBisection) {
  // m = (2x - 3)(x - 5): the root 3/2 is the first bisection point of (1, 2).
  IsolatedRoot r = root(poly({-3, 2}) * poly({-5, 1}), 1, 2);
  EXPECT_EQ(r.sign(poly({-1, 1})), 1);
  EXPECT_EQ(r.sign(poly({-3, 2}) * poly({9, 1})), 0);
  EXPECT_EQ(r.sign(poly({Rational(-3, 2), 1})), 0);
  auto [lo, hi] = r.interval(Rational(1, 10));
  EXPECT_EQ(lo, Rational(3, 2));
  EXPECT_EQ(hi, Rational(3, 2));
}

TEST(SquareRootSum, KnownSigns) {
  SquareRootSum a({2, 3, 10});  // √2 + √3 - √10 ≈ 3.146 - 3.162 < 0
  a.add(1, 1);
  a.add(2, 1);
  a.add(4, -1);
  EXPECT_EQ(a.sign(), -1);
  SquareRootSum b({2, 3, 6});  // √2 √3 - √6 = 0
  b.add(3, 1);
  b.add(4, -1);
  EXPECT_EQ(b.sign(), 0);
  SquareRootSum c({2, 3, 5, 30});  // √2 + √3 + √5 - √30 ≈ 5.382 - 5.477 < 0
  for (unsigned bit : {1u, 2u, 4u}) c.add(bit, 1);
  c.add(8, -1);
  EXPECT_EQ(c.sign(), -1);
  SquareRootSum d({2, 3, 5});  // √2 √3 √5 = √30 = 5.47722557...
  d.add(7, 1);
  SquareRootSum e = d;
  d.add(0, Rational(-54772, 10000));
  e.add(0, Rational(-54773, 10000));
  EXPECT_EQ(d.sign(), 1);
  EXPECT_EQ(e.sign(), -1);
  SquareRootSum f({0, 7});  // 3 √0 - √7 + 2 < 0 (√7 > 2)
  f.add(1, 3);
  f.add(2, -1);
  f.add(0, 2);
  EXPECT_EQ(f.sign(), -1);
  EXPECT_THROW(SquareRootSum({-1}), InputError);
}
