// The sampling builder against brute force: every witness strictly inside (exact locate), cells and links
// exactly those a sample-by-sample exact check finds, independent of the thread count, prefix property,
// and the exact re-check rejecting samples that lie on a boundary.
#include "core/combos.h"
#include "core/make_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "core/union_volume.h"
#include "graph/graph_json.h"
#include "graph/sampling_builder.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <filesystem>

using namespace regrasp;

namespace {

// An asymmetric octagonal bipyramid: 16 triangles, apexes (0,0,1) and (0,0,-3/4), base on the unit
// circle (rational points), so it has combos and links without the tangencies of a symmetric object.
Polyhedron bipyramid() {
  std::vector<Vec3q> v = {{1, 0, 0},
                          {Rational(4, 5), Rational(3, 5), 0},
                          {0, 1, 0},
                          {Rational(-3, 5), Rational(4, 5), 0},
                          {-1, 0, 0},
                          {Rational(-4, 5), Rational(-3, 5), 0},
                          {0, -1, 0},
                          {Rational(3, 5), Rational(-4, 5), 0},
                          {0, 0, 1},
                          {0, 0, Rational(-3, 4)}};
  std::vector<std::vector<std::size_t>> facets;
  for (std::size_t i = 0; i < 8; ++i) {
    facets.push_back({i, (i + 1) % 8, 8});
    facets.push_back({(i + 1) % 8, i, 9});
  }
  return make_polyhedron(v, facets, "bipyramid");
}

std::vector<Vec3q> normals(const Polyhedron& p) {
  std::vector<Vec3q> n;
  for (const Face& f : p.faces) n.push_back(f.normal);
  return n;
}

Vec3q exact(const Vec3d& p) { return {rational_from_double(p.x), rational_from_double(p.y), rational_from_double(p.z)}; }

struct Case {
  Polyhedron polyhedron;
  Rational mu;
  std::vector<Combo> combos;
  std::vector<UnionVolume> volumes;
};

Case make_case(Polyhedron p, Rational mu) {
  Case c{std::move(p), mu, {}, {}};
  c.combos = enumerate_combos(normals(c.polyhedron), mu);
  for (std::size_t f = 0; f < c.polyhedron.faces.size(); ++f) c.volumes.emplace_back(c.polyhedron, f, mu);
  return c;
}

SwitchingGraph build(const Case& c, std::uint64_t samples, std::uint64_t seed, const Box& region) {
  return build_by_sampling(c.polyhedron, c.mu, c.combos, SamplingOptions{samples, seed, region, nullptr});
}

SwitchingGraph build(const Case& c, std::uint64_t samples, std::uint64_t seed) {
  return build(c, samples, seed, paper_sampling_region(c.polyhedron));
}

std::string json_without_timing(SwitchingGraph g) {
  g.timing.clear();
  return switching_graph_json(g);
}

bool strictly_inside(const Case& c, const Vec3q& x, const std::vector<std::size_t>& faces) {
  return std::all_of(faces.begin(), faces.end(),
                     [&](std::size_t f) { return c.volumes[f].locate(x) == Location::inside; });
}

// Brute force: each sample located exactly against every face; a cell is a combo within the strict
// set, a link two such combos sharing three faces; the witness is the first sample that has it.
SwitchingGraph brute_force(const Case& c, std::uint64_t samples, std::uint64_t seed, const Box& region) {
  Vec3d lo = convert<double>(region.lo, [](const Rational& q) { return q.get_d(); });
  Vec3d hi = convert<double>(region.hi, [](const Rational& q) { return q.get_d(); });
  SwitchingGraph g;
  for (std::uint64_t i = 0; i < samples; ++i) {
    Vec3q x = exact(sample_point(seed, lo, hi, i));
    std::vector<bool> in(c.polyhedron.faces.size());
    for (std::size_t f = 0; f < in.size(); ++f) in[f] = c.volumes[f].locate(x) == Location::inside;
    std::vector<Combo> found;
    for (const Combo& combo : c.combos)
      if (in[combo[0]] && in[combo[1]] && in[combo[2]] && in[combo[3]]) found.push_back(combo);
    // The first sample in a cell or link is its witness (the status defaults to interior).
    for (const Combo& combo : found)
      if (auto [it, fresh] = g.cells.try_emplace(combo); fresh) it->second.witness = x;
    for (std::size_t a = 0; a < found.size(); ++a)
      for (std::size_t b = a + 1; b < found.size(); ++b)
        if (shares_three_faces(found[a], found[b]))
          if (auto [it, fresh] = g.links.try_emplace(make_link_key(found[a], found[b])); fresh) it->second.witness = x;
  }
  return g;
}

std::string bundled(const std::string& name) { return std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name; }

}  // namespace

TEST(SamplePoint, IsInTheBoxAndReproducible) {
  Vec3d lo{-2, -1, 0.5}, hi{3, 1, 0.75};
  for (std::uint64_t i : {0u, 1u, 1023u, 1024u, 5000u}) {
    SCOPED_TRACE(i);
    Vec3d p = sample_point(7, lo, hi, i);
    EXPECT_TRUE(p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y && p.z >= lo.z && p.z < hi.z);
    EXPECT_EQ(p, sample_point(7, lo, hi, i));
    EXPECT_FALSE(p == sample_point(8, lo, hi, i));  // another seed, another sequence
  }
  EXPECT_FALSE(sample_point(7, lo, hi, 0) == sample_point(7, lo, hi, 1024));  // chunks have their own streams
}

// The builder takes the filter's `inside` as "in the interior of U" (papers/sampling.md): check it
// against the exact locate on random samples and on points of the faces, edges and vertices.
TEST(UnionVolumeFilter, InsideVerdictMeansInterior) {
  Case c = make_case(bipyramid(), Rational(1, 5));
  std::vector<Vec3d> points;
  Box region = paper_sampling_region(c.polyhedron);
  Vec3d lo = convert<double>(region.lo, [](const Rational& q) { return q.get_d(); });
  Vec3d hi = convert<double>(region.hi, [](const Rational& q) { return q.get_d(); });
  for (std::uint64_t i = 0; i < 3000; ++i) points.push_back(sample_point(5, lo, hi, i));
  for (double t : {0.0, 0.25, 0.5, 1.0}) {  // on the apex-to-apex axis, through the base's interior
    points.push_back({0, 0, t});
    points.push_back({0, 0, -t});
  }
  for (double s : {0.0, 0.5, 1.0}) {  // along the edges (1,0,0)-(0,0,1) and (0,1,0)-(0,0,-3/4)
    points.push_back({1 - s, 0, s});
    points.push_back({0, 1 - s, -0.75 * s});
  }
  std::size_t decided = 0;
  for (const Vec3d& p : points)
    for (std::size_t f = 0; f < c.volumes.size(); ++f) {
      FilterVerdict v = c.volumes[f].filter()(p);
      Location exact_location = c.volumes[f].locate(exact(p));
      SCOPED_TRACE(testing::Message() << "face " << f << " at " << p.x << " " << p.y << " " << p.z);
      if (v == FilterVerdict::inside) {
        EXPECT_EQ(exact_location, Location::inside);
      }
      if (v == FilterVerdict::outside) {
        EXPECT_EQ(exact_location, Location::outside);
      }
      decided += v != FilterVerdict::uncertain;
    }
  EXPECT_GT(decided, points.size() * c.volumes.size() * 9 / 10);
}

TEST(SamplingBuilder, AgreesWithBruteForceOnTheBipyramid) {
  Case c = make_case(bipyramid(), Rational(1, 5));
  ASSERT_FALSE(c.combos.empty());
  Box region = paper_sampling_region(c.polyhedron);
  SwitchingGraph g = build(c, 3000, 11, region);
  SwitchingGraph expected = brute_force(c, 3000, 11, region);
  ASSERT_FALSE(expected.cells.empty());
  ASSERT_FALSE(expected.links.empty());
  EXPECT_EQ(g.cells, expected.cells);
  EXPECT_EQ(g.links, expected.links);
  EXPECT_EQ(g.combos, c.combos);
  EXPECT_EQ(g.stats["samples"], 3000u);
  EXPECT_EQ(g.stats["membership_tests"], 3000u * 16u);
  EXPECT_EQ(g.stats["cells"], g.cells.size());
}

TEST(SamplingBuilder, EveryWitnessIsStrictlyInside) {
  Case c = make_case(bipyramid(), Rational(1, 7));
  SwitchingGraph g = build(c, 20000, 3);
  ASSERT_FALSE(g.cells.empty());
  for (const auto& [combo, cell] : g.cells) {
    SCOPED_TRACE(testing::PrintToString(combo));
    EXPECT_TRUE(std::binary_search(c.combos.begin(), c.combos.end(), combo));
    EXPECT_EQ(cell.status, CellStatus::interior);
    EXPECT_FALSE(cell.components);
    ASSERT_TRUE(cell.witness);
    EXPECT_TRUE(strictly_inside(c, *cell.witness, {combo.begin(), combo.end()}));
  }
  for (const auto& [key, link] : g.links) {
    SCOPED_TRACE(testing::PrintToString(key));
    EXPECT_TRUE(shares_three_faces(key.first, key.second));
    EXPECT_TRUE(key.first < key.second);
    EXPECT_TRUE(g.cells.count(key.first) && g.cells.count(key.second));
    ASSERT_TRUE(link.witness);
    std::array<std::size_t, 5> faces = link_faces(key);
    EXPECT_TRUE(strictly_inside(c, *link.witness, {faces.begin(), faces.end()}));
  }
}

TEST(SamplingBuilder, SameFileForOneAndManyThreads) {
  Case c = make_case(bipyramid(), Rational(1, 5));
  std::string one, many;
  tbb::task_arena(1).execute([&] { one = json_without_timing(build(c, 10000, 5)); });
  tbb::task_arena(4).execute([&] { many = json_without_timing(build(c, 10000, 5)); });
  EXPECT_EQ(one, many);
  EXPECT_EQ(one, json_without_timing(build(c, 10000, 5)));
}

TEST(SamplingBuilder, PrefixProperty) {
  Case c = make_case(bipyramid(), Rational(1, 6));
  SwitchingGraph small = build(c, 1500, 9);   // not a multiple of the chunk size
  SwitchingGraph large = build(c, 9000, 9);
  ASSERT_FALSE(small.cells.empty());
  // Every cell and link of the smaller run is in the larger one, with the very same witness.
  for (const auto& [combo, cell] : small.cells) {
    SCOPED_TRACE(testing::PrintToString(combo));
    ASSERT_TRUE(large.cells.count(combo));
    EXPECT_EQ(large.cells.at(combo), cell);
  }
  for (const auto& [key, link] : small.links) {
    SCOPED_TRACE(testing::PrintToString(key));
    ASSERT_TRUE(large.links.count(key));
    EXPECT_EQ(large.links.at(key), link);
  }
  EXPECT_GE(large.cells.size(), small.cells.size());
}

TEST(SamplingBuilder, BoundarySamplesAreRejectedExactly) {
  // Every sample is the apex (0,0,1): on the boundary of the union volume of each upper face (a cone
  // apex), so no cell containing an upper face may be certified by it, though `contains` (closed) says yes.
  Case c = make_case(bipyramid(), Rational(1, 5));
  const Vec3q apex{0, 0, 1};
  for (std::size_t f = 0; f < 16; f += 2) {
    EXPECT_EQ(c.volumes[f].locate(apex), Location::boundary);
    EXPECT_TRUE(c.volumes[f].contains(Vec3d{0, 0, 1}));
  }
  SwitchingGraph g = build(c, 300, 1, Box{apex, apex});
  SwitchingGraph expected = brute_force(c, 1, 1, Box{apex, apex});  // all samples are the same point
  EXPECT_EQ(g.cells, expected.cells);
  EXPECT_EQ(g.links, expected.links);
  for (const auto& [combo, cell] : g.cells)
    for (std::size_t f : combo) EXPECT_EQ(f % 2, 1u) << "upper face " << f << " in a cell witnessed by the apex";
  EXPECT_GE(g.stats["exact_tests"], 300u * 8u);  // the filter cannot decide a point on a boundary
}

TEST(SamplingBuilder, ZeroSamplesFindNothing) {
  Case c = make_case(bipyramid(), Rational(1, 5));
  SwitchingGraph g = build(c, 0, 1);
  EXPECT_TRUE(g.cells.empty());
  EXPECT_TRUE(g.links.empty());
  EXPECT_EQ(g.combos, c.combos);
}

TEST(SamplingBuilder, BundledFortyTwoFaceObject) {
  std::string path = bundled("paper-d-42.off");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not bundled yet";
  Case c = make_case(read_polyhedron(path), Rational(1, 5));
  Box region = paper_sampling_region(c.polyhedron);
  SwitchingGraph g = build(c, 1000, 2, region);
  SwitchingGraph expected = brute_force(c, 1000, 2, region);
  EXPECT_EQ(g.cells, expected.cells);
  EXPECT_EQ(g.links, expected.links);
  std::string one, many;
  tbb::task_arena(1).execute([&] { one = json_without_timing(build(c, 4000, 2)); });
  tbb::task_arena(3).execute([&] { many = json_without_timing(build(c, 4000, 2)); });
  EXPECT_EQ(one, many);
}
