// near_tangent_certificate against tests/data/predicates/near_tangent_certificate.txt: the strip/cone
// tangency of tests/support/strip_cone.h moved apart by a known gap (empty), onto each other or
// overlapping, and bundled pieces with a common point. A returned certificate must prove the piece empty to
// SPEC §3's checker and to regrasp check; where the piece has a point, nothing may be returned.
#include "quadric/certificates/near_tangent_certificate.h"
#include "tests/support/predicate_table.h"
#include "tests/support/strip_cone.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

Polyhedron object(const std::string& token) {
  if (token.starts_with("strip-cone:")) return strip_cone(rational_token(token.substr(11)));
  return table_object(token);
}

// "5-", or "nx,ny,nz-" for the face with that internal normal.
PieceFace factor(const Polyhedron& p, const std::string& token) {
  if (token.find(',') == std::string::npos) return factor_token(token);
  const Vec3q n = vector_token(token.substr(0, token.size() - 1));
  for (std::size_t f = 0; f < p.faces.size(); ++f)
    if (p.faces[f].normal == n) return {f, token.back() == '+' ? Side::above : Side::below};
  throw std::runtime_error("no face with normal " + token);
}

TEST(NearTangentCertificateTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t empty = 0, none = 0;
  for (const TableCase& c : read_table("near_tangent_certificate")) {
    SCOPED_TRACE(c.text);
    ASSERT_GE(c.tokens.size(), 5u);
    const Polyhedron p = object(c.tokens[0]);
    const Rational mu = rational_token(c.tokens[1]);
    std::vector<PieceFace> piece;
    for (std::size_t k = 2; k + 1 < c.tokens.size(); ++k) piece.push_back(factor(p, c.tokens[k]));
    const std::optional<DualCertificate> w = near_tangent_certificate(p, mu, piece);
    if (c.tokens.back() == "empty") {
      ++empty;
      ASSERT_TRUE(w.has_value());
      EXPECT_EQ(check_dual_certificate(p, mu, piece, *w), DualCheck::proves_empty);
      EXPECT_EQ(independent_piece_failure(p, mu, piece, PieceStatus::empty, std::nullopt, w->w), std::nullopt);
    } else {
      ASSERT_EQ(c.tokens.back(), "none");
      ++none;
      EXPECT_FALSE(w.has_value());
    }
  }
  EXPECT_GE(empty, 2u);
  EXPECT_GE(none, 4u);
}

}  // namespace
}  // namespace regrasp
