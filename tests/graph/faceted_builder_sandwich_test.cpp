// The sandwich theorem (SPEC §4) as tests: for every bundled object but random-400 and for 50 random hulls,
// m in {4, 8, 16, 32}, inner(m) graph ⊆ exact graph ⊆ outer(m) graph for cells and links, and inner(m) ⊆ inner(2m),
// outer(2m) ⊆ outer(m) wherever the pyramids of the faces involved nest — checked exactly here first, from
// the pyramids' generators and facets, not assumed.
//
// "A ⊆ B" for graphs: every cell (link) of A that is interior is interior in B, every one that is non-empty
// is non-empty in B (a set inside another has interior only if the other has, and is non-empty only if the
// other is). Each object is checked on a few combos and their neighbours sharing three faces (so links
// occur), which is enough: a cell's status depends on its four faces alone, a link's on its five.
// random-400 is left out: enumerating its 3,957,922 combos alone takes about 100 s here; the cube has no
// combo for any mu (no four of its six normals positively span R^3).
#include "core/combos.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "graph/exact_builder.h"
#include "graph/faceted_builder.h"
#include "quadric/faceted/faceted_pyramid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>

namespace {

using namespace regrasp;

constexpr std::array<std::size_t, 4> kFacets{4, 8, 16, 32};

int rank(CellStatus s) { return s == CellStatus::interior ? 2 : s == CellStatus::touching ? 1 : 0; }

// Up to `seeds` combos spread over the list, each with up to `neighbours` combos sharing three faces with it.
std::vector<Combo> neighbourhoods(const std::vector<Combo>& combos, std::size_t seeds, std::size_t neighbours) {
  std::vector<Combo> out;
  const std::size_t stride = std::max<std::size_t>(1, combos.size() / seeds);
  for (std::size_t i = 0; i < combos.size() && out.size() < seeds * (neighbours + 1); i += stride) {
    out.push_back(combos[i]);
    std::size_t added = 0;
    for (std::size_t j = 0; j < combos.size() && added < neighbours; ++j)
      if (shares_three_faces(combos[i], combos[j])) {
        out.push_back(combos[j]);
        ++added;
      }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// cone(a) ⊆ cone(b): every generator of a on the inner side of every facet of b (both pointed, convex).
bool pyramid_inside(const FacetedPyramid& a, const FacetedPyramid& b) {
  return std::all_of(a.generators.begin(), a.generators.end(), [&](const Vec3q& g) {
    return std::all_of(b.facet_normals.begin(), b.facet_normals.end(),
                       [&](const Vec3q& f) { return sgn(dot(f, g)) >= 0; });
  });
}

// Per face: does the m-pyramid of `kind` nest with the 2m one (inner: inner(m) ⊆ inner(2m); outer:
// outer(2m) ⊆ outer(m))? Then the faceted volumes F ⊕ sC nest too, and so does every piece made of them.
std::vector<bool> nested_faces(const Polyhedron& p, const Rational& mu, std::size_t m, PyramidKind kind) {
  std::vector<bool> nested;
  for (const Face& f : p.faces) {
    const FacetedPyramid small = faceted_pyramid(f.normal, mu, m, kind), large = faceted_pyramid(f.normal, mu, 2 * m, kind);
    nested.push_back(kind == PyramidKind::inner ? pyramid_inside(small, large) : pyramid_inside(large, small));
  }
  return nested;
}

struct Tally {
  std::size_t cells = 0, links = 0;         // comparisons made
  std::size_t interior = 0, empty = 0;      // statuses seen on the smaller (resp. larger) side
  std::size_t nested_pairs = 0, unnested_pairs = 0;  // cells whose faces nest, or not, between m and 2m
};

template <std::size_t K>
bool all_faces(const std::vector<bool>& ok, const std::array<std::size_t, K>& faces) {
  return std::all_of(faces.begin(), faces.end(), [&](std::size_t f) { return ok[f]; });
}

// Every cell and link of `small` is at most as non-empty as in `large`, for elements all of whose faces
// are marked in `faces_ok`. `what` names the pair in failure messages.
void expect_inside(const SwitchingGraph& small, const SwitchingGraph& large, const std::vector<bool>& faces_ok,
                   const std::string& what, Tally& tally) {
  for (const auto& [combo, cell] : small.cells) {
    if (!all_faces(faces_ok, combo)) continue;
    ++tally.cells;
    tally.interior += cell.status == CellStatus::interior;
    const Cell& other = large.cells.at(combo);
    tally.empty += other.status == CellStatus::empty;
    EXPECT_LE(rank(cell.status), rank(other.status))
        << what << ": cell " << combo[0] << ',' << combo[1] << ',' << combo[2] << ',' << combo[3] << " is "
        << to_string(cell.status) << " in the smaller graph, " << to_string(other.status) << " in the larger";
  }
  for (const auto& [key, link] : small.links) {
    if (!all_faces(faces_ok, link_faces(key)) || link.status == CellStatus::empty) continue;
    ++tally.links;
    // Both cells are non-empty in `small`, hence in `large`, where the link is therefore a candidate.
    const Link* other = find_link(large, key.first, key.second);
    if (!other) {
      ADD_FAILURE() << what << ": a non-empty link of the smaller graph is not listed in the larger";
      continue;
    }
    EXPECT_LE(rank(link.status), rank(other->status)) << what << ": link " << to_string(link.status) << " vs "
                                                       << to_string(other->status);
  }
}

// All the sandwich checks on one object; returns what was compared.
Tally check_object(const Polyhedron& p, const Rational& mu, const std::vector<Combo>& combos) {
  Tally tally;
  std::map<std::pair<std::size_t, PyramidKind>, SwitchingGraph> graphs;
  for (std::size_t m : kFacets)
    for (PyramidKind side : {PyramidKind::inner, PyramidKind::outer})
      graphs[{m, side}] = build_faceted(p, mu, combos, {m, side, nullptr});
  // Touching cells make link candidates too, so every link non-empty in the inner graph is listed here.
  ExactOptions exact_options;
  exact_options.include_touching = true;
  const SwitchingGraph exact = build_exact(p, mu, combos, exact_options);
  const std::vector<bool> every(p.faces.size(), true);
  for (std::size_t m : kFacets) {
    SCOPED_TRACE("m = " + std::to_string(m));
    expect_inside(graphs[{m, PyramidKind::inner}], exact, every, "inner ⊆ exact", tally);
    expect_inside(exact, graphs[{m, PyramidKind::outer}], every, "exact ⊆ outer", tally);
    if (m == kFacets.back()) continue;
    for (PyramidKind side : {PyramidKind::inner, PyramidKind::outer}) {
      const std::vector<bool> nested = nested_faces(p, mu, m, side);
      for (const Combo& c : combos) (all_faces(nested, c) ? tally.nested_pairs : tally.unnested_pairs) += 1;
      const bool inner = side == PyramidKind::inner;
      const SwitchingGraph& coarse = graphs[{m, side}];
      const SwitchingGraph& fine = graphs[{2 * m, side}];
      Tally ignored;
      expect_inside(inner ? coarse : fine, inner ? fine : coarse, nested,
                    inner ? "inner(m) ⊆ inner(2m)" : "outer(2m) ⊆ outer(m)", ignored);
      tally.cells += ignored.cells;
      tally.links += ignored.links;
    }
  }
  return tally;
}

Polyhedron bundled(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

void expect_not_vacuous(const Tally& t) {
  EXPECT_GT(t.cells, 0u);
  EXPECT_GT(t.links, 0u);
  EXPECT_GT(t.interior, 0u);  // some inner cell interior: "⊆" had something to carry over
  EXPECT_GT(t.empty, 0u);     // some outer cell empty: "⊆" had something to forbid
  EXPECT_GT(t.nested_pairs, 0u);
}

class SandwichOnBundled : public ::testing::TestWithParam<const char*> {};

TEST_P(SandwichOnBundled, InnerInsideOuterAndNesting) {
  const Polyhedron p = bundled(GetParam());
  const Rational mu(1, 5);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  ASSERT_FALSE(combos.empty());
  const Tally t = check_object(p, mu, neighbourhoods(combos, 3, 3));
  EXPECT_GT(t.cells, 0u);
}

INSTANTIATE_TEST_SUITE_P(Objects, SandwichOnBundled,
                         ::testing::Values("tetrahedron.off", "octahedron.off", "cuboctahedron.off",
                                           "truncated-tetrahedron.off", "truncated-octahedron.off",
                                           "rhombic-dodecahedron.off", "paper-a-14.off", "paper-b-24.off",
                                           "paper-c-40.off", "paper-d-42.off", "random-20.off", "random-42.off",
                                           "random-80.off", "random-160.off"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name = name.substr(0, name.find('.'));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// 50 random hulls of 8 to 15 shell points (12 to 26 triangles), mu = 1/5 or 1/10, in five tests of ten.
class SandwichOnRandomHulls : public ::testing::TestWithParam<unsigned> {};

TEST_P(SandwichOnRandomHulls, InnerInsideOuterAndNesting) {
  Tally total;
  for (unsigned seed = GetParam(); seed < GetParam() + 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Polyhedron p = random_convex_polyhedron(seed, 8 + static_cast<int>(seed % 8));
    const Rational mu(1, seed % 2 ? 5 : 10);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
    if (combos.empty()) continue;
    const Tally t = check_object(p, mu, neighbourhoods(combos, 2, 2));
    total.cells += t.cells;
    total.links += t.links;
    total.interior += t.interior;
    total.empty += t.empty;
    total.nested_pairs += t.nested_pairs;
  }
  expect_not_vacuous(total);
}

INSTANTIATE_TEST_SUITE_P(Seeds, SandwichOnRandomHulls, ::testing::Values(1u, 11u, 21u, 31u, 41u));

}  // namespace
