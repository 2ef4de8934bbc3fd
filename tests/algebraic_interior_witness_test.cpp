// The algebraic path's interior witness when the candidates in S lie on one flat side of S: the piece
// {6+, 9-, 15+, 22+} of random-42 at mu = 1/10, whose only candidates are two vertices on a strip plane of
// face 9 (papers/exact-graph.md §7). Interior is known independently: the fast path's rational point,
// checked here by UnionVolume::locate. The algebraic path alone must then prove interior too.
#include "core/read_polyhedron.h"
#include "core/union_volume.h"
#include "quadric/piece_decision.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(exact.path, DecisionPath::algebraic);
  ASSERT_TRUE(exact.point.has_value());
  EXPECT_TRUE(strictly_inside_all(p, mu, piece, *exact.point));
}

}  // namespace
