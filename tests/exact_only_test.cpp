// The exact graph with the algebraic path alone (--exact-only) against the fast path: the same statuses and
// component counts of every cell and link on small bundled objects, so the algebraic path is proven on its own.
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "graph/exact_builder.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace regrasp;

Polyhedron bundled(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

// The algebraic path alone (--exact-only) must reach the same statuses and components as the fast path.
TEST(ExactGraph, FastAndAlgebraicOnlyAgreeOnBundledObjects) {
  // The cuboctahedron and the truncated octahedron agree too but take ~45 s each on the algebraic path alone.
  for (const char* name : {"tetrahedron.off", "octahedron.off", "truncated-tetrahedron.off", "paper-a-14.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = bundled(name);
    const Rational mu(1, 5);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
    ExactOptions fast, algebraic;
    fast.include_touching = algebraic.include_touching = true;
    algebraic.mode = DecisionMode::algebraic_only;
    const SwitchingGraph a = build_exact(p, mu, combos, fast), b = build_exact(p, mu, combos, algebraic);
    EXPECT_EQ(std::get<std::string>(b.method.parameters.at("mode")), "algebraic_only");
    ASSERT_EQ(a.cells.size(), b.cells.size());
    for (const auto& [combo, cell] : a.cells) {
      EXPECT_EQ(cell.status, b.cells.at(combo).status) << testing::PrintToString(combo);
      EXPECT_EQ(cell.components, b.cells.at(combo).components) << testing::PrintToString(combo);
    }
    ASSERT_EQ(a.links.size(), b.links.size());
    for (const auto& [key, link] : a.links) {
      const Link* other = find_link(b, key.first, key.second);
      ASSERT_NE(other, nullptr);
      EXPECT_EQ(link.status, other->status);
    }
  }
}

}  // namespace
