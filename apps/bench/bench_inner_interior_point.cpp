// The inner faceted ladder (quadric/certificates/inner_interior_point.h), the algebraic path's last resort for an
// interior point: CPU time of the whole ladder up to a ring size on pieces with no interior (every ring
// is tried), so the time per ring is the difference of neighbours; and inscribed_pyramid alone.
// random-42 at mu = 1/10: a 4-face empty cell piece and a 5-face piece with a face on both sides.
#include "core/combos.h"
#include "core/piece.h"
#include "core/read_polyhedron.h"
#include "quadric/certificates/inner_interior_point.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/inscribed_pyramid.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace regrasp;

const Rational kMu(1, 10);

const Polyhedron& object() {
  static const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/random-42.off");
  return p;
}

// range 4: the first empty piece of the first combo; 5: that combo's all-above piece with its first face
// also below (touching or empty: P+ ∩ P- is the face polygon).
std::vector<PieceFace> piece(int factors) {
  const Combo c = enumerate_combos(face_normals(object()), kMu).front();
  std::vector<PieceFace> out;
  for (int k = 0; k < 4; ++k) out.push_back({c[k], Side::above});
  if (factors == 5) {
    out.push_back({c[0], Side::below});
    return out;
  }
  const PieceDecider fast(object(), kMu, DecisionMode::fast_then_algebraic);
  for (unsigned pattern = 0; pattern < 16; ++pattern) {
    for (unsigned k = 0; k < 4; ++k) out[k].side = side_of(pattern, k);
    if (fast.decide(out).status == PieceStatus::empty) break;
  }
  return out;
}

void BM_LadderWithoutInterior(benchmark::State& state) {
  const auto p = piece(static_cast<int>(state.range(0)));
  const std::size_t cap = static_cast<std::size_t>(state.range(1));
  for (auto _ : state)
    if (inner_interior_point(object(), kMu, p, cap)) state.SkipWithError("the piece has interior");
  state.SetLabel(std::to_string(p.size()) + " factors, rings 8.." + std::to_string(cap));
}
BENCHMARK(BM_LadderWithoutInterior)
    ->ArgsProduct({{4, 5}, {8, 16, 32, 64, 128, 256, 512, 1024}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_InscribedPyramid(benchmark::State& state) {
  const std::size_t ring = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(inscribed_pyramid(object(), 0, kMu, ring));
}
BENCHMARK(BM_InscribedPyramid)->RangeMultiplier(2)->Range(8, 1024)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
