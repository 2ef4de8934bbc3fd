// The exact algebraic path of SPEC §5 on real boundary surfaces: the candidate points of three vertex
// cones, of two cones and a face plane, of two cones and an edge strip (a plane pair), the critical points
// of a linear function on the curve of two cones, a cone meeting a face edge, and signs at those points.
//
// Surfaces: vertex cones, strips and planes of faces of random-42 (the 42-face hull of seed 4,
// core/random_polyhedron.h, coordinates ~1000) at mu = 1/5. Each benchmark cycles through the same 16
// face triples (a, b, c), the first ones in a fixed order whose three vertex cones meet in a real point.
#include "core/random_polyhedron.h"
#include "quadric/algebraic_points.h"
#include "quadric/boundary_patches.h"

#include <benchmark/benchmark.h>

#include <array>
#include <vector>

namespace {

using namespace regrasp;

struct Surfaces {
  std::vector<PieceBoundary> pieces;     // face f, side above, for every face
  std::vector<std::array<int, 3>> triples;
};

const Surfaces& surfaces() {
  static const Surfaces s = [] {
    const Polyhedron p = random_convex_polyhedron(4, 23, 1000);
    Surfaces r;
    for (std::size_t f = 0; f < p.faces.size(); ++f) r.pieces.push_back(piece_boundary(p, f, Rational(1, 5), Side::above));
    const int n = static_cast<int>(r.pieces.size());
    for (int a = 0; a < n && r.triples.size() < 16; a += 3)
      for (int b = a + 5; b < n && r.triples.size() < 16; b += 7) {
        const int c = (a + b + 11) % n;
        if (c == a || c == b) continue;
        if (!intersect(r.pieces[a].cones[0].surface, r.pieces[b].cones[0].surface, r.pieces[c].cones[0].surface).empty())
          r.triples.push_back({a, b, c});
      }
    return r;
  }();
  return s;
}

// Face `which` (0, 1, 2) of triple i.
const PieceBoundary& piece(int i, int which) {
  const auto& s = surfaces();
  return s.pieces[s.triples[static_cast<std::size_t>(i) % s.triples.size()][which]];
}

template <class Solve>
void run(benchmark::State& state, Solve solve) {
  std::size_t points = 0, calls = 0;
  for (auto _ : state) {
    for (int i = 0; i < 16; ++i) {
      const auto found = solve(i);
      points += found.size();
      ++calls;
      benchmark::DoNotOptimize(found.data());
    }
  }
  state.counters["points/solve"] = static_cast<double>(points) / static_cast<double>(calls);
  state.counters["solves/s"] = benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kIsRate);
}

void BM_ThreeCones(benchmark::State& state) {
  run(state, [](int i) { return intersect(piece(i, 0).cones[0].surface, piece(i, 1).cones[0].surface, piece(i, 2).cones[0].surface); });
}
BENCHMARK(BM_ThreeCones)->Unit(benchmark::kMillisecond);

void BM_ConeConeFacePlane(benchmark::State& state) {
  run(state, [](int i) { return intersect(piece(i, 0).cones[0].surface, piece(i, 1).cones[0].surface, piece(i, 2).height); });
}
BENCHMARK(BM_ConeConeFacePlane)->Unit(benchmark::kMillisecond);

void BM_ConeConeStrip(benchmark::State& state) {
  run(state, [](int i) { return intersect(piece(i, 0).cones[0].surface, piece(i, 1).cones[0].surface, piece(i, 2).strips[0].surface); });
}
BENCHMARK(BM_ConeConeStrip)->Unit(benchmark::kMillisecond);

void BM_CriticalPointsOnTwoCones(benchmark::State& state) {
  const Vec3q c{3, -5, 7};
  run(state, [&](int i) { return critical_points(c, piece(i, 0).cones[0].surface, piece(i, 1).cones[0].surface); });
}
BENCHMARK(BM_CriticalPointsOnTwoCones)->Unit(benchmark::kMillisecond);

void BM_ConeMeetsFaceEdge(benchmark::State& state) {
  run(state, [](int i) {
    const PieceBoundary& e = piece(i, 1);
    return intersect(piece(i, 0).cones[0].surface, e.vertices[0], e.vertices[1] - e.vertices[0]);
  });
}
BENCHMARK(BM_ConeMeetsFaceEdge)->Unit(benchmark::kMicrosecond);

// Signs at the 16 triples' points: against a cone they are not on (non-zero, settled by the interval
// filter) and against their own surfaces (zero, settled by the exact test).
void BM_SignAtThreeConePoints(benchmark::State& state) {
  std::vector<AlgebraicPoint> points;
  std::vector<Quadric> own, other;
  for (int i = 0; i < 16; ++i)
    for (const AlgebraicPoint& x : intersect(piece(i, 0).cones[0].surface, piece(i, 1).cones[0].surface, piece(i, 2).cones[0].surface)) {
      points.push_back(x);
      own.push_back(piece(i, 0).cones[0].surface);
      other.push_back(piece(i, 0).cones[1].surface);
    }
  const bool zero = state.range(0) == 0;  // nonzero:0 is the zero case
  for (auto _ : state)
    for (std::size_t k = 0; k < points.size(); ++k) benchmark::DoNotOptimize(points[k].sign(zero ? own[k] : other[k]));
  state.counters["signs/s"] = benchmark::Counter(static_cast<double>(points.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SignAtThreeConePoints)->Arg(0)->Arg(1)->ArgNames({"nonzero"})->Unit(benchmark::kMillisecond);

void BM_ThirtyDigits(benchmark::State& state) {
  const auto points = intersect(piece(0, 0).cones[0].surface, piece(0, 1).cones[0].surface, piece(0, 2).cones[0].surface);
  for (auto _ : state)
    for (const AlgebraicPoint& x : points) benchmark::DoNotOptimize(x.decimals(30));
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_ThirtyDigits)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
