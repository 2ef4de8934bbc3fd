// The exact decision of one convex piece S = ∩ P_i^{s_i} of the TRUE union volumes (SPEC §3, §5):
// interior, touching or empty, with what proves it. The contract between the deciders and the builders.
#pragma once
//
// A piece is a list of factors (face, side). A face may appear twice, once per side: P+ ∩ P- = F, the
// face polygon, which is how the builder asks whether two pieces of a cell meet on a face (SPEC §4).
// Two paths decide: `fast` (double LPs on faceted pieces propose, exact arithmetic verifies:
// piece_decision.cpp) and `algebraic` (SPEC §5: candidate points, CGAL's algebraic kernel). Whichever
// decides, the decision carries data an independent checker re-verifies (regrasp check;
// papers/exact-method.md).

#include "core/algebraic_point_data.h"
#include "core/polyhedron.h"
#include "core/union_volume.h"
#include "quadric/certificates/certificate_check.h"
#include "quadric/faceted/piece_lp.h"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace regrasp {

enum class DecisionMode {
  fast_then_algebraic,  // the certificate fast path; the algebraic path for what it leaves open
  algebraic_only,       // the algebraic path on every piece (--exact-only: proves it on its own)
};

struct PieceDecision {
  PieceStatus status = PieceStatus::empty;
  PiecePath path = PiecePath::fast;
  // interior: a rational point strictly inside every factor. touching: a rational point in every
  // factor, when one is known (shared polyhedron vertices and edges give them).
  std::optional<Vec3q> point;
  // touching without a rational witness: an algebraic point in every factor.
  std::optional<AlgebraicPointData> algebraic_point;
  // empty: SPEC §3's dual certificate with sigma < 0. touching: one with sigma = 0 (not all w zero),
  // when a rational one exists.
  std::optional<DualCertificate> certificate;
  // touching without a rational dual: two factors whose boundary surfaces pass through
  // algebraic_point, smooth there, with opposite outward normals (their tangent plane separates them).
  std::optional<std::array<std::size_t, 2>> tangency;
};

// Decides pieces of one object at one friction coefficient. decide() is thread-safe.
class PieceDecider {
 public:
  PieceDecider(const Polyhedron& polyhedron, const Rational& mu, DecisionMode mode);
  ~PieceDecider();
  PieceDecision decide(const std::vector<PieceFace>& piece) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrasp
