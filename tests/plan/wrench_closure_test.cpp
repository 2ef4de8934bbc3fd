// wrench_closure against tests/data/predicates/wrench_closure.txt: wrench sets of R^6 whose rank, positive
// zero combinations and LP optimum are worked out by hand in the table (the unit cross, the simplex and
// its scaled copy, one-sided and rank-deficient sets).
#include "graph/plan/wrench_closure.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

TEST(WrenchClosureTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t closures = 0, refusals = 0, rank_deficient = 0;
  for (const TableCase& c : read_table("wrench_closure")) {
    SCOPED_TRACE(c.text);
    ASSERT_GE(c.tokens.size(), 4u);
    std::vector<Wrench> wrenches;
    for (std::size_t k = 0; k + 3 < c.tokens.size(); ++k) {
      const std::vector<Rational> v = rationals_token(c.tokens[k]);
      ASSERT_EQ(v.size(), 6u);
      Wrench w;
      std::copy(v.begin(), v.end(), w.begin());
      wrenches.push_back(w);
    }
    const std::string& closure = c.tokens[c.tokens.size() - 3];
    const std::size_t rank = std::stoul(c.tokens[c.tokens.size() - 2]);
    const std::string& t = c.tokens.back();
    const WrenchClosure r = wrench_closure(wrenches);
    ASSERT_TRUE(closure == "closure" || closure == "no_closure");
    EXPECT_EQ(r.closure, closure == "closure");
    EXPECT_EQ(r.rank, rank);
    EXPECT_EQ(r.positive_combination, t != "-");
    if (t != "-") EXPECT_EQ(r.t, rational_token(t));
    (r.closure ? closures : refusals) += 1;
    if (rank < 6) ++rank_deficient;
  }
  EXPECT_GE(closures, 3u);
  EXPECT_GE(refusals, 3u);
  EXPECT_GE(rank_deficient, 1u);
}

TEST(WrenchClosure, NoWrenchIsRefused) { EXPECT_THROW(wrench_closure({}), std::logic_error); }

}  // namespace
}  // namespace regrasp
