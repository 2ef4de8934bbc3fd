// AlgebraicPieceDecider (the complete algebraic path, papers/exact-method.md §6) on the 16 pieces of the
// first combos of small bundled objects at mu = 1/5: CPU time per piece, with the share of interior /
// touching / empty pieces as counters. (Cell geometry: bench_cell_geometry.)
#include "core/combos.h"
#include "core/piece.h"
#include "core/read_polyhedron.h"
#include "quadric/decision/algebraic_decision.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace regrasp;

const char* kObjects[] = {"paper-a-14.off", "truncated-octahedron.off", "random-20.off"};
constexpr std::size_t kCombos = 2;

Polyhedron object(int i) { return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + kObjects[i]); }

void BM_AlgebraicPiece(benchmark::State& state) {
  const Rational mu(1, 5);
  const Polyhedron p = object(static_cast<int>(state.range(0)));
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  std::vector<std::vector<PieceFace>> pieces;
  for (std::size_t c = 0; c < combos.size() && c < kCombos; ++c)
    for (int s = 0; s < 16; ++s) {
      pieces.push_back(piece_of(combos[c], static_cast<PiecePattern>(s)));
    }
  if (pieces.empty()) {
    state.SkipWithError("no combos");
    return;
  }
  const AlgebraicPieceDecider decider(p, mu);
  double counts[3] = {0, 0, 0};
  for (auto _ : state)
    for (const auto& piece : pieces) counts[static_cast<int>(decider.decide(piece).status)] += 1;
  const double total = counts[0] + counts[1] + counts[2];
  state.counters["interior"] = counts[0] / total;
  state.counters["touching"] = counts[1] / total;
  state.counters["empty"] = counts[2] / total;
  state.counters["s_per_piece"] = benchmark::Counter(static_cast<double>(pieces.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
  state.SetLabel(kObjects[state.range(0)]);
}
BENCHMARK(BM_AlgebraicPiece)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
