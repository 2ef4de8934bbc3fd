// The exact algebraic path of SPEC §5 for one convex piece of the TRUE union volumes: candidate points
// (C0–C4 of papers/exact-method.md §2) from CGAL's algebraic kernel, located exactly in every factor.
#pragma once
//
// Complete on its own (DecisionMode::algebraic_only runs it on every piece); PieceDecider calls it for
// what the fast path leaves open. decide() is thread-safe. The focus cell's geometry, which shares its
// context: cell_geometry.h.

#include "quadric/decision/piece_decision.h"

#include <memory>

namespace regrasp {

class AlgebraicPieceDecider {
 public:
  AlgebraicPieceDecider(const Polyhedron& polyhedron, const Rational& mu);
  ~AlgebraicPieceDecider();
  PieceDecision decide(const std::vector<PieceFace>& piece) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrasp
