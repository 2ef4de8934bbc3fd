// The algebraic piece decision against independently known answers: the truncated octahedron (every
// all-above piece holds the centre; the fast path's exact certificates where it settles a piece).
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "core/union_volume.h"
#include "quadric/algebraic_decision.h"
#include "quadric/certificate_search.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {
using namespace regrasp;

Polyhedron object(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

std::vector<PieceFace> piece_of(const Combo& c, int pattern) {
  std::vector<PieceFace> piece;
  for (int i = 0; i < 4; ++i) piece.push_back({c[i], (pattern >> i & 1) ? Side::below : Side::above});
  return piece;
}

bool strictly_inside(const std::vector<UnionVolume>& volumes, const std::vector<PieceFace>& piece, const Vec3q& x) {
  for (const PieceFace& f : piece)
    if (volumes[f.face].locate(x, f.side) != Location::inside) return false;
  return true;
}

bool in_piece(const std::vector<UnionVolume>& volumes, const std::vector<PieceFace>& piece, const Vec3q& x) {
  for (const PieceFace& f : piece)
    if (volumes[f.face].locate(x, f.side) == Location::outside) return false;
  return true;
}

// Where the certificate fast path settles a piece (exactly verified), the algebraic path agrees, and its
// own certificates check.
TEST(AlgebraicDecision, AgreesWithTheFastPathOnTheTruncatedOctahedron) {
  const Polyhedron p = object("truncated-octahedron.off");
  const Rational mu(1, 5);
  const AlgebraicPieceDecider decider(p, mu);
  std::vector<UnionVolume> volumes;
  for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
  const FacetedLadder ladder(p, mu, {8, 16, 32, 64});
  const auto combos = enumerate_combos(face_normals(p), mu);
  ASSERT_GE(combos.size(), 2u);
  for (const Combo& c : {combos.front(), combos.back()})
    for (int pattern = 0; pattern < 16; ++pattern) {
      const auto piece = piece_of(c, pattern);
      SCOPED_TRACE(::testing::Message() << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << " pattern " << pattern);
      const PieceDecision d = decider.decide(piece);
      EXPECT_EQ(d.path, DecisionPath::algebraic);
      const PieceVerdict v = certify_piece(p, mu, volumes, ladder, piece);
      if (v.kind == PieceVerdict::Kind::interior) {
        EXPECT_EQ(d.status, PieceStatus::interior);
      }
      if (v.kind == PieceVerdict::Kind::empty) {
        EXPECT_EQ(d.status, PieceStatus::empty);
      }
      if (d.status == PieceStatus::interior) {
        ASSERT_TRUE(d.point);
        EXPECT_TRUE(strictly_inside(volumes, piece, *d.point));
      }
      if (d.status == PieceStatus::empty && d.certificate) {
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_empty);
      }
      if (d.status == PieceStatus::touching) {
        EXPECT_TRUE(d.point || d.algebraic_point);
        if (d.point) {
          EXPECT_TRUE(in_piece(volumes, piece, *d.point));
        }
        if (d.certificate) {
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
      }
      }
    }
}

}  // namespace
