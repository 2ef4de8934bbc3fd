// A plane separating two factors P_a^{s_a}, P_b^{s_b} (SPEC §3's dual certificate with w_b = -w_a):
// proves every piece containing both factors empty, without solving the piece.
#pragma once
//
// Tried directions w_a: the bisector of the two polar-cone axes, -s_a n_a + s_b n_b (rounded to a small
// integer vector; it separates any two faces without a common point whose normals are more than 2 theta
// apart when both are below, papers/exact-graph.md §1), then either axis alone. Each candidate is kept
// only if check_dual_certificate proves the pair empty, so rounding never decides anything.

#include "quadric/certificates/certificate_check.h"

#include <optional>

namespace regrasp {

// Inputs: polyhedron, mu > 0, two factors of different faces. Output: w with (w, -w) proving
// P_a^{s_a} ∩ P_b^{s_b} empty, if a tried direction does.
std::optional<Vec3q> separating_direction(const Polyhedron& polyhedron, const Rational& mu, PieceFace a, PieceFace b);

}  // namespace regrasp
