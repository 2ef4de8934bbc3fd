// Plan query time with the switching graph already built (target, papers/plans.md §7: < 0.1 s on the 42-face object,
// the paper's figure). Per graph: the roadmap build (PlanRoadmap, what `regrasp plan` does after reading the
// graph), a query on a fresh roadmap (cold: build excluded, alignment costs computed as the search needs
// them) and a query on the roadmap that has planned every query once (warm: costs cached), for each objective: fewest
// moves, fewest switchings, and fewest moves aligning by switchings within regions. Graphs: sampling (20,000
// samples, mu 1/5) and exact (build_exact) of paper-d-42 (mu 1/5) and random-42 (mu 1/10); up to 50 queries
// of combo pairs in one component that the roadmap can plan.
#include "core/combos.h"
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "graph/exact_builder.h"
#include "graph/plan/plan_search.h"
#include "graph/sampling_builder.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <string>

using namespace regrasp;

namespace {

struct GraphCase {
  const char* object;
  Rational mu;
  bool exact;
  std::string label() const { return std::string(object) + (exact ? " exact" : " sampling") + " mu " + to_string(mu); }
};

const GraphCase kCases[] = {{"paper-d-42.off", Rational(1, 5), false},
                           {"random-42.off", Rational(1, 5), false},
                           {"paper-d-42.off", Rational(1, 5), true},
                           {"random-42.off", Rational(1, 10), true}};

const PlanOptions kObjectives[] = {PlanOptions{}, PlanOptions{true, AlignBy::slide},
                                  PlanOptions{false, AlignBy::switch_in_region}};
const char* const kObjectiveNames[] = {"fewest moves", "fewest switchings", "align by switch"};

struct Object {
  Polyhedron polyhedron;
  SwitchingGraph graph;
  std::vector<std::pair<GraspSpec, GraspSpec>> queries;
  std::unique_ptr<PlanRoadmap> warm;  // the roadmap that chose the queries: every query planned on it once
};

const Object& object(std::size_t k) {
  static std::map<std::size_t, Object> cache;
  auto [it, fresh] = cache.try_emplace(k);
  Object& o = it->second;
  if (!fresh) return o;
  const GraphCase& c = kCases[k];
  o.polyhedron = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + c.object);
  std::vector<Combo> combos = enumerate_combos(face_normals(o.polyhedron), c.mu);
  o.graph = c.exact ? build_exact(o.polyhedron, c.mu, std::move(combos), ExactOptions{})
                    : build_by_sampling(o.polyhedron, c.mu, std::move(combos),
                                        SamplingOptions{20000, 1, paper_sampling_region(o.polyhedron), nullptr});
  o.graph.object = {c.object, o.polyhedron.faces.size(), geometry_hash(o.polyhedron)};
  // Every 7th pair of distinct cells in one component that the roadmap can plan (at most 50 queries).
  o.warm = std::make_unique<PlanRoadmap>(o.polyhedron, o.graph);
  const auto& cells = o.warm->cells();
  std::size_t index = 0;
  for (std::size_t a = 0; a < cells.size() && o.queries.size() < 50; ++a)
    for (std::size_t b = 0; b < cells.size() && o.queries.size() < 50; ++b) {
      if (a == b || o.warm->component(cells[a]) != o.warm->component(cells[b]) || index++ % 7 != 0) continue;
      GraspSpec start, goal;
      start.combo = cells[a];
      goal.combo = cells[b];
      try {
        for (const PlanOptions& options : kObjectives) o.warm->plan(start, goal, options);
        o.queries.emplace_back(start, goal);
      } catch (const PlanFailure&) {
      }
    }
  return o;
}

void label(benchmark::State& state, const Object& o, bool with_objective) {
  std::string text = kCases[state.range(0)].label();
  if (with_objective) text += ", " + std::string(kObjectiveNames[state.range(1)]);
  state.SetLabel(text);
  std::size_t links = 0;
  for (const auto& entry : o.graph.links) links += entry.second.status == CellStatus::interior;
  state.counters["cells"] = static_cast<double>(o.warm->cells().size());  // interior ones, as the roadmap uses
  state.counters["links"] = static_cast<double>(links);
}

void roadmap_build(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  std::size_t nodes = 0;
  for (auto _ : state) nodes = PlanRoadmap(o.polyhedron, o.graph).node_count();
  state.counters["nodes"] = static_cast<double>(nodes);
  label(state, o, false);
}

void query_cold(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  if (o.queries.empty()) return state.SkipWithError("no reachable pair");
  const PlanOptions& options = kObjectives[state.range(1)];
  std::size_t q = 0, moves = 0;
  std::optional<PlanRoadmap> roadmap;
  for (auto _ : state) {
    state.PauseTiming();
    roadmap.emplace(o.polyhedron, o.graph);  // the build and the last roadmap's destruction are not timed
    state.ResumeTiming();
    const auto& [start, goal] = o.queries[q++ % o.queries.size()];
    moves += roadmap->plan(start, goal, options).moves.size();
  }
  state.counters["queries"] = static_cast<double>(o.queries.size());
  state.counters["moves/plan"] = static_cast<double>(moves) / static_cast<double>(state.iterations());
  label(state, o, true);
}

void query_warm(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  if (o.queries.empty()) return state.SkipWithError("no reachable pair");
  const PlanOptions& options = kObjectives[state.range(1)];
  std::size_t q = 0;
  for (auto _ : state) {
    const auto& [start, goal] = o.queries[q++ % o.queries.size()];
    benchmark::DoNotOptimize(o.warm->plan(start, goal, options));
  }
  label(state, o, true);
}

void every_case(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < 4; ++k) b->Arg(k);
}
void every_case_and_objective(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < 4; ++k)
    for (int objective = 0; objective < 3; ++objective) b->Args({k, objective});
}

}  // namespace

BENCHMARK(roadmap_build)->Apply(every_case)->Unit(benchmark::kMillisecond);
BENCHMARK(query_cold)->Apply(every_case_and_objective)->Unit(benchmark::kMillisecond);
BENCHMARK(query_warm)->Apply(every_case_and_objective)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
