// Combo enumeration time, the paper's range search against brute force, on random convex hulls of
// about 14, 42, 150 and 400 faces (core/random_polyhedron.h), mu = 1/5.
// Run: build/bench_combos [--benchmark_filter=...]; the table is in papers/enumeration.md.
#include "core/combos.h"
#include "core/random_polyhedron.h"

#include <benchmark/benchmark.h>

#include <map>

namespace {

// Hull points for about 2n - 4 faces.
const std::vector<regrasp::Vec3q>& hull_normals(int faces) {
  static std::map<int, std::vector<regrasp::Vec3q>> cache;
  auto& normals = cache[faces];
  if (normals.empty()) normals = regrasp::face_normals(regrasp::random_convex_polyhedron(17, (faces + 4) / 2));
  return normals;
}

void enumerate(benchmark::State& state, regrasp::ComboMethod method) {
  const auto& normals = hull_normals(static_cast<int>(state.range(0)));
  std::size_t combos = 0;
  for (auto _ : state) {
    combos = regrasp::enumerate_combos(normals, regrasp::Rational(1, 5), method).size();
    benchmark::DoNotOptimize(combos);
  }
  state.counters["faces"] = static_cast<double>(normals.size());
  state.counters["combos"] = static_cast<double>(combos);
}

void BM_RangeTree(benchmark::State& state) { enumerate(state, regrasp::ComboMethod::range_tree); }
void BM_BruteForce(benchmark::State& state) { enumerate(state, regrasp::ComboMethod::brute_force); }

BENCHMARK(BM_RangeTree)->Arg(14)->Arg(42)->Arg(150)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_BruteForce)->Arg(14)->Arg(42)->Arg(150)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForce)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_RangeTree)->Arg(14)->Arg(42)->Arg(150)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
