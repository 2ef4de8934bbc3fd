// The switching graph as a Boost.Graph for search, in the spirit of OMPL's PlannerDataGraph: the
// planner's view of graph/switching_graph.h, kept here so the graph model does not compile Boost.Graph.
#pragma once

#include "graph/switching_graph.h"

#include <boost/graph/adjacency_list.hpp>

namespace regrasp {

// One vertex per cell whose status is accepted, one edge per accepted link between two such vertices.
struct AdjacencyVertex {
  Combo combo;
};
struct AdjacencyEdge {
  LinkKey link;
};
using AdjacencyGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, AdjacencyVertex,
                                             AdjacencyEdge>;

// Inputs: g; include_touching adds touching cells and links (SPEC §3 leaves them out by default).
// Output: vertices in the order of g.cells, edges in the order of g.links.
AdjacencyGraph adjacency_graph(const SwitchingGraph& g, bool include_touching = false);

}  // namespace regrasp
