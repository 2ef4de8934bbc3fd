// core/rational_math.h on known values: exact roots of rational squares, bounds and brackets that hold the
// root with the stated width, decimal text rounded down, up and to nearest, and common denominators.
#include "core/rational_math.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace regrasp;

TEST(RationalMath, RationalSqrtOfSquaresOnly) {
  EXPECT_EQ(rational_sqrt(Rational(9, 4)), Rational(3, 2));
  Rational reduced(8, 18);  // gmpxx keeps 8/18 until canonicalised; every Rational here is canonical
  reduced.canonicalize();
  EXPECT_EQ(rational_sqrt(reduced), Rational(2, 3));
  EXPECT_EQ(rational_sqrt(Rational(0)), Rational(0));
  EXPECT_EQ(rational_sqrt(Rational(1)), Rational(1));
  EXPECT_EQ(rational_sqrt(Rational(144, 169)), Rational(12, 13));
  EXPECT_EQ(rational_sqrt(Rational(2)), std::nullopt);
  EXPECT_EQ(rational_sqrt(Rational(9, 2)), std::nullopt);  // square numerator only
  EXPECT_EQ(rational_sqrt(Rational(2, 9)), std::nullopt);  // square denominator only
  EXPECT_EQ(rational_sqrt(Rational(-4)), std::nullopt);
}

TEST(RationalMath, SqrtBelowAndAboveAreTheNearestMultiplesOfOneOverScale) {
  for (const Rational& q : {Rational(2), Rational(1, 3), Rational(10, 7), Rational(1000003), Rational(1, 9)})
    for (long s : {1L, 2L, 3L, 1024L, 1000000007L}) {
      SCOPED_TRACE(::testing::Message() << q << " scale " << s);
      const Integer scale(s);
      const Rational lo = sqrt_below(q, scale), hi = sqrt_above(q, scale);
      EXPECT_LE(lo * lo, q);
      EXPECT_GE(hi * hi, q);
      EXPECT_EQ(Rational(lo * scale).get_den(), 1);  // multiples of 1/scale
      EXPECT_EQ(Rational(hi * scale).get_den(), 1);
      EXPECT_LE(hi - lo, Rational(1) / Rational(scale));
      // The nearest ones: one step further would cross √q.
      const Rational step = Rational(1) / Rational(scale);
      EXPECT_GT((lo + step) * (lo + step), q);
      if (sgn(hi) > 0) EXPECT_LT((hi - step) * (hi - step), q);
    }
  EXPECT_EQ(sqrt_below(Rational(1, 9), Integer(8)), Rational(1, 4));  // √(1/9) 8 = 2.67
  EXPECT_EQ(sqrt_above(Rational(1, 9), Integer(8)), Rational(3, 8));
  EXPECT_EQ(sqrt_below(Rational(9, 4), Integer(2)), Rational(3, 2));  // on the grid: both exact
  EXPECT_EQ(sqrt_above(Rational(9, 4), Integer(2)), Rational(3, 2));
  EXPECT_EQ(sqrt_above(Rational(0), Integer(5)), Rational(0));
}

TEST(RationalMath, SqrtBracketHoldsTheRootWithTheStatedWidth) {
  for (const Rational& q : {Rational(2), Rational(1, 3), Rational(10, 7), Rational(1000003), Rational(9, 4)})
    for (unsigned bits : {0u, 1u, 40u, 64u}) {
      SCOPED_TRACE(::testing::Message() << q << " bits " << bits);
      const auto [lo, hi] = sqrt_bracket(q, bits);
      EXPECT_LE(lo * lo, q);
      EXPECT_GT(hi * hi, q);  // hi is always strictly above
      Rational width(1, q.get_den());
      for (unsigned k = 0; k < bits; ++k) width /= 2;
      EXPECT_EQ(hi - lo, width);
    }
  // An exact root on the grid is the lower end.
  EXPECT_EQ(sqrt_bracket(Rational(9, 4), 10).first, Rational(3, 2));
  EXPECT_EQ(sqrt_bracket(Rational(0), 5).first, Rational(0));
}

TEST(RationalMath, DecimalTextRoundsAsAsked) {
  EXPECT_EQ(to_decimal(Rational(1, 3), 3, Rounding::down), "0.333");
  EXPECT_EQ(to_decimal(Rational(1, 3), 3, Rounding::up), "0.334");
  EXPECT_EQ(to_decimal(Rational(1, 3), 3, Rounding::nearest), "0.333");
  EXPECT_EQ(to_decimal(Rational(-1, 3), 3, Rounding::down), "-0.334");
  EXPECT_EQ(to_decimal(Rational(-1, 3), 3, Rounding::up), "-0.333");
  EXPECT_EQ(to_decimal(Rational(-1, 3), 3, Rounding::nearest), "-0.333");
  EXPECT_EQ(to_decimal(Rational(2, 3), 2, Rounding::nearest), "0.67");
  EXPECT_EQ(to_decimal(Rational(1, 200), 2, Rounding::nearest), "0.01");     // a half: away from zero
  EXPECT_EQ(to_decimal(Rational(-1, 2000), 3, Rounding::nearest), "-0.001");
  EXPECT_EQ(to_decimal(Rational(-1, 3000), 3, Rounding::up), "0.000");      // no sign on zero
  EXPECT_EQ(to_decimal(Rational(-1, 3000), 3, Rounding::nearest), "0.000");
  EXPECT_EQ(to_decimal(Rational(-1, 3000), 3, Rounding::down), "-0.001");
  EXPECT_EQ(to_decimal(Rational(5), 2, Rounding::down), "5.00");
  EXPECT_EQ(to_decimal(Rational(-123456, 100), 1, Rounding::up), "-1234.5");
}

TEST(RationalMath, CommonDenominatorIsTheLeastScale) {
  EXPECT_EQ(common_denominator(std::vector<Rational>{Rational(1, 2), Rational(1, 3), Rational(5)}), 6);
  EXPECT_EQ(common_denominator(std::vector<Rational>{}), 1);
  EXPECT_EQ(common_denominator(Vec3q{Rational(1, 4), Rational(-1, 6), Rational(0)}), 12);
  EXPECT_EQ(common_denominator(Vec3q{Rational(2), Rational(3), Rational(4)}), 1);
}

}  // namespace
