// The exact graph with the algebraic path alone (--exact-only) against the fast path, on every bundled
// object: the same cell statuses and components, the same candidate links and link statuses, and valid
// witnesses in both (graph/report/mode_agreement.h says what must be equal and why).
//
// The algebraic path costs ~10 ms to ~1 s a piece, so the full graphs of the larger objects at their usual
// mu are left to the tool (apps/tools/exact_only_compare.cpp, figures in papers/exact-graph.md §7). Whole
// graphs are compared here for four small objects at 1/5 and for the random hulls of 42, 80 and 160 faces
// at a mu near their largest mu*, where their graphs are small. At the usual mu every object gets a
// deterministic subset of its combos (chosen_combos below), picked with the fast mode's graph of a sample
// (all combos, or 4,000 strided over the enumeration): the first, middle and last sampled combo; the
// first empty, touching and disconnected cell; both ends of the first interior, touching and empty link;
// and one neighbour (three shared faces) of the first interior cell. build_exact forms every candidate
// link among the subset, so the links are compared completely for it.
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "graph/exact_builder.h"
#include "graph/report/mode_agreement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

namespace {

using namespace regrasp;

struct Case {
  const char* file;
  Rational mu;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file << " mu=" << to_string(c.mu); }

// The object's file name without extension, '-' as '_' (a test name).
std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

// mu as in bench_exact_graph; the random hulls of 80 faces and more at 1/5 keep enumeration affordable.
const Case kCases[] = {
    {"tetrahedron.off", Rational(1, 5)},       {"cube.off", Rational(1, 5)},
    {"octahedron.off", Rational(1, 5)},        {"cuboctahedron.off", Rational(1, 5)},
    {"truncated-tetrahedron.off", Rational(1, 5)}, {"truncated-octahedron.off", Rational(1, 5)},
    {"rhombic-dodecahedron.off", Rational(1, 5)},  {"paper-a-14.off", Rational(1, 5)},
    {"paper-b-24.off", Rational(1, 5)},        {"paper-c-40.off", Rational(1, 5)},
    {"paper-d-42.off", Rational(1, 10)},       {"random-20.off", Rational(1, 5)},
    {"random-42.off", Rational(1, 10)},        {"random-80.off", Rational(1, 5)},
    {"random-160.off", Rational(1, 5)},        {"random-400.off", Rational(1, 5)},
};

// Objects with more faces: the combos among their first kFaceLimit faces (combos of the object all the
// same: spanning depends on the four normals only): enumerating random-400's 7 million takes a minute.
constexpr std::size_t kFaceLimit = 80;
constexpr std::size_t kSample = 4000;  // combos decided by the fast path to find cells and links of each kind
constexpr std::size_t kNeighbours = 1;

ExactOptions options(DecisionMode mode) {
  ExactOptions o;
  o.mode = mode;
  o.include_touching = true;  // touching cells make link candidates too: more links compared
  return o;
}

std::size_t shared_faces(const Combo& a, const Combo& b) {
  std::size_t n = 0;
  for (std::size_t f : a) n += std::count(b.begin(), b.end(), f);
  return n;
}

// The documented subset (file comment), sorted as build_exact wants it.
std::vector<Combo> chosen_combos(const Polyhedron& p, const Rational& mu, const std::vector<Combo>& combos) {
  if (combos.empty()) return {};
  const std::size_t n = combos.size(), m = std::min(n, kSample);
  std::vector<Combo> sample;
  for (std::size_t i = 0; i < m; ++i) sample.push_back(combos[i * n / m]);
  const SwitchingGraph fast = build_exact(p, mu, sample, options(DecisionMode::fast_then_algebraic));
  std::vector<Combo> picks = {sample.front(), sample[m / 2], sample.back()};
  auto first_cell = [&](auto predicate) {
    for (const Combo& c : sample)
      if (predicate(fast.cells.at(c))) {
        picks.push_back(c);
        return;
      }
  };
  first_cell([](const Cell& c) { return c.status == CellStatus::empty; });
  first_cell([](const Cell& c) { return c.status == CellStatus::touching; });
  first_cell([](const Cell& c) { return c.components.value_or(0) > 1; });
  for (CellStatus status : {CellStatus::interior, CellStatus::touching, CellStatus::empty})
    for (const auto& [key, link] : fast.links)
      if (link.status == status) {
        picks.insert(picks.end(), {key.first, key.second});
        break;
      }
  // Neighbours of the first interior pick, for link candidates even when the sample has no links.
  for (const Combo& c : sample)
    if (fast.cells.at(c).status == CellStatus::interior) {
      std::size_t added = 0;
      for (const Combo& d : combos)
        if (added < kNeighbours && shared_faces(c, d) == 3) {
          picks.push_back(d);
          ++added;
        }
      break;
    }
  std::sort(picks.begin(), picks.end());
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  return picks;
}

class ExactOnly : public testing::TestWithParam<Case> {};

TEST_P(ExactOnly, AgreesWithTheFastModeOnADocumentedSubset) {
  const Case& c = GetParam();
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + c.file);
  std::vector<Vec3q> normals = face_normals(p);
  if (normals.size() > kFaceLimit) normals.resize(kFaceLimit);
  const std::vector<Combo> combos = chosen_combos(p, c.mu, enumerate_combos(normals, c.mu));
  const SwitchingGraph fast = build_exact(p, c.mu, combos, options(DecisionMode::fast_then_algebraic));
  const SwitchingGraph exact = build_exact(p, c.mu, combos, options(DecisionMode::algebraic_only));
  EXPECT_EQ(std::get<std::string>(exact.method.parameters.at("mode")), "algebraic_only");
  if (!combos.empty()) EXPECT_GT(exact.stats.at("pieces_algebraic"), 0u);
  for (const std::string& d : mode_disagreements(p, c.mu, fast, exact)) ADD_FAILURE() << d;
  std::size_t kinds[3] = {0, 0, 0}, disconnected = 0;
  for (const auto& [combo, cell] : fast.cells) {
    ++kinds[static_cast<int>(cell.status)];
    disconnected += cell.components.value_or(0) > 1;
  }
  RecordProperty("combos", static_cast<int>(combos.size()));
  RecordProperty("links", static_cast<int>(fast.links.size()));
  RecordProperty("pieces_algebraic", static_cast<int>(exact.stats.at("pieces_algebraic")));
  std::size_t link_kinds[3] = {0, 0, 0};
  for (const auto& [key, link] : fast.links) ++link_kinds[static_cast<int>(link.status)];
  std::cout << c.file << ": " << combos.size() << " combos (" << kinds[0] << " interior, " << kinds[1]
            << " touching, " << kinds[2] << " empty, " << disconnected << " disconnected), " << fast.links.size()
            << " candidate links (" << link_kinds[0] << " interior, " << link_kinds[1] << " touching, "
            << link_kinds[2] << " empty), " << exact.stats.at("pieces_algebraic") << " algebraic pieces\n";
  if (c.file == std::string("cube.off")) EXPECT_TRUE(combos.empty());  // its normals span no tetrahedron
  else EXPECT_GT(kinds[0], 0u);
}

INSTANTIATE_TEST_SUITE_P(BundledObjects, ExactOnly, testing::ValuesIn(kCases),
                         case_name);

// The whole graph of the smallest objects, not a subset: every combo and every candidate link.
TEST(ExactOnlyFull, AgreesWithTheFastModeOnTheWholeGraphOfSmallObjects) {
  for (const char* name : {"tetrahedron.off", "octahedron.off", "truncated-tetrahedron.off", "paper-a-14.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
    const Rational mu(1, 5);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
    const SwitchingGraph fast = build_exact(p, mu, combos, options(DecisionMode::fast_then_algebraic));
    const SwitchingGraph exact = build_exact(p, mu, combos, options(DecisionMode::algebraic_only));
    for (const std::string& d : mode_disagreements(p, mu, fast, exact)) ADD_FAILURE() << d;
  }
}

// The whole graph of the large random hulls at a mu just below their largest mu* (0.305, 0.340, 0.345):
// few combos, so the full graph is affordable, and wide cones, so every piece has many candidate points.
// (random-400's enumeration at 69/200 alone takes 40 s CPU: it is in papers/exact-graph.md §7 only.)
class ExactOnlyLargeHull : public testing::TestWithParam<Case> {};

TEST_P(ExactOnlyLargeHull, AgreesWithTheFastModeOnTheWholeGraphNearTheLargestMu) {
  const Case& c = GetParam();
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + c.file);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), c.mu);
  const SwitchingGraph fast = build_exact(p, c.mu, combos, options(DecisionMode::fast_then_algebraic));
  const SwitchingGraph exact = build_exact(p, c.mu, combos, options(DecisionMode::algebraic_only));
  EXPECT_GT(fast.links.size(), 10u);  // a graph, not a handful of isolated cells
  for (const std::string& d : mode_disagreements(p, c.mu, fast, exact)) ADD_FAILURE() << d;
}

INSTANTIATE_TEST_SUITE_P(RandomHulls, ExactOnlyLargeHull,
                         testing::Values(Case{"random-42.off", Rational(1, 4)}, Case{"random-80.off", Rational(3, 10)},
                                         Case{"random-160.off", Rational(1, 3)}),
                         case_name);

}  // namespace
