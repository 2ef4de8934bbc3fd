// Faceted method costs on the 42-face objects (mu = 1/10): one piece LP (4 faces) at m = 8..64, a cell (its
// 16 pieces, early exit) and a link (32 pieces); and the share of TRUE pieces PieceDecider's fast path
// settles, per status (counters <status>_fast, and algebraic for the rest).
#include "core/piece.h"
#include "core/read_polyhedron.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/piece_lp.h"

#include <benchmark/benchmark.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

const char* kObjects[] = {"paper-d-42.off", "random-42.off"};

const Polyhedron& object(int i) {
  static const std::vector<Polyhedron> all = [] {
    std::vector<Polyhedron> v;
    for (const char* name : kObjects) v.push_back(read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name));
    return v;
  }();
  return all[i];
}

// A deterministic spread of four-face sets: faces (k, k+7, k+17, k+29) mod n.
std::vector<std::array<std::size_t, 5>> face_sets(const Polyhedron& p, std::size_t count) {
  std::vector<std::array<std::size_t, 5>> out;
  const std::size_t n = p.faces.size();
  for (std::size_t k = 0; k < count; ++k) out.push_back({k % n, (k + 7) % n, (k + 17) % n, (k + 29) % n, (k + 37) % n});
  return out;
}

void BM_PieceLp(benchmark::State& state) {
  const Polyhedron& p = object(static_cast<int>(state.range(0)));
  const FacetedUnionVolumes v(p, Rational(1, 10), static_cast<std::size_t>(state.range(1)), PyramidKind::outer);
  const auto sets = face_sets(p, 64);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = sets[k % sets.size()];
    const unsigned pattern = static_cast<unsigned>(k++ % 16);
    std::vector<const FacetedVolume*> piece;
    for (std::size_t j = 0; j < 4; ++j) piece.push_back(&v.volume(s[j], side_of(pattern, j)));
    benchmark::DoNotOptimize(solve_piece(piece));
  }
  state.SetLabel(kObjects[state.range(0)]);
}
BENCHMARK(BM_PieceLp)->ArgsProduct({{0, 1}, {8, 16, 32, 64}})->Unit(benchmark::kMillisecond);

// All pieces of a cell (16) or a link (32), without early exit: the worst case per cell and per link.
void BM_AllPieces(benchmark::State& state) {
  const Polyhedron& p = object(static_cast<int>(state.range(0)));
  const std::size_t faces = static_cast<std::size_t>(state.range(1));
  const FacetedUnionVolumes v(p, Rational(1, 10), 16, PyramidKind::outer);
  const auto sets = face_sets(p, 16);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = sets[k++ % sets.size()];
    for (unsigned pattern = 0; pattern < (1u << faces); ++pattern) {
      std::vector<const FacetedVolume*> piece;
      for (std::size_t j = 0; j < faces; ++j)
        piece.push_back(&v.volume(s[j], side_of(pattern, j)));
      benchmark::DoNotOptimize(solve_piece(piece));
    }
  }
  state.SetLabel(std::string(kObjects[state.range(0)]) + (faces == 4 ? " cell" : " link"));
}
BENCHMARK(BM_AllPieces)->ArgsProduct({{0, 1}, {4, 5}})->Unit(benchmark::kMillisecond)->Iterations(4);

// PieceDecider on 4-face TRUE pieces: the share of each status settled by the fast path, and the share
// it leaves to the algebraic path.
void BM_DecidePieces(benchmark::State& state) {
  const Polyhedron& p = object(static_cast<int>(state.range(0)));
  const Rational mu(1, 10);
  const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
  const auto sets = face_sets(p, 8);
  std::map<std::string, std::size_t> fast;
  std::size_t algebraic = 0, pieces = 0;
  for (auto _ : state)
    for (const auto& s : sets)
      for (unsigned pattern = 0; pattern < 16; ++pattern) {
        std::vector<PieceFace> piece;
        for (std::size_t j = 0; j < 4; ++j) piece.push_back({s[j], side_of(pattern, j)});
        const PieceDecision d = decider.decide(piece);
        ++pieces;
        if (d.path == PiecePath::fast) ++fast[to_string(d.status)];
        else ++algebraic;
      }
  for (const auto& [status, c] : fast) state.counters[status + "_fast"] = double(c) / pieces;
  state.counters["algebraic"] = double(algebraic) / pieces;
  state.SetLabel(kObjects[state.range(0)]);
}
BENCHMARK(BM_DecidePieces)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
