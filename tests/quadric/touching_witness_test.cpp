// touching_witness against tests/data/predicates/touching_witness.txt: pieces of the cube and the octahedron
// whose faces share a vertex or an edge, points given first, and empty pieces (opposite faces' outer
// sides). A returned point must lie in every closed factor by regrasp check's own membership; an empty
// piece must give nothing.
#include "quadric/certificates/touching_witness.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

// x in the closed factor P_face^side: in the closed union volume (regrasp check) and on the side's half-space.
bool in_closed_factor(const GraphChecker& checker, const Polyhedron& p, const PieceFace& f, const Vec3q& x) {
  const Rational h = dot(x - p.vertices[p.faces[f.face].vertices[0]], p.faces[f.face].normal);
  return checker.inside_closed_union(f.face, x) && sgn(h) * static_cast<int>(f.side) >= 0;
}

TEST(TouchingWitnessTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t witnesses = 0, given = 0, none = 0;
  for (const TableCase& c : read_table("touching_witness")) {
    SCOPED_TRACE(c.text);
    ASSERT_GE(c.tokens.size(), 4u);
    const Polyhedron p = table_object(c.tokens[0]);
    const Rational mu = rational_token(c.tokens[1]);
    std::vector<PieceFace> piece;
    std::vector<Vec3q> first;
    for (std::size_t k = 2; k + 1 < c.tokens.size(); ++k) {
      if (c.tokens[k].starts_with("first=")) first.push_back(vector_token(c.tokens[k].substr(6)));
      else piece.push_back(factor_token(c.tokens[k]));
    }
    std::vector<UnionVolume> volumes;
    for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
    const std::optional<Vec3q> x = touching_witness(p, volumes, piece, first);
    const std::string& expected = c.tokens.back();
    if (expected == "none") {
      ++none;
      EXPECT_FALSE(x.has_value());
      continue;
    }
    ASSERT_TRUE(x.has_value());
    const GraphChecker checker(p, mu);
    for (const PieceFace& f : piece) EXPECT_TRUE(in_closed_factor(checker, p, f, *x)) << "factor " << f.face;
    if (expected == "witness") {
      ++witnesses;
    } else {
      ++given;
      EXPECT_EQ(*x, vector_token(expected));
    }
  }
  EXPECT_GE(witnesses, 4u);
  EXPECT_GE(given, 2u);
  EXPECT_GE(none, 3u);
}

}  // namespace
}  // namespace regrasp
