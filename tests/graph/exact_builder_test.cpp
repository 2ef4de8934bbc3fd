// The exact graph against facts known without it: the truncated octahedron's centre lies strictly inside every
// union volume (every cell and link interior); on random hulls every cell and link the sampling method
// certifies is interior here, every witness is strictly inside by exact locate, every certificate passes
// SPEC §3's independent checker; the graph does not depend on the thread count (the decision mode:
// exact_builder_exact_only_test.cpp).
#include "core/combos.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "core/union_volume.h"
#include "graph/exact_builder.h"
#include "graph/sampling_builder.h"
#include "quadric/certificates/certificate_check.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <string>

namespace {

using namespace regrasp;

Polyhedron bundled(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

std::vector<Combo> combos_of(const Polyhedron& p, const Rational& mu) { return enumerate_combos(face_normals(p), mu); }

std::vector<UnionVolume> union_volumes(const Polyhedron& p, const Rational& mu) {
  std::vector<UnionVolume> out;
  for (std::size_t i = 0; i < p.faces.size(); ++i) out.emplace_back(p, i, mu);
  return out;
}

template <class Faces>
bool strictly_inside(const std::vector<UnionVolume>& u, const Faces& faces, const Vec3q& x) {
  return std::all_of(faces.begin(), faces.end(), [&](std::size_t f) { return u[f].locate(x) == Location::inside; });
}

std::size_t pairs_sharing_three_faces(const std::vector<Combo>& combos) {
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < combos.size(); ++a)
    for (std::size_t b = a + 1; b < combos.size(); ++b) pairs += shares_three_faces(combos[a], combos[b]);
  return pairs;
}

SwitchingGraph without_timing(SwitchingGraph g) {
  g.timing.clear();
  return g;
}

ExactOptions with_certificates() {
  ExactOptions o;
  o.certificates = true;
  return o;
}

TEST(ExactGraph, TruncatedOctahedronEveryCellAndLinkInterior) {
  const Polyhedron p = bundled("truncated-octahedron.off");
  const Rational mu(1, 5);
  const std::vector<Combo> combos = combos_of(p, mu);
  ASSERT_FALSE(combos.empty());
  const std::vector<UnionVolume> u = union_volumes(p, mu);
  const Vec3q centre{};
  for (std::size_t f = 0; f < p.faces.size(); ++f) ASSERT_EQ(u[f].locate(centre), Location::inside);
  const SwitchingGraph g = build_exact(p, mu, combos, {});
  EXPECT_EQ(g.method.name, "exact");
  EXPECT_EQ(g.combos, combos);
  ASSERT_EQ(g.cells.size(), combos.size());
  for (const auto& [combo, cell] : g.cells) {
    EXPECT_EQ(cell.status, CellStatus::interior);
    ASSERT_TRUE(cell.witness.has_value());
    EXPECT_TRUE(strictly_inside(u, combo, *cell.witness));
    EXPECT_GE(cell.components.value(), 1u);
  }
  EXPECT_EQ(g.links.size(), pairs_sharing_three_faces(combos));
  for (const auto& [key, link] : g.links) {
    EXPECT_EQ(link.status, CellStatus::interior);
    ASSERT_TRUE(link.witness.has_value());
    EXPECT_TRUE(strictly_inside(u, link_faces(key), *link.witness));
  }
  EXPECT_EQ(g.stats.at("link_candidates"), g.links.size());
  EXPECT_EQ(g.stats.at("cell_pieces") + g.stats.at("pieces_separated"), 16 * combos.size());
}

// Every certificate of an empty or touching cell or link re-checked with SPEC §3's checker; interior ones carry none.
void check_certificates(const Polyhedron& p, const Rational& mu, const std::vector<UnionVolume>& u,
                        const std::vector<std::size_t>& faces, CellStatus status,
                        const std::vector<PieceCertificate>& pieces) {
  if (status == CellStatus::interior) {
    EXPECT_TRUE(pieces.empty());
    return;
  }
  ASSERT_EQ(pieces.size(), std::size_t{1} << faces.size());
  std::size_t non_empty = 0;
  for (const PieceCertificate& c : pieces) {
    SCOPED_TRACE(c.sides);
    ASSERT_EQ(c.sides.size(), faces.size());
    std::vector<PieceFace> piece;
    for (std::size_t k = 0; k < faces.size(); ++k) piece.push_back({faces[k], c.sides[k] == '+' ? Side::above : Side::below});
    ASSERT_NE(c.status, CellStatus::interior);
    if (c.status == CellStatus::empty) {
      EXPECT_EQ(check_dual_certificate(p, mu, piece, DualCertificate{c.dual}), DualCheck::proves_empty);
      continue;
    }
    ++non_empty;
    if (c.point) {
      for (const PieceFace& f : piece) EXPECT_NE(u[f.face].locate(*c.point, f.side), Location::outside);
    }
    if (!c.dual.empty()) {
      EXPECT_EQ(check_dual_certificate(p, mu, piece, DualCertificate{c.dual}), DualCheck::proves_no_interior);
    }
  }
  EXPECT_EQ(non_empty > 0, status == CellStatus::touching);
}

// Exact graph vs sampling on one object: what sampling certifies is interior here; witnesses, components,
// certificates checked. Returns the number of cells sampling found (callers require some).
std::size_t check_against_sampling(const Polyhedron& p, const Rational& mu, std::uint64_t samples, std::uint64_t seed) {
  const std::vector<Combo> combos = combos_of(p, mu);
  const SwitchingGraph exact = build_exact(p, mu, combos, with_certificates());
  const std::vector<UnionVolume> u = union_volumes(p, mu);
  for (const auto& [combo, cell] : exact.cells) {
    SCOPED_TRACE(testing::PrintToString(combo));
    if (cell.status == CellStatus::interior) {
      EXPECT_TRUE(cell.witness && strictly_inside(u, combo, *cell.witness));
    }
    EXPECT_EQ(cell.components.value() == 0, cell.status == CellStatus::empty);
    EXPECT_LE(cell.components.value(), 16u);
    check_certificates(p, mu, u, {combo.begin(), combo.end()}, cell.status, cell.pieces);
  }
  for (const auto& [key, link] : exact.links) {
    const auto five = link_faces(key);
    if (link.status == CellStatus::interior) {
      EXPECT_TRUE(link.witness && strictly_inside(u, five, *link.witness));
    }
    EXPECT_EQ(exact.cells.at(key.first).status, CellStatus::interior);
    EXPECT_EQ(exact.cells.at(key.second).status, CellStatus::interior);
    check_certificates(p, mu, u, {five.begin(), five.end()}, link.status, link.pieces);
  }
  const Box region = guaranteed_sampling_region(p, combos, mu);
  const SwitchingGraph sampled = build_by_sampling(p, mu, combos, {samples, seed, region, nullptr});
  for (const auto& [combo, cell] : sampled.cells) {
    EXPECT_EQ(exact.cells.at(combo).status, CellStatus::interior) << testing::PrintToString(combo);
  }
  for (const auto& [key, link] : sampled.links) {
    const Link* l = find_link(exact, key.first, key.second);
    EXPECT_TRUE(l && l->status == CellStatus::interior)
        << testing::PrintToString(key.first) << " " << testing::PrintToString(key.second);
  }
  return sampled.cells.size();
}

TEST(ExactGraph, SampledCellsAndLinksAreInteriorOnRandomHulls) {
  std::size_t found = 0;
  for (unsigned seed = 1; seed <= 100; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Polyhedron p = random_convex_polyhedron(seed, 8 + static_cast<int>(seed % 7));
    found += check_against_sampling(p, Rational(1, 5), 2000, seed);
  }
  EXPECT_GT(found, 0u);
}

// Dense sampling: many points on a few objects; still nothing sampling certifies may be empty or touching here.
TEST(ExactGraph, DenseSamplingFindsNothingElse) {
  std::size_t found = 0;
  for (unsigned seed = 101; seed <= 106; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Polyhedron p = random_convex_polyhedron(seed, 10);
    found += check_against_sampling(p, Rational(1, 10), 200000, seed);
  }
  EXPECT_GT(found, 0u);
}

TEST(ExactGraph, SameGraphForOneAndTwoThreads) {
  for (const Polyhedron& p : {bundled("paper-a-14.off"), random_convex_polyhedron(7, 12)}) {
    const Rational mu(1, 10);
    const std::vector<Combo> combos = combos_of(p, mu);
    ExactOptions options = with_certificates();
    options.include_touching = true;
    SwitchingGraph one, two;
    tbb::task_arena(1).execute([&] { one = build_exact(p, mu, combos, options); });
    tbb::task_arena(2).execute([&] { two = build_exact(p, mu, combos, options); });
    EXPECT_FALSE(one.links.empty());
    EXPECT_TRUE(without_timing(one) == without_timing(two));
  }
}

}  // namespace
