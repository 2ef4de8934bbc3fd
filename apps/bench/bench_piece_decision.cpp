// PieceDecider on the pieces of real combos (all 16 per combo) and of candidate links (all 32 per pair of
// combos sharing three faces), per bundled object at mu = 1/10: CPU time per piece and the share settled
// as interior / empty / touching on the fast path and by the algebraic path (counters).
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "quadric/piece_decision.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

const char* objects[] = {"cube.off",         "truncated-octahedron.off", "paper-a-14.off", "random-20.off",
                         "paper-c-40.off",   "paper-d-42.off",           "random-42.off",  "random-80.off"};
constexpr std::size_t kMaxCombos = 256;  // spread over the object's combos
constexpr std::size_t kMaxLinks = 64;

struct Workload {
  Polyhedron polyhedron;
  std::vector<std::vector<PieceFace>> cell_pieces, link_pieces;
};

std::vector<PieceFace> pattern_piece(const std::vector<std::size_t>& faces, unsigned pattern) {
  std::vector<PieceFace> piece;
  for (std::size_t k = 0; k < faces.size(); ++k) piece.push_back({faces[k], (pattern >> k) & 1 ? Side::below : Side::above});
  return piece;
}

const Workload& workload(int i, const Rational& mu) {
  static std::map<int, Workload> cache;
  auto it = cache.find(i);
  if (it != cache.end()) return it->second;
  Workload w;
  w.polyhedron = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + objects[i]);
  const std::vector<Combo> combos = enumerate_combos(face_normals(w.polyhedron), mu);
  const std::size_t step = std::max<std::size_t>(1, combos.size() / kMaxCombos);
  for (std::size_t c = 0; c < combos.size(); c += step)
    for (unsigned s = 0; s < 16; ++s) w.cell_pieces.push_back(pattern_piece({combos[c].begin(), combos[c].end()}, s));
  // Candidate links: consecutive combos (lexicographic) sharing their first three faces.
  std::size_t links = 0;
  for (std::size_t c = 0; c + 1 < combos.size() && links < kMaxLinks; c += 7) {
    const Combo &a = combos[c], &b = combos[c + 1];
    if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) continue;
    ++links;
    for (unsigned s = 0; s < 32; ++s) w.link_pieces.push_back(pattern_piece({a[0], a[1], a[2], a[3], b[3]}, s));
  }
  return cache.emplace(i, std::move(w)).first->second;
}

void run(benchmark::State& state, bool links) {
  const Rational mu(1, 10);
  const Workload& w = workload(static_cast<int>(state.range(0)), mu);
  const std::vector<std::vector<PieceFace>>& pieces = links ? w.link_pieces : w.cell_pieces;
  if (pieces.empty()) {
    state.SkipWithError("no pieces");
    return;
  }
  const PieceDecider decider(w.polyhedron, mu, DecisionMode::fast_then_algebraic);
  std::map<std::string, double> share;
  auto decide = [&](const std::vector<PieceFace>& piece, bool count) {
    try {
      const PieceDecision d = decider.decide(piece);
      if (!count) return;
      if (d.path == DecisionPath::algebraic) share["algebraic"] += 1;
      else if (d.status == PieceStatus::interior) share["interior"] += 1;
      else if (d.status == PieceStatus::empty) share["empty"] += 1;
      else share["touching_fast"] += 1;
    } catch (const std::exception&) {
      if (count) share["failed"] += 1;
    }
  };
  for (const auto& piece : pieces) decide(piece, true);  // also builds the lazy facet levels
  for (auto _ : state)
    for (const auto& piece : pieces) decide(piece, false);
  for (const auto& [k, v] : share) state.counters[k] = v / static_cast<double>(pieces.size());
  state.counters["pieces"] = static_cast<double>(pieces.size());
  state.counters["us_per_piece"] = benchmark::Counter(static_cast<double>(pieces.size()) * 1e-6,
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
  state.SetLabel(std::string(objects[state.range(0)]) + (links ? " links" : " cells"));
}

void BM_CellPieces(benchmark::State& state) { run(state, false); }
void BM_LinkPieces(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_CellPieces)->DenseRange(0, std::size(objects) - 1)->Unit(benchmark::kMillisecond)->MinTime(0.2);
BENCHMARK(BM_LinkPieces)->DenseRange(0, std::size(objects) - 1)->Unit(benchmark::kMillisecond)->MinTime(0.2);

}  // namespace

BENCHMARK_MAIN();
