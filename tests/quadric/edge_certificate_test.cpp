// edge_certificate against tests/data/predicates/edge_certificate.txt: pieces of two faces sharing an edge
// of the cube or the octahedron, touching along the edge (the dihedral angle and mu say so) or with an
// interior point written in the table. A returned certificate must prove no interior to SPEC §3's checker
// and, with the edge's midpoint, a touching piece to regrasp check; with interior, nothing may be returned.
#include "quadric/certificates/edge_certificate.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace regrasp {
namespace {

using namespace testing;

// The midpoint of the one polygon edge the faces of the first two factors share.
std::optional<Vec3q> shared_edge_midpoint(const Polyhedron& p, const std::vector<PieceFace>& piece) {
  const std::vector<std::size_t>& a = p.faces[piece[0].face].vertices;
  const std::vector<std::size_t>& b = p.faces[piece[1].face].vertices;
  std::vector<std::size_t> common;
  for (std::size_t v : a)
    if (std::find(b.begin(), b.end(), v) != b.end()) common.push_back(v);
  if (common.size() != 2) return std::nullopt;
  return Rational(1, 2) * (p.vertices[common[0]] + p.vertices[common[1]]);
}

TEST(EdgeCertificateTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t no_interior = 0, none = 0;
  for (const TableCase& c : read_table("edge_certificate")) {
    SCOPED_TRACE(c.text);
    ASSERT_GE(c.tokens.size(), 5u);
    const Polyhedron p = table_object(c.tokens[0]);
    const Rational mu = rational_token(c.tokens[1]);
    std::vector<PieceFace> piece;
    for (std::size_t k = 2; k + 1 < c.tokens.size(); ++k) piece.push_back(factor_token(c.tokens[k]));
    const std::optional<Vec3q> midpoint = shared_edge_midpoint(p, piece);
    ASSERT_TRUE(midpoint.has_value()) << "the table's faces must share an edge";
    const std::optional<DualCertificate> w = edge_certificate(p, mu, piece);
    if (c.tokens.back() == "no_interior") {
      ++no_interior;
      ASSERT_TRUE(w.has_value());
      EXPECT_EQ(check_dual_certificate(p, mu, piece, *w), DualCheck::proves_no_interior);
      EXPECT_EQ(independent_piece_failure(p, mu, piece, PieceStatus::touching, midpoint, w->w), std::nullopt);
    } else {
      ASSERT_EQ(c.tokens.back(), "none");
      ++none;
      EXPECT_FALSE(w.has_value());
    }
  }
  EXPECT_GE(no_interior, 4u);
  EXPECT_GE(none, 4u);
}

}  // namespace
}  // namespace regrasp
