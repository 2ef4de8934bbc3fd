// Exact predicates on rational quadrics and pairs of them: does a surface hold a line, is it a cylinder
// or a cone about a point, do two surfaces meet in one line only, are their normals opposite at a point.
#pragma once
//
// Used by the algebraic path to skip systems that are positive-dimensional by construction (surfaces
// sharing a face edge or an apex, papers/exact-method.md §4) and to prove a tangency (§6.3). Every
// answer is exact; none solves a system.

#include "quadric/quadric.h"

#include <array>
#include <concepts>

namespace regrasp {

// Q vanishes on the whole line p + t d.
bool contains_line(const Quadric& q, const Vec3q& p, const Vec3q& d);

// Q is invariant under translation along e: A e = 0 and b·e = 0.
bool cylinder_along(const Quadric& q, const Vec3q& e);

// Two vectors spanning the plane orthogonal to d ≠ 0 (a construction; the predicates below use it).
std::array<Vec3q, 2> orthogonal_basis(const Vec3q& d);

// Q1, Q2 restricted to the plane p + s u + t w, when both vanish at p and are there binary forms of
// degree ≤ 2 without constant term (homogeneous, or linear): true iff they have no common zero but
// (0, 0) over C, i.e. no common linear factor (their resultant is non-zero). False for other forms.
bool no_common_zero(const Quadric& q1, const Quadric& q2, const Vec3q& p, const Vec3q& u, const Vec3q& w);

// For two cylinders along the line L = p + t e, both containing L: {Q1 = Q2 = 0} = L exactly iff their
// cross-sections have no common zero but L's point.
bool meet_exactly_in_line(const Quadric& q1, const Quadric& q2, const Vec3q& p, const Vec3q& e);

// Q is a cone (or plane, or plane pair) with vertex v: Q(v + y) is homogeneous in y.
bool homogeneous_about(const Quadric& q, const Vec3q& v);

// The quadrics whose signs at a point x decide opposite_normals: the three components of ∇Q1 × ∇Q2 and
// ∇Q1·∇Q2 (each a quadric in x, the gradients being affine).
std::array<Quadric, 4> normal_products(const Quadric& q1, const Quadric& q2);

// ∇Q1 × ∇Q2 = 0 and ∇Q1·∇Q2 < 0 at the point whose signs `sign_of(q)` gives (rational points through
// sign_at, algebraic ones through AlgebraicPoint::sign, as boundary_patches.h's predicates).
template <class SignOf>
  requires std::invocable<SignOf&, const Quadric&>
bool opposite_normals(const Quadric& q1, const Quadric& q2, SignOf&& sign_of) {
  const std::array<Quadric, 4> p = normal_products(q1, q2);
  for (int i = 0; i < 3; ++i)
    if (sign_of(p[i]) != 0) return false;
  return sign_of(p[3]) < 0;
}

inline bool opposite_normals(const Quadric& q1, const Quadric& q2, const Vec3q& x) {
  return opposite_normals(q1, q2, [&](const Quadric& q) { return sign_at(q, x); });
}

}  // namespace regrasp
