// PortalFinder against tests/data/predicates/cell_portals.txt: portals of the regular tetrahedron's cell
// that exist through every face centroid, and pairs of pieces that no portal can join on a convex object.
// A returned portal is re-checked by regrasp check's union volumes and the plane heights written here.
#include "core/union_volume.h"
#include "graph/plan/cell_portals.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

Rational height(const Polyhedron& p, std::size_t face, const Vec3q& x) {
  return dot(x - p.vertices[p.faces[face].vertices[0]], p.faces[face].normal);
}

// x strictly inside the union volumes of all four faces, with the height signs of `signs` (0 on a plane).
void expect_inside(const GraphChecker& checker, const Polyhedron& p, const Combo& faces, const Vec3q& x,
                   const std::array<int, 4>& signs) {
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_TRUE(checker.strictly_inside_union(faces[j], x)) << "slot " << j;
    EXPECT_EQ(sgn(height(p, faces[j], x)), signs[j]) << "slot " << j;
  }
}

TEST(CellPortalsTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t portals = 0, none = 0;
  for (const TableCase& c : read_table("cell_portals")) {
    SCOPED_TRACE(c.text);
    ASSERT_EQ(c.tokens.size(), 6u);
    const Polyhedron p = table_object(c.tokens[0]);
    const Rational mu = rational_token(c.tokens[1]);
    const std::vector<Rational> f = rationals_token(c.tokens[2]);
    ASSERT_EQ(f.size(), 4u);
    Combo faces;
    for (std::size_t j = 0; j < 4; ++j) faces[j] = static_cast<std::size_t>(f[j].get_num().get_ui());
    ASSERT_EQ(c.tokens[3].size(), 4u);
    PiecePattern pattern = 0;
    for (std::size_t j = 0; j < 4; ++j) pattern |= (c.tokens[3][j] == '-' ? 1u : 0u) << j;
    const std::size_t slot = std::stoul(c.tokens[4]);
    std::vector<UnionVolume> volumes;
    for (std::size_t j = 0; j < 4; ++j) volumes.emplace_back(p, faces[j], mu);
    const GraspVolumes grasp{&volumes[0], &volumes[1], &volumes[2], &volumes[3]};
    const std::optional<Portal> portal = PortalFinder(p, mu).find(grasp, pattern, slot);
    if (c.tokens[5] == "none") {
      ++none;
      EXPECT_FALSE(portal.has_value());
      continue;
    }
    ASSERT_EQ(c.tokens[5], "portal");
    ++portals;
    ASSERT_TRUE(portal.has_value());
    EXPECT_EQ(portal->slot, slot);
    EXPECT_EQ(portal->above_pattern, pattern & ~(1u << slot));
    std::array<int, 4> signs;
    for (std::size_t j = 0; j < 4; ++j) signs[j] = (pattern >> j) & 1u ? -1 : 1;
    const GraphChecker checker(p, mu);
    signs[slot] = 0;
    expect_inside(checker, p, faces, portal->point, signs);
    signs[slot] = 1;
    expect_inside(checker, p, faces, portal->above, signs);
    signs[slot] = -1;
    expect_inside(checker, p, faces, portal->below, signs);
  }
  EXPECT_GE(portals, 4u);
  EXPECT_GE(none, 3u);
}

}  // namespace
}  // namespace regrasp
