// Prints the table of papers/plans.md §7: for pairs of cells in one component of a switching graph (all, or random),
// how often the roadmap plans from one combo to the other, by their distance in the cell graph (links),
// each plan checked by the independent verifier (Proposition 1).
#include "core/errors.h"
#include "core/read_polyhedron.h"
#include "core/stopwatch.h"
#include "graph/graph_json.h"
#include "graph/plan/plan_search.h"
#include "graph/plan/plan_verifier.h"

#include <CLI/CLI.hpp>
#include <boost/graph/breadth_first_search.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <string>

using namespace regrasp;

int main(int argc, char** argv) {
  CLI::App app{"Plan success by cell-graph distance on random combo pairs of one component."};
  std::string object_path, graph_path;
  std::size_t pairs = 5000;
  std::uint64_t seed = 1;
  app.add_option("object", object_path, "the object")->required();
  app.add_option("graph", graph_path, "its switching graph (regrasp-switching-graph/1)")->required();
  app.add_option("--pairs", pairs, "pairs of distinct cells in one component (all when there are at most this many)");
  app.add_option("--seed", seed, "random seed");
  CLI11_PARSE(app, argc, argv);
  try {
    const Polyhedron polyhedron = read_polyhedron(object_path);
    const SwitchingGraph graph = read_switching_graph_file(graph_path);
    Stopwatch t0;
    PlanRoadmap roadmap(polyhedron, graph);
    const double build = t0.seconds();
    const AdjacencyGraph cells = adjacency_graph(graph);
    const std::size_t n = boost::num_vertices(cells);
    std::printf("%zu cells, %zu links, %zu roadmap nodes, %zu portals, roadmap built in %.3f s\n", n,
                boost::num_edges(cells), roadmap.node_count(), roadmap.portal_count(), build);
    std::mt19937_64 rng(seed);
    std::map<std::size_t, std::pair<std::size_t, std::size_t>> table;  // distance -> (planned, tried)
    std::size_t bad = 0;
    double query = 0;
    // Every unordered pair (start the lower cell) when there are at most `pairs` of them, else `pairs` random
    // ordered ones.
    const bool all = n * (n - 1) / 2 <= pairs;
    for (std::size_t k = 0, next = 0; all ? next < n * n : k < pairs && n > 1;) {
      std::size_t a, b;
      if (all) {
        a = next / n, b = next % n;
        ++next;
      } else {
        a = rng() % n, b = rng() % n;
      }
      if (all ? a >= b : a == b) continue;
      std::vector<std::size_t> distance(n, SIZE_MAX);
      distance[a] = 0;
      boost::breadth_first_search(cells, a,
                                  boost::visitor(boost::make_bfs_visitor(boost::record_distances(distance.data(), boost::on_tree_edge()))));
      if (distance[b] == SIZE_MAX) continue;
      ++k;
      GraspSpec start, goal;
      start.combo = cells[a].combo;
      goal.combo = cells[b].combo;
      auto& row = table[distance[b]];
      ++row.second;
      try {
        Stopwatch q0;
        const Plan plan = roadmap.plan(start, goal);
        query += q0.seconds();
        if (verify_plan(polyhedron, plan, VerifyOptions{8, false}).ok()) ++row.first;
        else ++bad;
      } catch (const PlanFailure&) {
      }
    }
    std::printf("| graph distance | planned / pairs |\n| --- | --- |\n");
    for (const auto& [d, row] : table) std::printf("| %zu | %zu / %zu |\n", d, row.first, row.second);
    std::printf("plans failing verify-plan: %zu; query time of the plans found: %.3f s total\n", bad, query);
    return bad == 0 ? 0 : 1;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
