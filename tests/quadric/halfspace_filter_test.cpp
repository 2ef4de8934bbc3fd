// filter_halfspaces against tests/data/predicates/halfspace_filter.txt: systems of half-spaces whose
// emptiness (a Farkas sum of rows, worked out in the table) or interior point is known by hand. "empty"
// must only ever be said of an empty system; "nonempty_likely" of a robustly non-empty one.
#include "quadric/faceted/halfspace_filter.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

const char* name(HalfSpaceFilter f) {
  switch (f) {
    case HalfSpaceFilter::nonempty_likely: return "nonempty_likely";
    case HalfSpaceFilter::empty: return "empty";
    case HalfSpaceFilter::unknown: return "unknown";
  }
  return "?";
}

TEST(HalfSpaceFilterTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t empty = 0, nonempty = 0, hedged = 0;
  for (const TableCase& c : read_table("halfspace_filter")) {
    SCOPED_TRACE(c.text);
    ASSERT_GE(c.tokens.size(), 5u);
    const LpFrame frame = lp_frame(table_object(c.tokens[0]));
    std::vector<HalfSpace> halfspaces;
    for (std::size_t k = 1; k + 1 < c.tokens.size(); ++k) {
      const std::vector<Rational> v = rationals_token(c.tokens[k]);
      ASSERT_EQ(v.size(), 4u);
      halfspaces.push_back({{v[0], v[1], v[2]}, v[3]});
    }
    const std::string answer = name(filter_halfspaces(frame, halfspaces));
    const std::string& expected = c.tokens.back();
    if (expected == "not_empty") {
      ++hedged;
      EXPECT_NE(answer, "empty");
    } else if (expected == "not_nonempty") {
      ++hedged;
      EXPECT_NE(answer, "nonempty_likely");
    } else {
      (expected == "empty" ? empty : nonempty) += 1;
      EXPECT_EQ(answer, expected);
    }
  }
  EXPECT_GE(empty, 2u);
  EXPECT_GE(nonempty, 2u);
  EXPECT_GE(hedged, 3u);
}

}  // namespace
}  // namespace regrasp
