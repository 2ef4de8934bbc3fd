// The exact graph (build_exact) per bundled object on one thread: time per stage (cells with components,
// links) and the share of decisions settled by each path, as counters. The targets of papers/exact-graph.md
// §6: random-42 at mu = 1/10 in < 0.5 s, random-80 (about 900,000 candidate links) in < 30 s.
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "graph/exact_builder.h"

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <string>
#include <vector>

namespace {

using namespace regrasp;

struct Case {
  const char* object;
  Rational mu;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"tetrahedron.off", Rational(1, 5)},       {"octahedron.off", Rational(1, 5)},
      {"cuboctahedron.off", Rational(1, 5)},     {"truncated-tetrahedron.off", Rational(1, 5)},
      {"truncated-octahedron.off", Rational(1, 5)}, {"rhombic-dodecahedron.off", Rational(1, 5)},
      {"paper-a-14.off", Rational(1, 5)},        {"random-20.off", Rational(1, 5)},
      {"paper-b-24.off", Rational(1, 5)},        {"paper-c-40.off", Rational(1, 5)},
      {"paper-d-42.off", Rational(1, 10)},       {"random-42.off", Rational(1, 10)},
      {"random-80.off", Rational(1, 10)},
  };
  return all;
}

void BM_ExactGraph(benchmark::State& state) {
  const Case& c = cases()[static_cast<std::size_t>(state.range(0))];
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + c.object);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), c.mu);
  const DecisionMode mode = state.range(1) ? DecisionMode::algebraic_only : DecisionMode::fast_then_algebraic;
  SwitchingGraph g;
  tbb::task_arena one_thread(1);
  double cells = 0, links = 0;
  for (auto _ : state) {
    one_thread.execute([&] { g = build_exact(p, c.mu, combos, {mode, false, false, false, nullptr}); });
    cells += g.timing.at("cells");
    links += g.timing.at("links");
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cells_s"] = cells / n;
  state.counters["links_s"] = links / n;
  for (const char* key : {"combos", "cells_interior", "cells_touching", "cells_disconnected", "link_candidates",
                          "links_interior", "links_touching", "links_by_reuse", "cell_pieces", "face_pieces",
                          "link_pieces", "pieces_pruned", "pieces_fast", "pieces_algebraic"})
    state.counters[key] = static_cast<double>(g.stats.at(key));
  const double decided = static_cast<double>(g.stats.at("pieces_fast") + g.stats.at("pieces_algebraic"));
  state.counters["share_fast"] = decided > 0 ? static_cast<double>(g.stats.at("pieces_fast")) / decided : 0;
  const double candidates = static_cast<double>(g.stats.at("link_candidates"));
  state.counters["share_reuse"] = candidates > 0 ? static_cast<double>(g.stats.at("links_by_reuse")) / candidates : 0;
  state.SetLabel(std::string(c.object) + " mu=" + to_string(c.mu) + (state.range(1) ? " algebraic_only" : " fast"));
}
// Arguments: case index, mode (0 fast, 1 algebraic only). Filter by name to run one object.
BENCHMARK(BM_ExactGraph)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 12, 1), {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
