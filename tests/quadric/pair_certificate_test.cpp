// separating_direction against tests/data/predicates/pair_certificate.txt: factor pairs of regular solids
// whose separation (opposite faces' outer sides) or common point is known by construction. A returned
// direction must be proved by SPEC §3's checker and by regrasp check; where the pair meets, nothing may be
// returned.
#include "quadric/certificates/pair_certificate.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

// The face numbers that the comments of tests/data/predicates/*.txt rely on (internal normals).
TEST(PredicateTables, BundledFacesAreWhereTheTablesSayTheyAre) {
  const Polyhedron cube = table_object("cube"), octahedron = table_object("octahedron");
  EXPECT_EQ(cube.faces[0].normal, Vec3q(0, 0, -1));  // z = 1
  EXPECT_EQ(cube.faces[1].normal, Vec3q(-1, 0, 0));  // x = 1
  EXPECT_EQ(cube.faces[2].normal, Vec3q(0, -1, 0));  // y = 1
  EXPECT_EQ(cube.faces[3].normal, Vec3q(1, 0, 0));   // x = -1
  EXPECT_EQ(cube.faces[5].normal, Vec3q(0, 0, 1));   // z = -1
  EXPECT_EQ(octahedron.faces[0].normal, Vec3q(1, -1, -1));   // -x+y+z = 1
  EXPECT_EQ(octahedron.faces[1].normal, Vec3q(-1, 1, -1));   // x-y+z = 1
  EXPECT_EQ(octahedron.faces[2].normal, Vec3q(-1, -1, -1));  // x+y+z = 1
  EXPECT_EQ(octahedron.faces[6].normal, Vec3q(-1, 1, 1));    // x-y-z = 1
}

TEST(PairCertificateTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t separated = 0, none = 0;
  for (const TableCase& c : read_table("pair_certificate")) {
    SCOPED_TRACE(c.text);
    ASSERT_EQ(c.tokens.size(), 5u);
    const Polyhedron p = table_object(c.tokens[0]);
    const Rational mu = rational_token(c.tokens[1]);
    const PieceFace a = factor_token(c.tokens[2]), b = factor_token(c.tokens[3]);
    const std::string& expected = c.tokens[4];
    const std::optional<Vec3q> w = separating_direction(p, mu, a, b);
    if (expected == "separated") {
      ++separated;
      ASSERT_TRUE(w.has_value());
      EXPECT_EQ(check_dual_certificate(p, mu, {a, b}, DualCertificate{{*w, -*w}}), DualCheck::proves_empty);
      EXPECT_EQ(independent_piece_failure(p, mu, {a, b}, PieceStatus::empty, std::nullopt, {*w, -*w}), std::nullopt);
    } else {
      ASSERT_EQ(expected, "none");
      ++none;
      EXPECT_FALSE(w.has_value());
    }
  }
  EXPECT_GE(separated, 4u);
  EXPECT_GE(none, 4u);
}

}  // namespace
}  // namespace regrasp
