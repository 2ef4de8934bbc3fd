// The Boost.Graph view of a switching graph that the planner searches (graph/plan/cell_graph.h).
#include "graph/plan/cell_graph.h"
#include "tests/support/small_switching_graph.h"

#include <boost/graph/breadth_first_search.hpp>
#include <gtest/gtest.h>

using namespace regrasp;
using regrasp::testing::small_graph;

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
