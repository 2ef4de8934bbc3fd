// Plan query time (issue 6 target: < 0.1 s, the paper's figure) with the switching graph already built:
// the roadmap built and the plan found (cold: what one `regrasp plan` does after reading the graph), and
// the plan alone on a roadmap kept from earlier queries (warm: alignment costs cached). Graphs: sampling
// (20,000 samples) on paper-d-42 and random-42, combo start and goal pairs in one component.
#include "core/combos.h"
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "graph/plan_search.h"
#include "graph/sampling_builder.h"

#include <benchmark/benchmark.h>

#include <map>
#include <string>

using namespace regrasp;

namespace {

const char* const objects[] = {"paper-d-42.off", "random-42.off"};

struct Object {
  Polyhedron polyhedron;
  SwitchingGraph graph;
  std::vector<std::pair<GraspSpec, GraspSpec>> queries;
};

const Object& object(std::size_t k) {
  static std::map<std::size_t, Object> cache;
  auto it = cache.find(k);
  if (it != cache.end()) return it->second;
  Object o;
  o.polyhedron = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + objects[k]);
  const Rational mu(1, 5);
  o.graph = build_by_sampling(o.polyhedron, mu, enumerate_combos(face_normals(o.polyhedron), mu),
                              SamplingOptions{20000, 1, paper_sampling_region(o.polyhedron), nullptr});
  o.graph.object = {objects[k], o.polyhedron.faces.size(), geometry_hash(o.polyhedron)};
  // Every 7th pair of distinct cells in one component that the roadmap can plan (at most 50 queries).
  PlanRoadmap roadmap(o.polyhedron, o.graph);
  const auto& cells = roadmap.cells();
  std::size_t index = 0;
  for (std::size_t a = 0; a < cells.size() && o.queries.size() < 50; ++a)
    for (std::size_t b = 0; b < cells.size() && o.queries.size() < 50; ++b) {
      if (a == b || roadmap.component(cells[a]) != roadmap.component(cells[b]) || index++ % 7 != 0) continue;
      GraspSpec start, goal;
      start.combo = cells[a];
      goal.combo = cells[b];
      try {
        roadmap.plan(start, goal);
        o.queries.emplace_back(start, goal);
      } catch (const PlanFailure&) {
      }
    }
  return cache.emplace(k, std::move(o)).first->second;
}

void plan_cold(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  if (o.queries.empty()) return state.SkipWithError("no reachable pair");
  std::size_t q = 0, moves = 0;
  for (auto _ : state) {
    PlanRoadmap roadmap(o.polyhedron, o.graph);
    const auto& [start, goal] = o.queries[q++ % o.queries.size()];
    moves += roadmap.plan(start, goal).moves.size();
  }
  state.counters["queries"] = static_cast<double>(o.queries.size());
  state.counters["moves/plan"] = static_cast<double>(moves) / static_cast<double>(state.iterations());
  state.SetLabel(objects[state.range(0)]);
}

void plan_warm(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  if (o.queries.empty()) return state.SkipWithError("no reachable pair");
  PlanRoadmap roadmap(o.polyhedron, o.graph);
  std::size_t q = 0;
  for (auto _ : state) {
    const auto& [start, goal] = o.queries[q++ % o.queries.size()];
    benchmark::DoNotOptimize(roadmap.plan(start, goal));
  }
  state.SetLabel(objects[state.range(0)]);
}

}  // namespace

BENCHMARK(plan_cold)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(plan_warm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
