// parse_rational reads decimal and fraction text exactly and refuses everything else.
#include "core/rational.h"

#include <gtest/gtest.h>

using regrasp::parse_rational;
using regrasp::Rational;

TEST(ParseRational, DecimalsAreExact) {
  EXPECT_EQ(*parse_rational("0.1"), Rational(1, 10));
  EXPECT_EQ(*parse_rational(".5"), Rational(1, 2));
  EXPECT_EQ(*parse_rational("-2.50"), Rational(-5, 2));
  EXPECT_EQ(*parse_rational("+7"), Rational(7));
  EXPECT_EQ(*parse_rational("3."), Rational(3));
}

TEST(ParseRational, ExponentsAreExact) {
  EXPECT_EQ(*parse_rational("1e-3"), Rational(1, 1000));
  EXPECT_EQ(*parse_rational("2.5E+2"), Rational(250));
  EXPECT_EQ(*parse_rational("-1.25e1"), Rational(-25, 2));
}

TEST(ParseRational, FractionsAreReduced) {
  Rational q = *parse_rational("6/8");
  EXPECT_EQ(q.get_num(), 3);
  EXPECT_EQ(q.get_den(), 4);
  EXPECT_EQ(*parse_rational("-1/5"), Rational(-1, 5));
}

TEST(ParseRational, JunkIsRefused) {
  for (const char* bad : {"", " ", "1.2.3", "1/0", "abc", "1e", "e5", "1/2/3", "--1", "0x10", "nan", "inf",
                          "1,5", "1 ", "1/-2", "1e99999", ".", "+", "-/3"}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(parse_rational(bad).has_value());
  }
}

TEST(ToString, LowestTerms) {
  EXPECT_EQ(regrasp::to_string(Rational(2, 4)), "1/2");
  EXPECT_EQ(regrasp::to_string(Rational(-6, 3)), "-2");
}

TEST(RationalFromDouble, BinaryValueIsExact) {
  EXPECT_EQ(regrasp::rational_from_double(0.5), Rational(1, 2));
  EXPECT_NE(regrasp::rational_from_double(0.1), Rational(1, 10));
  EXPECT_EQ(regrasp::rational_from_double(0.1), Rational(regrasp::Integer("3602879701896397"), regrasp::Integer("36028797018963968")));
}
