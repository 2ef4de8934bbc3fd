// The switching-graph data model: link keys, lookups, counts.
#include "graph/switching_graph.h"
#include "tests/support/small_switching_graph.h"

#include <gtest/gtest.h>

using namespace regrasp;
using regrasp::testing::small_graph;

TEST(SharesThreeFaces, ExactlyThree) {
  EXPECT_TRUE(shares_three_faces({0, 1, 2, 3}, {0, 1, 2, 4}));
  EXPECT_TRUE(shares_three_faces({0, 1, 2, 3}, {1, 2, 3, 9}));
  EXPECT_TRUE(shares_three_faces({0, 5, 6, 7}, {1, 5, 6, 7}));
  EXPECT_FALSE(shares_three_faces({0, 1, 2, 3}, {0, 1, 2, 3}));  // four in common
  EXPECT_FALSE(shares_three_faces({0, 1, 2, 3}, {0, 1, 4, 5}));
  EXPECT_FALSE(shares_three_faces({0, 1, 2, 3}, {4, 5, 6, 7}));
}

TEST(LinkKey, OrderOfTheEndsDoesNotMatter) {
  LinkKey k = make_link_key({1, 2, 3, 9}, {0, 1, 2, 3});
  EXPECT_EQ(k, make_link_key({0, 1, 2, 3}, {1, 2, 3, 9}));
  EXPECT_EQ(k.first, (Combo{0, 1, 2, 3}));
  EXPECT_EQ(link_faces(k), (std::array<std::size_t, 5>{0, 1, 2, 3, 9}));
}

TEST(Lookups, FindCellAndLinkInEitherOrder) {
  SwitchingGraph g = small_graph();
  ASSERT_NE(find_cell(g, {0, 1, 2, 5}), nullptr);
  EXPECT_EQ(find_cell(g, {0, 1, 2, 5})->status, CellStatus::touching);
  EXPECT_EQ(find_cell(g, {0, 1, 2, 6}), nullptr);
  ASSERT_NE(find_link(g, {0, 1, 2, 4}, {0, 1, 2, 3}), nullptr);
  EXPECT_EQ(*find_link(g, {0, 1, 2, 4}, {0, 1, 2, 3})->witness, (Vec3q{1, 2, 3}));
  EXPECT_EQ(find_link(g, {0, 1, 2, 3}, {1, 2, 3, 4}), nullptr);
}

TEST(Counts, ByStatus) {
  SwitchingGraph g = small_graph();
  g.stats["samples"] = 7;
  update_counts(g);
  EXPECT_EQ(g.stats["combos"], 5u);
  EXPECT_EQ(g.stats["cells"], 5u);
  EXPECT_EQ(g.stats["cells_interior"], 4u);
  EXPECT_EQ(g.stats["cells_touching"], 1u);
  EXPECT_EQ(g.stats["cells_empty"], 0u);
  EXPECT_EQ(g.stats["links"], 3u);
  EXPECT_EQ(g.stats["links_interior"], 2u);
  EXPECT_EQ(g.stats["links_touching"], 1u);
  EXPECT_EQ(g.stats["samples"], 7u);  // method counts are kept
}
