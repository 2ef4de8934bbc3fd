// The exact algebraic path of SPEC §5 for one convex piece of the TRUE union volumes: candidate points
// (C0–C4 of papers/exact-method.md §2) from CGAL's algebraic kernel, located exactly in every factor.
#pragma once
//
// Complete on its own (DecisionMode::algebraic_only runs it on every piece); PieceDecider calls it for
// what the fast path leaves open. decide() is thread-safe. Also the exact geometry of a focus cell.

#include "core/combos.h"
#include "quadric/decision/piece_decision.h"

#include <array>
#include <memory>

namespace regrasp {

class AlgebraicPieceDecider {
 public:
  AlgebraicPieceDecider(const Polyhedron& polyhedron, const Rational& mu);
  ~AlgebraicPieceDecider();
  PieceDecision decide(const std::vector<PieceFace>& piece) const;
  // The vertices and bounding box of the focus cell of `combo` (papers/exact-method.md §6.5), given the
  // exact status of each of its 16 pieces (pattern bit k set: combo[k] below), as PieceDecider decides
  // them; the non-empty ones only prune. Empty geometry when every piece is empty.
  CellGeometry focus_cell_geometry(const Combo& combo, const std::array<PieceStatus, 16>& pieces) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrasp
