// The exact switching graph (SPEC §3–§4, `regrasp graph --method exact`): every combo's focus cell and
// every candidate link decided exactly piece by piece (PieceDecider), with components and witnesses.
//
// A cell is interior if one of its 16 pieces is, touching if one is non-empty and none interior, else
// empty; its components come from the face-polygon pieces between pieces one sign apart. A candidate link
// (two accepted cells sharing three faces) is settled by a known interior point of a cell on four of its
// five faces inside the remaining union volume, else over its 32 pieces, skipping those with an empty
// four-face sub-piece. Pieces with two factors separated by a plane are empty without a decision.
// Method, proofs and stats: papers/exact-graph.md; keys: papers/switching-graph-format.md.
#pragma once

#include "core/combos.h"
#include "core/polyhedron.h"
#include "core/progress.h"
#include "graph/switching_graph.h"
#include "quadric/decision/piece_decision.h"

#include <vector>

namespace regrasp {

struct ExactOptions {
  DecisionMode mode = DecisionMode::fast_then_algebraic;
  bool include_touching = false;  // touching cells make link candidates too
  bool certificates = false;      // fill Cell::pieces and Link::pieces (PieceCertificate)
  bool geometry = false;          // fill Cell::geometry of every non-empty cell
  Progress* progress = nullptr;   // restarted for each phase (cells, geometry, links), advanced per item
};

// Inputs: polyhedron, mu > 0, its combos (sorted, as enumerate_combos returns them), options.
// Output: a cell for every combo (status, components, witness: an interior piece's point, strictly
// inside all four union volumes; for touching a rational point of the cell when one is known) and a link
// for every candidate (status, witness likewise for five faces); method "exact" with parameters mode,
// include_touching, certificates, geometry; stats and timing (cells, links). The object is left to the
// caller. Run in parallel (TBB); the graph does not depend on the thread count.
SwitchingGraph build_exact(const Polyhedron& polyhedron, const Rational& mu, std::vector<Combo> combos,
                           const ExactOptions& options);

// The record of one piece decision for the graph file: `sides` one '+'/'-' per face, in face order.
PieceCertificate piece_certificate(const PieceDecision& decision, std::string sides);

}  // namespace regrasp
