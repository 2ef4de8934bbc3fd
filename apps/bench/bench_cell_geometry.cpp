// FocusCellGeometry::geometry (papers/exact-method.md §6.5) on the first non-empty cells of
// bundled objects at mu = 1/5: CPU time per cell, with the mean vertex count and the share of box axes
// that are exact (tight) as counters. Piece statuses come from PieceDecider, outside the timing.
#include "core/combos.h"
#include "core/piece.h"
#include "core/read_polyhedron.h"
#include "quadric/decision/cell_geometry.h"
#include "quadric/decision/piece_decision.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace regrasp;

const char* kObjects[] = {"tetrahedron.off", "octahedron.off", "truncated-tetrahedron.off", "paper-a-14.off",
                         "truncated-octahedron.off", "random-20.off"};
constexpr std::size_t kCells = 3;

void BM_CellGeometry(benchmark::State& state) {
  const Rational mu(1, 5);
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + kObjects[state.range(0)]);
  const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
  std::vector<std::pair<Combo, std::array<PieceStatus, 16>>> cells;
  for (const Combo& c : enumerate_combos(face_normals(p), mu)) {
    std::array<PieceStatus, 16> status{};
    bool any = false;
    for (unsigned s = 0; s < 16; ++s) {
      status[s] = decider.decide(piece_of(c, s)).status;
      any = any || status[s] != PieceStatus::empty;
    }
    if (any) cells.emplace_back(c, status);
    if (cells.size() == kCells) break;
  }
  if (cells.empty()) {
    state.SkipWithError("no non-empty cell");
    return;
  }
  const FocusCellGeometry cell_geometry(p, mu);
  double vertices = 0, tight = 0;
  for (auto _ : state)
    for (const auto& [combo, status] : cells) {
      const CellGeometry g = cell_geometry.geometry(combo, status);
      vertices += static_cast<double>(g.vertices.size());
      for (bool t : g.box_tight) tight += t;
    }
  const double n = static_cast<double>(cells.size() * state.iterations());
  state.counters["vertices"] = vertices / n;
  state.counters["tight_axes"] = tight / (3 * n);
  state.counters["s_per_cell"] = benchmark::Counter(static_cast<double>(cells.size()),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
  state.SetLabel(kObjects[state.range(0)]);
}
BENCHMARK(BM_CellGeometry)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
