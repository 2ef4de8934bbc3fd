// Exact rigid motions x -> R x + t with rational R (from a Pythagorean quaternion) and rational t,
// applied to points and to whole polyhedra; the invariance tests of every module rely on them.
#pragma once

#include "core/polyhedron.h"

#include <array>

namespace regrasp {

// R as three rows; for a rotation R Rᵀ = I and det R = 1 hold exactly.
using Matrix3q = std::array<Vec3q, 3>;

struct RigidMotion {
  Matrix3q rotation{Vec3q{1, 0, 0}, Vec3q{0, 1, 0}, Vec3q{0, 0, 1}};
  Vec3q translation{};
};

// The rotation of the quaternion q = a + bi + cj + dk, scaled by 1/|q|²: every integer quaternion
// gives an exactly orthogonal rational matrix with determinant 1 (and every rational rotation
// arises so). Precondition: q != 0 (PreconditionError).
Matrix3q quaternion_rotation(const Integer& a, const Integer& b, const Integer& c, const Integer& d);

Vec3q operator*(const Matrix3q& m, const Vec3q& v);
Matrix3q transpose(const Matrix3q& m);
Matrix3q operator*(const Matrix3q& a, const Matrix3q& b);
Rational determinant(const Matrix3q& m);

// R x + t.
Vec3q apply(const RigidMotion& motion, const Vec3q& x);

// The moved polyhedron: vertices moved, faces in the same order with the same vertex lists
// (R preserves orientation, so they stay CCW seen from outside), normals rebuilt by
// make_polyhedron as primitive integer vectors (so n' is a positive multiple of R n).
// `source_facets` is carried over.
Polyhedron moved(const Polyhedron& polyhedron, const RigidMotion& motion);

}  // namespace regrasp
