// Convex polyhedral regions holding a boundary patch or curve of a piece, and the exact tests that prune
// algebraic systems with them: a system is solved only where its patches' regions meet an outer piece.
#pragma once
//
// Every false answer is a proof (the outer faceted piece contains the true one, papers/faceted.md §2); a
// true answer only keeps a system to solve. Used by the algebraic decider and the focus cell geometry.

#include "quadric/boundary_patches.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/lp_frame.h"

#include <optional>
#include <utility>
#include <vector>

namespace regrasp {

// ℓ ≥ 0 for an affine quadric ℓ(x) = b·x + c, b ≠ 0, as a primitive-normal half-space; none when b = 0.
std::optional<HalfSpace> halfspace(const Quadric& l);

// A convex region containing a patch or curve: its affine bounds, and its affine surfaces as equalities.
using Region = std::vector<HalfSpace>;

Region patch_region(const Patch& patch);
Region curve_region(const BoundaryCurve& curve);
// Strip k of `b` lies on the irrational plane (x − v)·m = mu|e| h' (h' = s(x − v)·N ≥ 0 on it): its
// region adds the rational planes with |e| replaced by bounds lo ≤ |e| ≤ hi, which makes the LPs selective.
Region strip_region(const PieceBoundary& b, std::size_t k);

// Exactly: no point satisfies every g·x ≥ b (the certified double filter, else the exact LP).
bool disjoint(const std::vector<HalfSpace>& rows, const LpFrame& frame);

// A certified bound beyond the extreme of c·x over the outer piece `rows` (so over the true piece): the
// rows ∩ {c·x ≤ β} are disjoint (proved as in `disjoint`) for the returned β; bisection from `start`, a
// value met there.
Rational outer_bound(const Vec3q& c, const std::vector<HalfSpace>& rows, const Rational& start, const LpFrame& frame);

}  // namespace regrasp
