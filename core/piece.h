// The vocabulary of a convex piece of a focus cell or link (SPEC §3): its factors (a face and a side of
// it), the sign pattern that names a piece among the 2^k of k faces, and the status every decision returns.
#pragma once

#include "core/combos.h"
#include "core/union_volume.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

// The exact classification of a piece, a focus cell or a link (SPEC §3).
enum class PieceStatus { interior, touching, empty };

const char* to_string(PieceStatus status);
std::optional<PieceStatus> parse_piece_status(const std::string& text);
// The status of a union of pieces: interior beats touching beats empty.
PieceStatus strongest(PieceStatus a, PieceStatus b);

// What settled a piece: the decider's fast path (rational certificates) or its algebraic path.
enum class PiecePath { fast, algebraic };

// One factor P_face^side of a piece.
struct PieceFace {
  std::size_t face;
  Side side;
};

// A sign pattern over the k faces of a cell (k = 4) or link (k = 5): bit j set puts face j on its below
// side (P-, h_j <= 0). Pattern p of k faces is the p-th of the 2^k pieces, in the builders' order.
using PiecePattern = std::uint32_t;

inline Side side_of(PiecePattern pattern, std::size_t j) { return (pattern >> j) & 1u ? Side::below : Side::above; }

// The factors of pattern `pattern` over `faces`, in face order.
template <std::size_t K>
std::vector<PieceFace> piece_of(const std::array<std::size_t, K>& faces, PiecePattern pattern) {
  std::vector<PieceFace> piece;
  for (std::size_t j = 0; j < K; ++j) piece.push_back({faces[j], side_of(pattern, j)});
  return piece;
}

// "+-+-": one '+' (above) or '-' (below) per face of the pattern, for k faces.
std::string sides_text(PiecePattern pattern, std::size_t k);

// The pattern over a cell's four faces of a pattern over the five faces of a link holding the cell.
PiecePattern sub_pattern(PiecePattern pattern, const std::array<std::size_t, 5>& link, const Combo& cell);

// The set of the 16 patterns of a cell that put face j on side s, as a bit mask over patterns.
std::uint32_t patterns_with(std::size_t j, Side s);

}  // namespace regrasp
