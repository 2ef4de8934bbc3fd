#include "graph/plan/cell_graph.h"

#include <map>

namespace regrasp {

AdjacencyGraph adjacency_graph(const SwitchingGraph& g, bool include_touching) {
  auto accepted = [include_touching](CellStatus s) {
    return s == CellStatus::interior || (include_touching && s == CellStatus::touching);
  };
  AdjacencyGraph graph;
  std::map<Combo, AdjacencyGraph::vertex_descriptor> vertex;
  for (const auto& [combo, cell] : g.cells)
    if (accepted(cell.status)) vertex.emplace(combo, boost::add_vertex(AdjacencyVertex{combo}, graph));
  for (const auto& [key, link] : g.links) {
    if (!accepted(link.status)) continue;
    auto a = vertex.find(key.first), b = vertex.find(key.second);
    if (a != vertex.end() && b != vertex.end()) boost::add_edge(a->second, b->second, AdjacencyEdge{key}, graph);
  }
  return graph;
}

}  // namespace regrasp
