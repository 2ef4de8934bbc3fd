// A rational plane pair in the pencil of two quadrics: their common curve as plane sections of one of
// them, {q1 = q2 = 0} = ∪_k ({ℓ_k = 0} ∩ {q_r = 0}) (papers/exact-method.md §6.5).
#pragma once
//
// A member μ q1 − λ q2 of rank ≤ 2 (its 4×4 matrix; det(M1 − λ M2) is a quartic in λ) that splits over Q
// into two real planes ℓ1·ℓ2 (or a double plane ℓ²) gives the split, with r the other surface of the pair
// (on {ℓ_k = 0} the member vanishes, so q1 = 0 ⟺ q2 = 0 there). This is how two congruent cones mirrored
// in a plane meet (symmetric objects): in the mirror plane and in a second plane.
// Inputs: two quadrics. Output: the planes (affine, non-constant: a constant factor is the plane at
// infinity) and r, or nullopt when no member of the pencil splits into rational real planes.

#include "quadric/quadric.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace regrasp {

struct PencilSplit {
  std::optional<Rational> lambda;  // the member q1 − λ q2; none: the member q2 itself (residual q1)
  std::vector<Quadric> planes;     // ℓ_k, affine and non-constant, pairwise distinct; at most two
  std::size_t residual;            // r: 0 for q1, 1 for q2
};

std::optional<PencilSplit> pencil_split(const Quadric& q1, const Quadric& q2);

// ℓ1·ℓ2 = q exactly, ℓ1, ℓ2 real rational affine functions (possibly constant): the factors of a quadric
// of rank ≤ 2 (as a 4×4 matrix) that is a product of real planes over Q; nullopt otherwise.
std::optional<std::array<Quadric, 2>> split_planes(const Quadric& q);

}  // namespace regrasp
