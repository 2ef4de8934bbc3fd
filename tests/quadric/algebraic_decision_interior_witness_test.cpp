// The algebraic path's interior witness when the candidates in S lie on one flat side of S: the piece
// {6+, 9-, 15+, 22+} of random-42 at mu = 1/10, whose only candidates are two vertices on a strip plane of
// face 9 (papers/exact-graph.md §7). Interior is known independently: the fast path's rational point,
// checked here by UnionVolume::locate. The algebraic path alone must then prove interior too. Then the
// inner faceted ladder, the algebraic path's last resort for an interior point, on its own.
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "core/union_volume.h"
#include "quadric/certificates/inner_interior_point.h"
#include "quadric/decision/piece_decision.h"

#include "tests/support/piece_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

bool strictly_inside_all(const Polyhedron& p, const Rational& mu, const std::vector<PieceFace>& piece,
                         const Vec3q& x) {
  for (const PieceFace& f : piece)
    if (UnionVolume(p, f.face, mu).locate(x, f.side) != Location::inside) return false;
  return true;
}

TEST(AlgebraicInteriorWitness, CandidatesOnOneFlatSideOfThePiece) {
  const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/random-42.off");
  const Rational mu(1, 10);
  const std::vector<PieceFace> piece{{6, Side::above}, {9, Side::below}, {15, Side::above}, {22, Side::above}};

  const PieceDecision fast = PieceDecider(p, mu, DecisionMode::fast_then_algebraic).decide(piece);
  ASSERT_EQ(fast.status, PieceStatus::interior);
  ASSERT_TRUE(fast.point.has_value());
  ASSERT_TRUE(strictly_inside_all(p, mu, piece, *fast.point));  // the independent proof of interior

  const PieceDecision exact = PieceDecider(p, mu, DecisionMode::algebraic_only).decide(piece);
  EXPECT_EQ(exact.status, PieceStatus::interior);
  EXPECT_EQ(exact.path, PiecePath::algebraic);
  ASSERT_TRUE(exact.point.has_value());
  EXPECT_TRUE(strictly_inside_all(p, mu, piece, *exact.point));

  const auto inner = inner_interior_point(p, mu, piece);  // the ladder needs no spanning candidates
  ASSERT_TRUE(inner.has_value());
  EXPECT_TRUE(strictly_inside_all(p, mu, piece, inner->point));
}

// The inner faceted ladder alone (quadric/certificates/inner_interior_point.h) on cell and link pieces whose status the
// fast path proved with exact certificates: a point strictly inside every factor (UnionVolume::locate,
// again here) on interior pieces, nothing on touching and empty ones. Those are tried up to ring 64 only
// (inner ⊆ true holds at every ring; the full ladder costs ~1 s a piece, bench_inner_interior_point).
TEST(InnerInteriorPoint, StrictlyInsideOnInteriorPiecesAndNothingElsewhere) {
  struct Case {
    const char* object;
    Rational mu;
  };
  int touching = 0, empty = 0;
  for (const Case& c : {Case{"paper-a-14.off", Rational(1, 5)}, Case{"truncated-octahedron.off", Rational(1, 5)},
                        Case{"random-42.off", Rational(1, 10)}}) {
    const Polyhedron p = regrasp::testing::bundled_object(c.object);
    const PieceDecider fast(p, c.mu, DecisionMode::fast_then_algebraic);
    const auto combos = enumerate_combos(face_normals(p), c.mu);
    ASSERT_FALSE(combos.empty());
    // Cell pieces of spread-out combos; link pieces: the first combo's all-above piece with a fifth face
    // on either side, or with one of its faces also below (P+ ∩ P- = F: touching or empty).
    std::vector<std::vector<PieceFace>> pieces;
    const Combo& first = combos.front();
    for (std::size_t e = 0; e < p.faces.size(); e += 5)
      for (Side s : {Side::above, Side::below}) {
        auto piece = regrasp::testing::combo_piece(first, 0);
        piece.push_back({std::find(first.begin(), first.end(), e) == first.end() ? e : first[0], s});
        pieces.push_back(piece);
      }
    for (std::size_t k = 0; k < combos.size(); k += combos.size() / 40 + 1)
      for (unsigned pattern = 0; pattern < 16; ++pattern) pieces.push_back(regrasp::testing::combo_piece(combos[k], pattern));

    int interior = 0, other = 0, five = 0;
    for (const auto& piece : pieces) {
      if (interior == 6 && other == 4) break;
      const PieceDecision d = fast.decide(piece);
      if (d.path != PiecePath::fast) continue;
      const bool is_interior = d.status == PieceStatus::interior;
      if (is_interior ? interior >= 6 : other >= 4) continue;
      ++(is_interior ? interior : other);
      five += piece.size() == 5;
      touching += d.status == PieceStatus::touching;
      empty += d.status == PieceStatus::empty;
      SCOPED_TRACE(::testing::Message() << c.object << ", " << piece.size() << " factors, first face " << piece[0].face
                                        << ", status " << static_cast<int>(d.status));
      const auto x = inner_interior_point(p, c.mu, piece, is_interior ? kInnerLadderCap : 64);
      ASSERT_EQ(x.has_value(), is_interior);
      if (x) {
        EXPECT_TRUE(strictly_inside_all(p, c.mu, piece, x->point));
      }
    }
    EXPECT_EQ(interior, 6) << c.object;
    EXPECT_EQ(other, 4) << c.object;
    EXPECT_GE(five, 1) << c.object;
  }
  EXPECT_GE(touching, 1);
  EXPECT_GE(empty, 1);
}

}  // namespace
