// SPEC §3's certificate that a piece is empty from one plane through a near-tangency of two factors:
// w on (or just inside) the boundary of one factor's polar cone, aimed at a corner or an edge of the other.
#pragma once
//
// Where two factors' cones are almost tangent (papers/exact-method.md §4.1: a tangent line moved apart by
// a tiny gap), the separating plane is a tangent plane of one cone, in the azimuth of the other factor's
// nearest corner (or of an edge's outward normal, a strip plane): w_i = h − t s_i N_i with h ⊥ N_i that
// azimuth and t ≥ mu|h|/|N_i| (exact when rational, else rounded up by 2^-64), w_j = −w_i, zero elsewhere.
// The outer faceted LPs cannot find it when the gap is below their faceting error. Every candidate is
// checked by check_dual_certificate; nothing else decides.
// Inputs: polyhedron, mu > 0, a piece. Output: a certificate that proves it empty, if one candidate does.

#include "quadric/certificates/certificate_check.h"

#include <optional>
#include <vector>

namespace regrasp {

std::optional<DualCertificate> near_tangent_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                        const std::vector<PieceFace>& piece);

}  // namespace regrasp
