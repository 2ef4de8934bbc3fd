// Constructions of SPEC §3's dual certificates for the algebraic path: with sigma = 0 (the piece lies in
// a plane: no interior) from a face listed on both sides, two faces sharing a vertex or an edge, or a
// tangent plane; with either sign from the outer faceted LPs.
#pragma once
//
// Each candidate is checked by check_dual_certificate before it is returned; nothing else decides.
// Inputs throughout: the polyhedron, mu > 0, a piece (factors in the caller's order, for the w_i).

#include "quadric/certificates/certificate_check.h"
#include "quadric/faceted/faceted_volume.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace regrasp {

// A face on both sides puts the piece in its plane (P+ ∩ P− = F): w = −s N on the first such pair of
// factors, zero elsewhere. Not checked here: its sigma is 0 by construction (the maxima of −N·v and N·v
// over F cancel), and the callers check it with the rest of the piece.
std::optional<DualCertificate> same_face_certificate(const Polyhedron& polyhedron, const std::vector<PieceFace>& piece);

// Two factors of faces sharing a vertex or an edge: w_i = w, w_j = −w with w = ±(N_i + t N_j) (or ±N_j).
// The admissible t form a union of intervals bounded by the roots of the polar-cone quadratics;
// candidates are their rational roots and rational points between the roots (located in doubles: a
// filter only). Returns the first candidate that check_dual_certificate does not reject.
std::optional<DualCertificate> two_face_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                    const std::vector<PieceFace>& piece);

// From the outer faceted pieces of `outer`, facet counts increasing: the LP's Farkas combination
// (dual_certificate.h) when it proves `want` (proves_empty or proves_no_interior); none as soon as an
// outer piece has interior.
std::optional<DualCertificate> outer_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                 const std::vector<FacetedUnionVolumes>& outer, DualCheck want,
                                                 const std::vector<PieceFace>& piece);

// A certificate proving no interior (sigma = 0): same_face_certificate, then two_face_certificate, then
// outer_certificate.
std::optional<DualCertificate> no_interior_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                       const std::vector<FacetedUnionVolumes>& outer,
                                                       const std::vector<PieceFace>& piece);

// A plane T tangent to a surface of face `first` and one of face `second` along a line (the tangent
// pairs of papers/exact-method.md §4.1), given by its normal.
struct TangentPlane {
  std::size_t first, second;
  Vec3q normal;
};

// From the tangent plane of a tangent pair: w = ±normal on a factor of one face, ∓normal on a factor of
// the other, zero elsewhere; the first that proves no interior (T separates the two factors).
std::optional<DualCertificate> tangent_plane_certificate(const Polyhedron& polyhedron, const Rational& mu,
                                                         const std::vector<TangentPlane>& planes,
                                                         const std::vector<PieceFace>& piece);

}  // namespace regrasp
