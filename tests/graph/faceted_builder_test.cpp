// The faceted graph method against facts known without it: the truncated octahedron's centre lies strictly
// inside every union volume (so every cell and link is interior, for both pyramids); inner ⊆ outer for
// cells and links on bundled objects and random hulls; every cell or link that a random point certifies by
// exact locate in the TRUE union volumes is interior in the outer graph; inner witnesses are inside the
// true union volumes.
#include "core/combos.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/union_volume.h"
#include "graph/faceted_builder.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/faceted_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

namespace {

using namespace regrasp;

Polyhedron bundled(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

// About `count` 4-subsets of the faces, evenly spread in lexicographic order. The builder and every property
// checked with them hold for any four faces, theta-spanning or not.
std::vector<Combo> quadruples(const Polyhedron& p, std::size_t count) {
  std::vector<Combo> all;
  const std::size_t n = p.faces.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t d = c + 1; d < n; ++d) all.push_back({a, b, c, d});
  std::vector<Combo> out;
  const std::size_t stride = std::max<std::size_t>(1, all.size() / count);
  for (std::size_t k = 0; k < all.size(); k += stride) out.push_back(all[k]);
  return out;
}

std::vector<Combo> combos_of(const Polyhedron& p, const Rational& mu) {
  const std::vector<Vec3q> normals = face_normals(p);
  return enumerate_combos(normals, mu);
}

std::vector<UnionVolume> union_volumes(const Polyhedron& p, const Rational& mu) {
  std::vector<UnionVolume> out;
  for (std::size_t i = 0; i < p.faces.size(); ++i) out.emplace_back(p, i, mu);
  return out;
}

bool strictly_inside(const std::vector<UnionVolume>& u, const std::vector<std::size_t>& faces, const Vec3q& x) {
  return std::all_of(faces.begin(), faces.end(), [&](std::size_t f) { return u[f].locate(x) == Location::inside; });
}

bool at_least(CellStatus a, CellStatus b) {  // a is at least as non-empty as b
  auto rank = [](CellStatus s) { return s == CellStatus::interior ? 2 : s == CellStatus::touching ? 1 : 0; };
  return rank(a) >= rank(b);
}

TEST(FacetedGraph, TruncatedOctahedronEveryCellAndLinkInterior) {
  const Polyhedron p = bundled("truncated-octahedron.off");
  const Rational mu(1, 5);
  const std::vector<Combo> combos = combos_of(p, mu);
  ASSERT_FALSE(combos.empty());
  const std::vector<UnionVolume> u = union_volumes(p, mu);
  const Vec3q centre{};
  for (std::size_t f = 0; f < p.faces.size(); ++f) ASSERT_EQ(u[f].locate(centre, Side::above), Location::inside);
  for (PyramidKind side : {PyramidKind::inner, PyramidKind::outer}) {
    SCOPED_TRACE(to_string(side));
    const SwitchingGraph g = build_faceted(p, mu, combos, {8, side, nullptr});
    EXPECT_EQ(g.cells.size(), combos.size());
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < combos.size(); ++a)
      for (std::size_t b = a + 1; b < combos.size(); ++b) pairs += shares_three_faces(combos[a], combos[b]);
    EXPECT_EQ(g.links.size(), pairs);
    for (const auto& [combo, cell] : g.cells) {
      EXPECT_EQ(cell.status, CellStatus::interior);
      ASSERT_TRUE(cell.witness.has_value());
      if (side == PyramidKind::inner) {
        EXPECT_TRUE(strictly_inside(u, {combo.begin(), combo.end()}, *cell.witness));
      }
    }
    for (const auto& [key, link] : g.links) {
      EXPECT_EQ(link.status, CellStatus::interior);
      const auto five = link_faces(key);
      if (side == PyramidKind::inner) {
        EXPECT_TRUE(strictly_inside(u, {five.begin(), five.end()}, *link.witness));
      }
    }
  }
  // PieceDecider's fast path on the TRUE pieces: the all-above piece of every combo holds the centre.
  const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
  for (const Combo& c : combos) {
    std::vector<PieceFace> piece;
    for (std::size_t f : c) piece.push_back({f, Side::above});
    const PieceDecision v = decider.decide(piece);
    ASSERT_EQ(v.status, PieceStatus::interior);
    EXPECT_EQ(v.path, PiecePath::fast);
    EXPECT_TRUE(strictly_inside(u, {c.begin(), c.end()}, *v.point));
  }
}

// Inner ⊆ outer, witnesses of the inner graph inside the true union volumes, and every cell or link a random
// point certifies (strictly inside the true union volumes of its faces) interior in the outer graph. Returns
// how many cells the random points certified (the callers require some, else the last check is vacuous).
std::size_t check_sandwich(const Polyhedron& p, const Rational& mu, std::size_t m, unsigned seed,
                           const std::vector<Combo>& combos) {
  const SwitchingGraph in = build_faceted(p, mu, combos, {m, PyramidKind::inner, nullptr});
  const SwitchingGraph out = build_faceted(p, mu, combos, {m, PyramidKind::outer, nullptr});
  const std::vector<UnionVolume> u = union_volumes(p, mu);
  for (const auto& [combo, cell] : in.cells) {
    EXPECT_TRUE(at_least(out.cells.at(combo).status, cell.status));
    if (cell.status == CellStatus::interior) {
      EXPECT_TRUE(strictly_inside(u, {combo.begin(), combo.end()}, *cell.witness));
    }
  }
  for (const auto& [key, link] : in.links) {
    if (!out.links.count(key)) {
      ADD_FAILURE() << "an inner link is not a candidate of the outer graph";
      continue;
    }
    EXPECT_TRUE(at_least(out.links.at(key).status, link.status));
    const auto five = link_faces(key);
    if (link.status == CellStatus::interior) {
      EXPECT_TRUE(strictly_inside(u, {five.begin(), five.end()}, *link.witness));
    }
  }
  // Random points in the cube of side 4x the bounding box's largest extent about its centre.
  Vec3q lo = p.vertices[0], hi = p.vertices[0];
  for (const Vec3q& v : p.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3q centre = Rational(1, 2) * (lo + hi);
  const Rational half = 2 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  std::mt19937_64 engine(seed);
  std::size_t certified = 0;
  for (int k = 0; k < 400; ++k) {
    auto coordinate = [&]() -> Rational { return half * random_rational(engine, 1000, 1) / 1000; };
    const Vec3q x = centre + Vec3q{coordinate(), coordinate(), coordinate()};
    std::vector<bool> in_u(p.faces.size());
    for (std::size_t f = 0; f < p.faces.size(); ++f) in_u[f] = u[f].locate(x) == Location::inside;
    for (const Combo& c : combos) {
      if (!std::all_of(c.begin(), c.end(), [&](std::size_t f) { return in_u[f]; })) continue;
      ++certified;
      EXPECT_EQ(out.cells.at(c).status, CellStatus::interior);
    }
    for (const auto& [key, link] : out.links) {
      const auto five = link_faces(key);
      if (std::all_of(five.begin(), five.end(), [&](std::size_t f) { return in_u[f]; })) {
        EXPECT_EQ(link.status, CellStatus::interior);
      }
    }
  }
  return certified;
}

TEST(FacetedGraph, InnerInsideOuterOnBundledObjects) {
  std::size_t certified = 0;
  for (const char* name : {"cube.off", "octahedron.off", "cuboctahedron.off", "truncated-tetrahedron.off",
                           "rhombic-dodecahedron.off", "random-20.off", "paper-a-14.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = bundled(name);
    certified += check_sandwich(p, Rational(1, 5), 8, 1, quadruples(p, 40));
  }
  EXPECT_GT(certified, 0u);
}

TEST(FacetedGraph, InnerInsideOuterOnRandomHulls) {
  std::size_t certified = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Polyhedron p = random_convex_polyhedron(seed, 10 + seed % 4);
    const Rational mu(1, 10);
    certified += check_sandwich(p, mu, seed % 2 ? 4 : 8, seed, combos_of(p, mu));
  }
  EXPECT_GT(certified, 0u);
}

}  // namespace

namespace {

// Hints from other graphs spare LPs but change no status: inner(4) told the empty elements of outer(8)
// (which contains it), outer(4) given the witnesses of inner(8), each against the same graph built without.
TEST(FacetedGraph, HintsChangeNoStatus) {
  const Polyhedron p = bundled("paper-b-24.off");
  const Rational mu(1, 5);
  const std::vector<Combo> all = combos_of(p, mu);
  const std::vector<Combo> combos(all.begin(), all.begin() + std::min<std::size_t>(all.size(), 30));
  const SwitchingGraph outer8 = build_faceted(p, mu, combos, {8, PyramidKind::outer, nullptr});
  const SwitchingGraph inner8 = build_faceted(p, mu, combos, {8, PyramidKind::inner, nullptr});
  for (PyramidKind side : {PyramidKind::inner, PyramidKind::outer}) {
    SCOPED_TRACE(to_string(side));
    const SwitchingGraph plain = build_faceted(p, mu, combos, {4, side, nullptr});
    FacetedOptions hinted_options{4, side, nullptr};
    if (side == PyramidKind::inner) hinted_options.containing = &outer8;
    else hinted_options.points = &inner8;
    const SwitchingGraph hinted = build_faceted(p, mu, combos, hinted_options);
    EXPECT_GT(hinted.stats.at("settled_by_hints"), 0u);
    EXPECT_LT(hinted.stats.at("pieces_solved"), plain.stats.at("pieces_solved"));
    ASSERT_EQ(hinted.cells.size(), plain.cells.size());
    for (const auto& [combo, cell] : plain.cells) EXPECT_EQ(hinted.cells.at(combo).status, cell.status);
    ASSERT_EQ(hinted.links.size(), plain.links.size());
    for (const auto& [key, link] : plain.links) EXPECT_EQ(hinted.links.at(key).status, link.status);
    // Every interior witness, hinted or solved, lies strictly inside the faceted volumes of one piece.
    const FacetedUnionVolumes volumes(p, mu, 4, side);
    for (const auto& [combo, cell] : hinted.cells) {
      if (cell.status != CellStatus::interior) continue;
      for (std::size_t f : combo)
        EXPECT_TRUE(locate(volumes.volume(f, Side::above), *cell.witness) == Location::inside ||
                    locate(volumes.volume(f, Side::below), *cell.witness) == Location::inside);
    }
  }
}

}  // namespace
