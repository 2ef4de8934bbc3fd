// The switching-graph data model: link keys, lookups, counts and the Boost.Graph view for search.
#include "graph/switching_graph.h"
#include "graph/plan/cell_graph.h"

#include <boost/graph/breadth_first_search.hpp>
#include <gtest/gtest.h>

using namespace regrasp;

namespace {

// Cells 0123 (interior), 0124 (interior), 0125 (touching), 1234 (interior), 4567 (interior, isolated).
// Links 0123–0124 (interior), 0124–0125 (touching), 0124–1234 (interior).
SwitchingGraph small_graph() {
  SwitchingGraph g;
  g.object = {"cube.off", 8, "abc"};
  g.mu = Rational(1, 5);
  g.combos = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}, {1, 2, 3, 4}, {4, 5, 6, 7}};
  for (const Combo& c : g.combos) g.cells[c].witness = Vec3q{0, 0, 0};  // default status: interior
  g.cells[{0, 1, 2, 5}].status = CellStatus::touching;
  g.links[make_link_key({0, 1, 2, 3}, {0, 1, 2, 4})].witness = Vec3q{1, 2, 3};
  Link& touching = g.links[make_link_key({0, 1, 2, 4}, {0, 1, 2, 5})];
  touching.status = CellStatus::touching;
  touching.witness = Vec3q{0, 0, 0};
  g.links[make_link_key({0, 1, 2, 4}, {1, 2, 3, 4})];  // interior without a witness
  return g;
}

}  // namespace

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

TEST(StatusNames, RoundTrip) {
  for (CellStatus s : {CellStatus::interior, CellStatus::touching, CellStatus::empty})
    EXPECT_EQ(parse_piece_status(to_string(s)), s);
  EXPECT_FALSE(parse_piece_status("Interior"));
  EXPECT_FALSE(parse_piece_status(""));
}

TEST(AdjacencyGraph, InteriorOnlyByDefault) {
  AdjacencyGraph graph = adjacency_graph(small_graph());
  EXPECT_EQ(boost::num_vertices(graph), 4u);
  EXPECT_EQ(boost::num_edges(graph), 2u);
  // Vertices follow the order of the cells.
  EXPECT_EQ(graph[0].combo, (Combo{0, 1, 2, 3}));
  EXPECT_EQ(graph[1].combo, (Combo{0, 1, 2, 4}));
  EXPECT_EQ(graph[2].combo, (Combo{1, 2, 3, 4}));
  EXPECT_EQ(graph[3].combo, (Combo{4, 5, 6, 7}));
}

TEST(AdjacencyGraph, TouchingOnRequest) {
  AdjacencyGraph graph = adjacency_graph(small_graph(), true);
  EXPECT_EQ(boost::num_vertices(graph), 5u);
  EXPECT_EQ(boost::num_edges(graph), 3u);
}

TEST(AdjacencyGraph, BreadthFirstSearchGivesHopCounts) {
  AdjacencyGraph graph = adjacency_graph(small_graph());
  std::vector<std::size_t> hops(boost::num_vertices(graph), 99);
  hops[0] = 0;
  boost::breadth_first_search(
      graph, boost::vertex(0, graph),
      boost::visitor(boost::make_bfs_visitor(boost::record_distances(hops.data(), boost::on_tree_edge()))));
  // 0123 -> 0124 -> 1234; 4567 is unreachable.
  EXPECT_EQ(hops, (std::vector<std::size_t>{0, 1, 2, 99}));
}
