#include "core/piece.h"

#include <algorithm>

namespace regrasp {

const char* to_string(PieceStatus status) {
  switch (status) {
    case PieceStatus::interior: return "interior";
    case PieceStatus::touching: return "touching";
    case PieceStatus::empty: return "empty";
  }
  return "?";
}

std::optional<PieceStatus> parse_piece_status(const std::string& text) {
  for (PieceStatus s : {PieceStatus::interior, PieceStatus::touching, PieceStatus::empty})
    if (text == to_string(s)) return s;
  return std::nullopt;
}

PieceStatus strongest(PieceStatus a, PieceStatus b) {
  auto rank = [](PieceStatus s) { return s == PieceStatus::interior ? 2 : s == PieceStatus::touching ? 1 : 0; };
  return rank(a) >= rank(b) ? a : b;
}

std::string sides_text(PiecePattern pattern, std::size_t k) {
  std::string sides;
  for (std::size_t j = 0; j < k; ++j) sides += side_of(pattern, j) == Side::above ? '+' : '-';
  return sides;
}

PiecePattern sub_pattern(PiecePattern pattern, const std::array<std::size_t, 5>& link, const Combo& cell) {
  PiecePattern out = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    const std::size_t at = std::find(link.begin(), link.end(), cell[j]) - link.begin();
    out |= ((pattern >> at) & 1u) << j;
  }
  return out;
}

std::uint32_t patterns_with(std::size_t j, Side s) {
  std::uint32_t mask = 0;
  for (PiecePattern p = 0; p < 16; ++p)
    if (side_of(p, j) == s) mask |= std::uint32_t{1} << p;
  return mask;
}

}  // namespace regrasp
