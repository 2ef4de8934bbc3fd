// Two quadric surfaces tangent along a whole line through a cone apex (two vertex cones of one
// half-angle, or a cone and one plane of an edge strip's pair): the line, and the pencil's plane pair.
#pragma once
//
// Along such a line L the critical system {Q1 = Q2 = det(c, ∇Q1, ∇Q2) = 0} contains L for every c, so
// the decider treats L as a stratum of its own (papers/exact-method.md §4.1). The pencil has the member
// q_o − λ q_r = ℓ_T·ℓ_Π (o, r the two surfaces): ℓ_T the common tangent plane along L, ℓ_Π a plane or a
// constant, so {Q1 = Q2 = 0} = L ∪ ({ℓ_Π = 0} ∩ {q_r = 0}) — L counted twice and a conic in Π.
// Inputs: q1, q2, the points to try as the apex (a point where one surface is a cone: zero with zero
// gradient) — the corners of the two faces. Output: the line and decomposition, or nullopt.

#include "core/rational.h"
#include "core/vec3.h"
#include "quadric/quadric.h"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace regrasp {

struct TangentLine {
  Vec3q point, direction;   // L = point + t·direction; point is the apex
  Quadric tangent_plane;    // ℓ_T, zero on L, its normal parallel to ∇q1 and ∇q2 along L
  std::size_t residual;     // r: 0 for q1, 1 for q2
  Rational lambda;          // q_o − λ q_r = ℓ_T·ℓ_Π, o = 1 − r (exact: checked coefficient by coefficient)
  std::optional<Quadric> residual_plane;  // ℓ_Π when not constant; none: {q1 = q2 = 0} = L
};

// The line where q1 and q2 are tangent, through one of `apexes`, with the decomposition above.
std::optional<TangentLine> tangent_line(const Quadric& q1, const Quadric& q2, const std::vector<Vec3q>& apexes);

// The line {ℓ1 = 0} ∩ {ℓ2 = 0} of two affine quadrics, as (point, direction); none when parallel.
std::optional<std::pair<Vec3q, Vec3q>> plane_intersection(const Quadric& l1, const Quadric& l2);

}  // namespace regrasp
