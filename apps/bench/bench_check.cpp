// `regrasp check` on exact cell geometry (graph/check/graph_check.h): CPU time to re-verify every vertex of the
// first non-empty cells of bundled objects at mu = 1/5 (each an algebraic point of degree up to 8 with
// coefficients of thousands of bits, tested against the four closed union volumes), per vertex.
//
// The cells, their witnesses (an interior piece's point) and their geometry come from PieceDecider and
// FocusCellGeometry::geometry, outside the timing. Before the interval signs of
// papers/graph-check.md §2 this took about 1 s per vertex.
#include "core/combos.h"
#include "core/geometry_hash.h"
#include "core/piece.h"
#include "core/read_polyhedron.h"
#include "graph/check/graph_check.h"
#include "quadric/decision/cell_geometry.h"
#include "quadric/decision/piece_decision.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace regrasp;

const char* kObjects[] = {"paper-a-14.off", "truncated-octahedron.off"};
constexpr std::size_t kCells = 3;

void BM_CheckCellGeometry(benchmark::State& state) {
  const Rational mu(1, 5);
  const std::string name = kObjects[state.range(0)];
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
  const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
  const FocusCellGeometry cell_geometry(p, mu);
  SwitchingGraph g;
  g.object = {name, p.faces.size(), geometry_hash(p)};
  g.mu = mu;
  g.method.name = "exact";
  std::size_t vertices = 0;
  for (const Combo& c : enumerate_combos(face_normals(p), mu)) {
    std::array<PieceStatus, 16> status{};
    Cell cell;
    cell.status = CellStatus::empty;
    for (unsigned s = 0; s < 16; ++s) {
      const PieceDecision d = decider.decide(piece_of(c, s));
      status[s] = d.status;
      if (d.status == PieceStatus::interior) {
        cell.status = CellStatus::interior;
        cell.witness = d.point;
      } else if (d.status == PieceStatus::touching && cell.status == CellStatus::empty) {
        cell.status = CellStatus::touching;
      }
    }
    if (cell.status == CellStatus::empty) continue;
    cell.geometry = cell_geometry.geometry(c, status);
    vertices += cell.geometry->vertices.size();
    g.combos.push_back(c);
    g.cells[c] = cell;
    if (g.cells.size() == kCells) break;
  }
  for (auto _ : state) {
    const GraphCheckResult r = check_switching_graph(p, g);
    if (r.failure) state.SkipWithError(r.failure->c_str());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["s_per_vertex"] = benchmark::Counter(static_cast<double>(vertices),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
  state.SetLabel(name);
}
BENCHMARK(BM_CheckCellGeometry)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
