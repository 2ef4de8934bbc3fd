// Decides an intersection of faceted volumes S = ∩ V_i exactly with one linear program (CGAL's QP
// solver, integer input, exact arithmetic): maximise t subject to g·x - t |g|_1 >= b for every
// half-space g·x >= b of every V_i, and t <= 1 (papers/faceted.md §3).
//
// t* > 0: the optimal x is strictly inside every V_i (interior); t* = 0: S is non-empty without
// interior (touching); t* < 0: S is empty. The LP's dual gives the multipliers y >= 0 of a Farkas
// combination: sum y g = 0 and sum y b = -t* (when t* < 1).
#pragma once

#include "core/piece.h"
#include "quadric/faceted/faceted_volume.h"

#include <vector>

namespace regrasp {

struct PieceSolution {
  PieceStatus status = PieceStatus::empty;
  Rational t;                                   // the optimum t*
  Vec3q point;                                  // the optimal x: inside (t* > 0) or on (t* = 0) S; else arbitrary
  std::vector<std::vector<Rational>> multipliers;  // y per volume, per half-space (valid when t* < 1)
};

// Inputs: at least one volume (pointers stay owned by the caller).
PieceSolution solve_piece(const std::vector<const FacetedVolume*>& volumes);

}  // namespace regrasp
