// The piece vocabulary (core/piece.h): statuses, sign patterns and the helpers that encode them, against
// facts that follow from the definitions (bit j of a pattern set <=> face j on its below side).
#include "core/piece.h"

#include <gtest/gtest.h>

#include <bitset>

using namespace regrasp;

TEST(PieceStatus, NamesRoundTripAndNothingElseParses) {
  for (PieceStatus s : {PieceStatus::interior, PieceStatus::touching, PieceStatus::empty})
    EXPECT_EQ(parse_piece_status(to_string(s)), s);
  EXPECT_FALSE(parse_piece_status("Interior"));
  EXPECT_FALSE(parse_piece_status(""));
}

TEST(PieceStatus, StrongestIsTheOrderInteriorTouchingEmpty) {
  const PieceStatus order[] = {PieceStatus::empty, PieceStatus::touching, PieceStatus::interior};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_EQ(strongest(order[a], order[b]), order[std::max(a, b)]);
}

TEST(PiecePattern, SidesTextAndPieceOfReadTheBitsInFaceOrder) {
  EXPECT_EQ(sides_text(0b0000, 4), "++++");
  EXPECT_EQ(sides_text(0b0101, 4), "-+-+");
  EXPECT_EQ(sides_text(0b10000, 5), "++++-");
  const std::vector<PieceFace> piece = piece_of(std::array<std::size_t, 4>{3, 7, 8, 11}, 0b0110);
  ASSERT_EQ(piece.size(), 4u);
  const std::size_t faces[] = {3, 7, 8, 11};
  const Side sides[] = {Side::above, Side::below, Side::below, Side::above};
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(piece[j].face, faces[j]);
    EXPECT_EQ(piece[j].side, sides[j]);
  }
}

// A link's five faces hold each of its cells' four: the cell's pattern keeps the sides of its own faces.
TEST(PiecePattern, SubPatternKeepsTheSidesOfTheCellsFaces) {
  const std::array<std::size_t, 5> link{1, 4, 6, 9, 12};
  const Combo cell{1, 6, 9, 12};  // every face of the link but 4 (link slot 1)
  for (PiecePattern p = 0; p < 32; ++p) {
    const PiecePattern q = sub_pattern(p, link, cell);
    for (std::size_t j = 0; j < 4; ++j) {
      const std::size_t slot = j == 0 ? 0 : j + 1;
      EXPECT_EQ(side_of(q, j), side_of(p, slot)) << "pattern " << p << ", cell slot " << j;
    }
  }
}

TEST(PiecePattern, PatternsWithFaceOnASideAreHalfOfThemAndDisjoint) {
  for (std::size_t j = 0; j < 4; ++j) {
    const std::uint32_t below = patterns_with(j, Side::below), above = patterns_with(j, Side::above);
    EXPECT_EQ(std::bitset<32>(below).count(), 8u);
    EXPECT_EQ(below & above, 0u);
    EXPECT_EQ(below | above, 0xffffu);
    for (PiecePattern p = 0; p < 16; ++p) EXPECT_EQ((below >> p) & 1u, (p >> j) & 1u);
  }
}
