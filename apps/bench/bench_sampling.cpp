// Speed of the sampling builder on the bundled 42-face objects: wall time of a 20,000-sample graph with
// all threads (target < 50 ms), and point-in-union-volume tests per second on one core (target 2e7).
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "core/union_volume.h"
#include "graph/sampling_builder.h"

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <map>
#include <string>

using namespace regrasp;

namespace {

const char* const kObjects[] = {"paper-d-42.off", "random-42.off"};

struct Object {
  Polyhedron polyhedron;
  std::vector<Combo> combos;
  Box region;
};

const Object& object(std::size_t k) {
  static std::map<std::size_t, Object> cache;
  auto it = cache.find(k);
  if (it != cache.end()) return it->second;
  Object o;
  o.polyhedron = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + kObjects[k]);
  const std::vector<Vec3q> normals = face_normals(o.polyhedron);
  o.combos = enumerate_combos(normals, Rational(1, 5));
  o.region = paper_sampling_region(o.polyhedron);
  return cache.emplace(k, std::move(o)).first->second;
}

// The whole builder (union volumes, sampling, exact decisions, matching) on 20,000 samples.
void run_builder(benchmark::State& state, const Object& o) {
  state.SetLabel(kObjects[state.range(0)]);
  std::size_t cells = 0, links = 0;
  for (auto _ : state) {
    SwitchingGraph g = build_by_sampling(o.polyhedron, Rational(1, 5), o.combos,
                                         SamplingOptions{20000, 1, o.region, nullptr});
    cells = g.cells.size();
    links = g.links.size();
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["links"] = static_cast<double>(links);
  state.counters["combos"] = static_cast<double>(o.combos.size());
}

// All threads: the wall time is the figure (target < 50 ms on the 42-face objects).
void BM_SamplingGraph(benchmark::State& state) { run_builder(state, object(static_cast<std::size_t>(state.range(0)))); }
BENCHMARK(BM_SamplingGraph)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// One thread: its CPU time is the builder's cost per core, meaningful even on a loaded machine.
void BM_SamplingGraphOneThread(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  tbb::task_arena(1).execute([&] { run_builder(state, o); });
}
BENCHMARK(BM_SamplingGraphOneThread)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The hot path alone on one core: UnionVolume::contains for 20,000 sample points against every face.
void BM_MembershipTests(benchmark::State& state) {
  const Object& o = object(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(kObjects[state.range(0)]);
  std::vector<UnionVolume> volumes;
  for (std::size_t f = 0; f < o.polyhedron.faces.size(); ++f) volumes.emplace_back(o.polyhedron, f, Rational(1, 5));
  Vec3d lo = convert<double>(o.region.lo, [](const Rational& q) { return q.get_d(); });
  Vec3d hi = convert<double>(o.region.hi, [](const Rational& q) { return q.get_d(); });
  std::vector<Vec3d> points;
  for (std::uint64_t i = 0; i < 20000; ++i) points.push_back(sample_point(1, lo, hi, i));
  std::size_t inside = 0;
  for (auto _ : state) {
    for (const Vec3d& p : points)
      for (const UnionVolume& u : volumes) inside += u.contains(p);
    benchmark::DoNotOptimize(inside);
  }
  double tests = static_cast<double>(points.size() * volumes.size());
  state.counters["tests_per_s"] = benchmark::Counter(tests, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MembershipTests)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
