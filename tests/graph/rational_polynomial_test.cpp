// The checker's plain arithmetic against known roots and values: polynomial division and gcd, Sturm
// counts, integer polynomials and dyadic interval bounds, isolated roots and exact signs at them (the
// interval route against the Sturm route and against independent values), and signs of sums of square roots.
#include "core/precondition.h"
#include "graph/check/dyadic_interval.h"
#include "graph/check/integer_polynomial.h"
#include "graph/check/rational_polynomial.h"
#include "graph/check/square_root_sum.h"

#include <gtest/gtest.h>

#include <random>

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
  EXPECT_THROW(SquareRootSum({-1}), PreconditionError);
}

TEST(IntegerPolynomial, ArithmeticSignsAndPseudoRemainders) {
  const IntegerPolynomial a({Integer(1), Integer(1)});   // x + 1
  const IntegerPolynomial b({Integer(-1), Integer(1)});  // x - 1
  EXPECT_EQ(a * b, IntegerPolynomial({Integer(-1), Integer(0), Integer(1)}));
  EXPECT_TRUE((a - a).is_zero());
  EXPECT_EQ(IntegerPolynomial::positive_multiple(poly({Rational(-3, 4), Rational(3, 2)})),
            IntegerPolynomial({Integer(-1), Integer(2)}));  // (3/4)(2x - 1)
  EXPECT_EQ(IntegerPolynomial::positive_multiple(poly({Rational(3, 4), Rational(-3, 2)})),
            IntegerPolynomial({Integer(1), Integer(-2)}));  // the sign is kept
  const IntegerPolynomial p({Integer(-2), Integer(0), Integer(3)});  // 3x^2 - 2
  EXPECT_EQ(sign_at(p, Rational(4, 5)), -1);                      // 48/25 < 2
  EXPECT_EQ(sign_at(p, Rational(-5, 6)), 1);                      // 75/36 > 2
  EXPECT_EQ(sign_at(IntegerPolynomial({Integer(-4), Integer(6)}), Rational(2, 3)), 0);
  // 2x - 1 divides (2x - 1)(x^2 + 3), not x^2 + 3; x^2 + 3 divides itself times 5.
  const IntegerPolynomial l({Integer(-1), Integer(2)}), q({Integer(3), Integer(0), Integer(1)});
  EXPECT_TRUE(pseudo_remainder(l * q, l).is_zero());
  EXPECT_FALSE(pseudo_remainder(q, l).is_zero());
  EXPECT_TRUE(pseudo_remainder(Integer(5) * q, q).is_zero());
  EXPECT_EQ(pseudo_remainder(a, q), a);  // lower degree: itself
  // The remainder of x^2 + 3 by -(2x - 1) is |-2|^2 (1/4 + 3) = 13.
  EXPECT_EQ(pseudo_remainder(q, Integer(-1) * l), IntegerPolynomial({Integer(13)}));
}

TEST(DyadicInterval, EnclosuresContainEveryValue) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<long> coefficient(-1000, 1000);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    std::vector<Integer> c(1 + trial % 9);
    for (Integer& x : c) x = coefficient(random);
    const IntegerPolynomial p(c);
    const Integer lo = coefficient(random), d = 1 + (coefficient(random) + 1000) % 97;
    const Integer hi = lo + (coefficient(random) + 1000) % 50;
    for (long bits : {2L, 8L, 40L, 400L}) {
      const DyadicInterval x = DyadicInterval::enclosing(lo, hi, d, bits);
      EXPECT_LE(x.lower(), Rational(lo, d));
      EXPECT_GE(x.upper(), Rational(hi, d));
      const DyadicInterval v = evaluate(p, x, bits);
      for (int k = 0; k <= 4; ++k) {
        Rational t = Rational(lo * (4 - k) + hi * k, d * 4);
        t.canonicalize();
        const Rational value = p.to_rational()(t);
        EXPECT_LE(v.lower(), value);
        EXPECT_GE(v.upper(), value);
      }
    }
  }
  // A tight bound proves a sign; a loose one says 0. x^2 - 2 on [1.4, 1.5] and [1, 2].
  const IntegerPolynomial x2({Integer(-2), Integer(0), Integer(1)});
  EXPECT_EQ(evaluate(x2, DyadicInterval::enclosing(14, 15, 10, 60), 60).sign(), 0);
  EXPECT_EQ(evaluate(x2, DyadicInterval::enclosing(142, 143, 100, 60), 60).sign(), 1);
  EXPECT_EQ(evaluate(x2, DyadicInterval::enclosing(140, 141, 100, 60), 60).sign(), -1);
}

namespace {

// p(√c) = E + O √c: the independent value of a sign at √c.
int sign_at_square_root(const RationalPolynomial& p, long c) {
  SquareRootSum s({Rational(c)});
  Rational power = 1;
  for (std::size_t k = 0; k < p.coefficients().size(); ++k) {
    s.add(k % 2, p.coefficients()[k] * power);
    if (k % 2 == 1) power *= c;
  }
  return s.sign();
}

Rational power_of_two(long k) {
  Rational r(1);
  if (k >= 0)
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  else
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
  return r;
}

// floor(√c 2^k) / 2^k.
Rational square_root_below(long c, long k) {
  Integer n = Integer(c) << static_cast<mp_bitcnt_t>(2 * k);
  mpz_sqrt(n.get_mpz_t(), n.get_mpz_t());
  return Rational(n) * power_of_two(-k);
}

struct RandomPolynomials {
  std::mt19937_64 random{2026};
  RationalPolynomial next(int degree, int bits) {
    std::vector<Rational> c(static_cast<std::size_t>(degree) + 1);
    for (Rational& x : c) {
      Integer v;
      for (int b = 0; b < bits; b += 32) v = (v << 32) + Integer(static_cast<unsigned long>(random() & 0xffffffffu));
      if (random() % 2) v = -v;
      x = Rational(v);
    }
    return RationalPolynomial(std::move(c));
  }
  long below(long n) { return static_cast<long>(random() % static_cast<unsigned long>(n)); }
};

}  // namespace

// α = √c (c not a square) as a root of the reducible m = (x^2 - c)(x - r)(x - s), on intervals from 2^-1 to
// 2^-130 wide, some with an end 2^-130 from α; and α = a rational root a/b of m = (bx - a)(x^2 - c), some
// at the midpoint of their interval (met exactly by bisection), some 2^-130 inside an end. Every sign of
// the interval route equals the Sturm route's and the independent value (square-root sums; rationals).
TEST(IsolatedRoot, IntervalBoundsAgreeWithSturmAndWithIndependentValues) {
  RandomPolynomials random;
  for (int trial = 0; trial < 120; ++trial) {
    SCOPED_TRACE(trial);
    const long c = 2 + random.below(40);
    const Rational below_root = square_root_below(c, 140);
    if (below_root * below_root == c) continue;  // a square
    const RationalPolynomial radical = poly({-c, 0, 1});
    const bool rational_root = trial % 2 == 1;
    RationalPolynomial m, factor_at_alpha, other_factor;
    Rational lower, upper, alpha_if_rational;
    if (!rational_root) {
      // Extra roots r, s far from √c, so the interval still isolates it.
      const Rational r = Rational(-1 - random.below(50), 1 + random.below(7));
      const Rational s = Rational(c + 2 + random.below(50), 1);
      other_factor = poly({-r, 1}) * poly({-s, 1});
      factor_at_alpha = radical;
      m = radical * other_factor;
      const long k = 1 + random.below(130);
      lower = square_root_below(c, k);
      upper = lower + power_of_two(-k);
      if (trial % 6 == 0) lower = below_root - power_of_two(-130);  // α near the lower end
      if (trial % 6 == 2) upper = below_root + power_of_two(-130);  // α near the upper end
    } else {
      const long b = 1 + random.below(9);
      alpha_if_rational = Rational(c + 3 + random.below(40), b);  // above √c + 1
      alpha_if_rational.canonicalize();
      factor_at_alpha = poly({-alpha_if_rational, 1});
      other_factor = radical;
      m = poly({-alpha_if_rational * b, Rational(b)}) * radical;
      const Rational delta = power_of_two(-1 - random.below(130));
      lower = alpha_if_rational - delta;
      upper = alpha_if_rational + (trial % 3 == 0 ? delta : power_of_two(-1 - random.below(130)));
    }
    const auto truth = [&](const RationalPolynomial& p) {
      return rational_root ? sign(p(alpha_if_rational)) : sign_at_square_root(p, c);
    };
    auto [shared, why] = IsolatedRoot::make(m, lower, upper);
    ASSERT_TRUE(shared) << why;
    std::vector<RationalPolynomial> ps;
    for (int k = 0; k < 4; ++k) ps.push_back(random.next(static_cast<int>(random.below(11)), k == 3 ? 300 : 32));
    ps.push_back(factor_at_alpha * random.next(static_cast<int>(random.below(6)), 64));  // p(α) = 0
    ps.push_back(factor_at_alpha);
    ps.push_back(other_factor * random.next(static_cast<int>(random.below(4)), 16));  // zero elsewhere only
    ps.push_back(m);
    // Tiny non-zero values: x - t with t 2^-120 from α, and 2^200 (x^2 - c) + 1.
    const Rational near = rational_root ? alpha_if_rational : below_root;
    ps.push_back(poly({-(near + power_of_two(-120)), 1}));
    ps.push_back(poly({-(near - power_of_two(-120)), 1}));
    ps.push_back(power_of_two(200) * factor_at_alpha * factor_at_alpha + poly({1}));
    for (std::size_t i = 0; i < ps.size(); ++i) {
      SCOPED_TRACE(i);
      const int expected = truth(ps[i]);
      auto [fresh, why_fresh] = IsolatedRoot::make(m, lower, upper);
      auto [reference, why_reference] = IsolatedRoot::make(m, lower, upper);
      EXPECT_EQ(fresh->sign(ps[i]), expected);
      EXPECT_EQ(shared->sign(ps[i]), expected);  // after the refinements of the signs before
      EXPECT_EQ(reference->sign_by_sturm(ps[i]), expected);
    }
  }
}
