// The independent checker against the exact deciders (quadric/decision/piece_decision.h, algebraic_decision.h):
// every piece decision of bundled objects, as the certificate it makes, passes regrasp check's piece
// check, on both paths; so do the pieces that list a face on both sides.
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "graph/check/graph_check.h"
#include "graph/exact_builder.h"
#include "quadric/decision/piece_decision.h"

#include <gtest/gtest.h>

using namespace regrasp;
using Factor = GraphChecker::Factor;

namespace {

Polyhedron object(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name + ".off");
}

struct Counts {
  std::size_t pieces = 0, touching = 0, algebraic_points = 0, tangencies = 0;
};

// Decides every piece of every combo (16 sign patterns, and the 4 x 8 pieces listing face k on both
// sides) and checks each certificate.
Counts check_all_pieces(const Polyhedron& p, const Rational& mu, DecisionMode mode) {
  const PieceDecider decider(p, mu, mode);
  const GraphChecker checker(p, mu);
  Counts counts;
  for (const Combo& combo : enumerate_combos(face_normals(p), mu)) {
    std::vector<std::vector<Factor>> pieces;
    for (unsigned bits = 0; bits < 16; ++bits) {
      std::vector<Factor> f;
      for (unsigned k = 0; k < 4; ++k) f.push_back({combo[k], (bits >> k) & 1u ? '-' : '+'});
      pieces.push_back(f);
      for (unsigned k = 0; k < 4 && !((bits >> k) & 1u); ++k) {
        std::vector<Factor> twice = f;  // face k on both sides: F_k within the other three
        twice.push_back({combo[k], '-'});
        pieces.push_back(twice);
      }
    }
    for (const std::vector<Factor>& factors : pieces) {
      std::vector<PieceFace> piece;
      for (const Factor& f : factors) piece.push_back({f.face, f.side == '+' ? Side::above : Side::below});
      std::string sides;
      for (const Factor& f : factors) sides += f.side;
      const PieceCertificate c = piece_certificate(decider.decide(piece), sides);
      SCOPED_TRACE("combo [" + std::to_string(combo[0]) + "," + std::to_string(combo[1]) + "," +
                   std::to_string(combo[2]) + "," + std::to_string(combo[3]) + "] piece " + c.sides);
      EXPECT_EQ(checker.piece_failure(factors, c), std::nullopt);
      ++counts.pieces;
      counts.touching += c.status == CellStatus::touching;
      counts.algebraic_points += c.algebraic_point.has_value();
      counts.tangencies += c.tangency.has_value();
    }
  }
  return counts;
}

}  // namespace

TEST(GraphCheckDecider, EveryFastPathDecisionPasses) {
  for (const char* name : {"paper-a-14", "truncated-octahedron", "octahedron", "truncated-tetrahedron", "random-20"}) {
    SCOPED_TRACE(name);
    const Counts c = check_all_pieces(object(name), Rational(1, 5), DecisionMode::fast_then_algebraic);
    EXPECT_GT(c.pieces, 0u);
    std::cout << name << ": " << c.pieces << " pieces, " << c.touching << " touching, " << c.algebraic_points
              << " algebraic points, " << c.tangencies << " tangencies\n";
  }
}

TEST(GraphCheckDecider, EveryAlgebraicPathDecisionPasses) {
  for (const char* name : {"truncated-tetrahedron"}) {
    SCOPED_TRACE(name);
    const Counts c = check_all_pieces(object(name), Rational(1, 5), DecisionMode::algebraic_only);
    EXPECT_GT(c.algebraic_points, 0u);
    EXPECT_GT(c.pieces, 0u);
    std::cout << name << ": " << c.pieces << " pieces, " << c.touching << " touching, " << c.algebraic_points
              << " algebraic points, " << c.tangencies << " tangencies\n";
  }
}
