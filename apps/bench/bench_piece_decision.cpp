// PieceDecider on the pieces of real combos (all 16 per combo) and of candidate links (all 32 per pair of
// combos sharing three faces), per bundled object at mu = 1/10: CPU time per piece and the share settled
// as interior / empty / touching on the fast path and by the algebraic path (counters). BM_GraphCold: a new
// decider deciding every piece of every combo and, as a builder would, every link piece whose two
// four-face sub-pieces are non-empty (the whole graph's piece work from a cold start).
#include "core/combos.h"
#include "core/piece.h"
#include "core/read_polyhedron.h"
#include "quadric/decision/piece_decision.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

const char* kObjects[] = {"cube.off",         "truncated-octahedron.off", "paper-a-14.off", "random-20.off",
                         "paper-c-40.off",   "paper-d-42.off",           "random-42.off",  "random-80.off"};
constexpr std::size_t kMaxCombos = 256;  // spread over the object's combos
constexpr std::size_t kMaxLinks = 64;

struct Workload {
  Polyhedron polyhedron;
  std::vector<std::vector<PieceFace>> cell_pieces, link_pieces, meeting_pieces;
};

std::vector<PieceFace> pattern_piece(const std::vector<std::size_t>& faces, unsigned pattern) {
  std::vector<PieceFace> piece;
  for (std::size_t k = 0; k < faces.size(); ++k) piece.push_back({faces[k], side_of(pattern, k)});
  return piece;
}

const Workload& workload(int i, const Rational& mu) {
  static std::map<int, Workload> cache;
  auto it = cache.find(i);
  if (it != cache.end()) return it->second;
  Workload w;
  w.polyhedron = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + kObjects[i]);
  const std::vector<Combo> combos = enumerate_combos(face_normals(w.polyhedron), mu);
  const std::size_t step = std::max<std::size_t>(1, combos.size() / kMaxCombos);
  for (std::size_t c = 0; c < combos.size(); c += step)
    for (unsigned s = 0; s < 16; ++s) {
      w.cell_pieces.push_back(pattern_piece({combos[c].begin(), combos[c].end()}, s));
      // Where two pieces of the cell differing in face k's side meet: face k on both sides.
      for (std::size_t k = 0; k < 4; ++k)
        if (side_of(s, k) == Side::above) {
          std::vector<PieceFace> meet = w.cell_pieces.back();
          meet.push_back({combos[c][k], Side::below});
          w.meeting_pieces.push_back(std::move(meet));
        }
    }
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

enum class Kind { cells, links, meetings };

void run(benchmark::State& state, Kind kind) {
  const Rational mu(1, 10);
  const Workload& w = workload(static_cast<int>(state.range(0)), mu);
  const std::vector<std::vector<PieceFace>>& pieces =
      kind == Kind::cells ? w.cell_pieces : kind == Kind::links ? w.link_pieces : w.meeting_pieces;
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
      if (d.path == PiecePath::algebraic) share["algebraic"] += 1;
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
  state.counters["time_per_piece"] = benchmark::Counter(
      static_cast<double>(pieces.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(kObjects[state.range(0)]) +
                 (kind == Kind::cells ? " cells" : kind == Kind::links ? " links" : " meetings"));
}

void BM_GraphCold(benchmark::State& state) {
  const Rational mu(1, 10);
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + kObjects[state.range(0)]);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  // Candidate links: pairs of combos sharing three faces, grouped by the shared triple.
  std::map<std::array<std::size_t, 3>, std::vector<std::size_t>> by_triple;
  for (std::size_t c = 0; c < combos.size(); ++c)
    for (std::size_t skip = 0; skip < 4; ++skip) {
      std::array<std::size_t, 3> t;
      for (std::size_t k = 0, j = 0; k < 4; ++k)
        if (k != skip) t[j++] = combos[c][k];
      by_triple[t].push_back(c);
    }
  std::size_t pieces = 0, links = 0, failed = 0;
  for (auto _ : state) {
    pieces = links = failed = 0;
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    auto status = [&](const std::vector<PieceFace>& piece) {
      ++pieces;
      try {
        return decider.decide(piece).status;
      } catch (const std::exception&) {
        ++failed;
        return PieceStatus::touching;
      }
    };
    std::vector<std::array<PieceStatus, 16>> cell(combos.size());
    for (std::size_t c = 0; c < combos.size(); ++c)
      for (unsigned s = 0; s < 16; ++s) cell[c][s] = status(pattern_piece({combos[c].begin(), combos[c].end()}, s));
    for (const auto& [triple, members] : by_triple)
      for (std::size_t i = 0; i < members.size(); ++i)
        for (std::size_t j = i + 1; j < members.size(); ++j) {
          ++links;
          const Combo &a = combos[members[i]], &b = combos[members[j]];
          std::size_t ea = 0, eb = 0;  // the faces not in the triple
          for (std::size_t f : a)
            if (f != triple[0] && f != triple[1] && f != triple[2]) ea = f;
          for (std::size_t f : b)
            if (f != triple[0] && f != triple[1] && f != triple[2]) eb = f;
          const std::vector<std::size_t> faces{triple[0], triple[1], triple[2], ea, eb};
          for (unsigned s = 0; s < 32; ++s) {
            const std::vector<PieceFace> piece = pattern_piece(faces, s);
            auto pattern_in = [&](const Combo& c) {  // the sub-piece's sign pattern in combo order
              unsigned q = 0;
              for (std::size_t k = 0; k < 4; ++k)
                for (const PieceFace& f : piece)
                  if (f.face == c[k] && f.side == Side::below) q |= 1u << k;
              return q;
            };
            if (cell[members[i]][pattern_in(a)] == PieceStatus::empty || cell[members[j]][pattern_in(b)] == PieceStatus::empty)
              continue;
            status(piece);
          }
        }
  }
  state.counters["combos"] = static_cast<double>(combos.size());
  state.counters["candidate_links"] = static_cast<double>(links);
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["failed"] = static_cast<double>(failed);
  state.SetLabel(kObjects[state.range(0)]);
}
BENCHMARK(BM_GraphCold)->DenseRange(4, 6)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_CellPieces(benchmark::State& state) { run(state, Kind::cells); }
void BM_LinkPieces(benchmark::State& state) { run(state, Kind::links); }
// Two pieces of a cell differing in one face's side meet iff this piece (that face on both sides) is not
// empty (SPEC §4): the builder's component count.
void BM_MeetingPieces(benchmark::State& state) { run(state, Kind::meetings); }
BENCHMARK(BM_CellPieces)->DenseRange(0, std::size(kObjects) - 1)->Unit(benchmark::kMillisecond)->MinTime(0.2);
BENCHMARK(BM_LinkPieces)->DenseRange(0, std::size(kObjects) - 1)->Unit(benchmark::kMillisecond)->MinTime(0.2);
BENCHMARK(BM_MeetingPieces)->DenseRange(0, std::size(kObjects) - 1)->Unit(benchmark::kMillisecond)->MinTime(0.2);

}  // namespace

BENCHMARK_MAIN();
