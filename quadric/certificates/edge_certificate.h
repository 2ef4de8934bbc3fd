// SPEC §3's no-interior certificate for a piece two of whose faces share a polyhedron edge e: w on one
// factor, -w on the other, zero elsewhere, with w orthogonal to e and both maxima attained on e (sigma = 0).
#pragma once
//
// For touching pieces that meet along e where the faceted LPs cannot separate them (their outer pieces
// overlap, e.g. a strip plane of one factor containing the other's boundary ray: an exact tangency).
// Candidates, each checked by check_dual_certificate: ±N of either face; when |e| is rational, the
// polar-cone boundary directions mu|e| N ± N x e; and the middle of the admissible arc of directions,
// computed in doubles and rounded. Derivation: papers/exact-method.md, "The fast path".

#include "quadric/certificates/certificate_check.h"

#include <optional>
#include <vector>

namespace regrasp {

// A certificate for `piece` that check_dual_certificate calls proves_no_interior, or nullopt.
std::optional<DualCertificate> edge_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                const std::vector<PieceFace>& piece);

}  // namespace regrasp
