// The exact geometry of a focus cell C = U_a ∩ U_b ∩ U_c ∩ U_d (papers/exact-method.md §6.5): its vertices
// as algebraic points and a certified bounding box, for `--geometry`.
#pragma once
//
// The focus cell is the paper's central object, and this is its home: the cell as one set, its boundary
// patches the strips and cone sectors of every P_f^±, each system of their surfaces solved once, with the
// exact statuses of its 16 pieces (PieceDecider's) only pruning. geometry() is thread-safe.

#include "core/algebraic_point_data.h"
#include "core/combos.h"
#include "core/piece.h"
#include "core/polyhedron.h"

#include <array>
#include <memory>

namespace regrasp {

class FocusCellGeometry {
 public:
  FocusCellGeometry(const Polyhedron& polyhedron, const Rational& mu);
  ~FocusCellGeometry();
  // The vertices and bounding box of the focus cell of `combo`, given the exact status of each of its 16
  // pieces (pattern bit k set: combo[k] below, core/piece.h). Empty geometry when every piece is empty.
  CellGeometry geometry(const Combo& combo, const std::array<PieceStatus, 16>& pieces) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrasp
