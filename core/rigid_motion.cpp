#include "core/rigid_motion.h"

#include "core/make_polyhedron.h"
#include "core/precondition.h"

#include <stdexcept>

namespace regrasp {

Matrix3q quaternion_rotation(const Integer& a, const Integer& b, const Integer& c, const Integer& d) {
  const Integer n = a * a + b * b + c * c + d * d;
  REGRASP_PRECONDITION(n != 0, "the zero quaternion is no rotation");
  auto entry = [&n](const Integer& numerator) {
    Rational q(numerator, n);
    q.canonicalize();
    return q;
  };
  // The standard matrix of v -> q v q* for a unit quaternion, multiplied through by |q|².
  return {Vec3q{entry(a * a + b * b - c * c - d * d), entry(2 * (b * c - a * d)), entry(2 * (b * d + a * c))},
          Vec3q{entry(2 * (b * c + a * d)), entry(a * a - b * b + c * c - d * d), entry(2 * (c * d - a * b))},
          Vec3q{entry(2 * (b * d - a * c)), entry(2 * (c * d + a * b)), entry(a * a - b * b - c * c + d * d)}};
}

Vec3q operator*(const Matrix3q& m, const Vec3q& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }

Matrix3q transpose(const Matrix3q& m) {
  return {Vec3q{m[0].x, m[1].x, m[2].x}, Vec3q{m[0].y, m[1].y, m[2].y}, Vec3q{m[0].z, m[1].z, m[2].z}};
}

Matrix3q operator*(const Matrix3q& a, const Matrix3q& b) {
  const Matrix3q bt = transpose(b);
  Matrix3q product;
  for (std::size_t i = 0; i < 3; ++i) product[i] = bt * a[i];
  return product;
}

Rational determinant(const Matrix3q& m) { return determinant(m[0], m[1], m[2]); }

Vec3q apply(const RigidMotion& motion, const Vec3q& x) { return motion.rotation * x + motion.translation; }

Polyhedron moved(const Polyhedron& polyhedron, const RigidMotion& motion) {
  std::vector<Vec3q> vertices;
  vertices.reserve(polyhedron.vertices.size());
  for (const Vec3q& v : polyhedron.vertices) vertices.push_back(apply(motion, v));
  std::vector<std::vector<std::size_t>> facets;
  for (const Face& face : polyhedron.faces) facets.push_back(face.vertices);
  Polyhedron result = make_polyhedron(std::move(vertices), facets, "moved polyhedron");
  for (std::size_t f = 0; f < result.faces.size(); ++f)
    result.faces[f].source_facets = polyhedron.faces[f].source_facets;
  return result;
}

}  // namespace regrasp
