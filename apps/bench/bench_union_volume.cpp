// Point-in-union-volume throughput (papers/sampling.md's target: >= 2e7 tests per second per core): the filtered
// contains(Vec3d) over every face of a 42-face object, the exact locate alone, and the filter's share.
//
// Objects: a bipyramid over a 21-gon (42 triangles), a 40-gon prism (40 quadrilaterals, two 40-gons)
// and a random convex hull with 42 triangles, all with exact rational vertices; points uniform in the
// cube of 4x the bounding box about its centre (the paper's sampling region).
#include "core/make_polyhedron.h"
#include "core/random_polyhedron.h"
#include "core/union_volume.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace {

using namespace regrasp;

// A rational point near angle theta on the unit circle (Pythagorean parametrisation of tan(theta/2)).
Vec3q ring_point(double theta, const Rational& z) {
  Rational t(static_cast<long>(std::lround(std::tan(theta / 2) * 1000)), 1000);
  t.canonicalize();
  const Rational d = 1 + t * t;
  return {Rational((1 - t * t) / d), Rational(2 * t / d), z};
}

std::vector<Vec3q> ring(int n, const Rational& z) {
  std::vector<Vec3q> r;
  for (int k = 0; k < n; ++k) r.push_back(ring_point(-std::numbers::pi + 2 * std::numbers::pi * (k + 0.5) / n, z));
  return r;
}

Polyhedron bipyramid(int n) {
  std::vector<Vec3q> v = ring(n, 0);
  v.push_back({0, 0, Rational(3, 2)});
  v.push_back({0, 0, Rational(-4, 3)});
  std::vector<std::vector<std::size_t>> facets;
  const std::size_t m = n, top = m, bottom = m + 1;
  for (std::size_t i = 0; i < m; ++i) {
    facets.push_back({i, (i + 1) % m, top});
    facets.push_back({(i + 1) % m, i, bottom});
  }
  return make_polyhedron(v, facets, "bipyramid");
}

Polyhedron prism(int n) {
  std::vector<Vec3q> v = ring(n, Rational(-1, 3));
  for (const Vec3q& p : ring(n, Rational(2, 7))) v.push_back(p);
  const std::size_t m = n;
  std::vector<std::vector<std::size_t>> facets(2);
  for (std::size_t i = 0; i < m; ++i) {
    facets[0].push_back(m - 1 - i);
    facets[1].push_back(m + i);
    facets.push_back({i, (i + 1) % m, m + (i + 1) % m, m + i});
  }
  return make_polyhedron(v, facets, "prism");
}

// 0: bipyramid, 1: prism, 2: the convex hull of 23 random points of a sphere (42 triangles).
const Polyhedron& object(int which) {
  static const Polyhedron objects[] = {bipyramid(21), prism(40), random_convex_polyhedron(5, 23)};
  return objects[which];
}

std::vector<UnionVolume> volumes(const Polyhedron& p) {
  std::vector<UnionVolume> u;
  for (std::size_t f = 0; f < p.faces.size(); ++f) u.emplace_back(p, f, Rational(1, 5));
  return u;
}

std::vector<Vec3d> sample(const Polyhedron& p, std::size_t n) {
  Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3q& q : p.vertices) {
    lo = {std::min(lo.x, q.x.get_d()), std::min(lo.y, q.y.get_d()), std::min(lo.z, q.z.get_d())};
    hi = {std::max(hi.x, q.x.get_d()), std::max(hi.y, q.y.get_d()), std::max(hi.z, q.z.get_d())};
  }
  const double side = 4 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  std::vector<Vec3d> x(n);
  for (Vec3d& y : x)
    y = {(lo.x + hi.x) / 2 + side * unit(rng), (lo.y + hi.y) / 2 + side * unit(rng), (lo.z + hi.z) / 2 + side * unit(rng)};
  return x;
}

// The sampling builder's loop: every point against every face.
void BM_Contains(benchmark::State& state) {
  const Polyhedron& p = object(static_cast<int>(state.range(0)));
  const std::vector<UnionVolume> u = volumes(p);
  const std::vector<Vec3d> x = sample(p, 1 << 14);
  std::size_t inside = 0;
  for (auto _ : state) {
    for (const Vec3d& y : x)
      for (const UnionVolume& v : u) inside += v.contains(y);
    benchmark::DoNotOptimize(inside);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * x.size() * u.size()));
  state.counters["faces"] = static_cast<double>(u.size());
  state.counters["inside_share"] = static_cast<double>(inside) / static_cast<double>(state.iterations() * x.size() * u.size());
}
BENCHMARK(BM_Contains)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The exact test alone, on the same kind of points given as rationals.
void BM_LocateExact(benchmark::State& state) {
  const Polyhedron& p = object(static_cast<int>(state.range(0)));
  const std::vector<UnionVolume> u = volumes(p);
  std::vector<Vec3q> x;
  for (const Vec3d& y : sample(p, 256))
    x.push_back({rational_from_double(y.x), rational_from_double(y.y), rational_from_double(y.z)});
  std::size_t inside = 0;
  for (auto _ : state) {
    for (const Vec3q& y : x)
      for (const UnionVolume& v : u) inside += v.locate(y) != Location::outside;
    benchmark::DoNotOptimize(inside);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * x.size() * u.size()));
}
BENCHMARK(BM_LocateExact)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The share of calls the filter settles without the exact test.
void BM_FilterShare(benchmark::State& state) {
  const Polyhedron& p = object(static_cast<int>(state.range(0)));
  const std::vector<UnionVolume> u = volumes(p);
  const std::vector<Vec3d> x = sample(p, 1 << 14);
  std::size_t deferred = 0;
  for (auto _ : state) {
    for (const Vec3d& y : x)
      for (const UnionVolume& v : u) deferred += v.filter()(y) == FilterVerdict::uncertain;
    benchmark::DoNotOptimize(deferred);
  }
  const double calls = static_cast<double>(state.iterations() * x.size() * u.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(calls));
  state.counters["deferred"] = static_cast<double>(deferred);
  state.counters["settled_share"] = 1 - static_cast<double>(deferred) / calls;
}
BENCHMARK(BM_FilterShare)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
