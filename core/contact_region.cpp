#include "core/contact_region.h"

namespace regrasp {

bool in_contact_region(const UnionVolume& u, const Vec3q& x, const Vec3q& p) {
  const FacePolygon& f = u.polygon();
  const IntegerPoint q = integer_point(p);
  if (sgn(f.height(q)) != 0) return false;
  for (const IntegerForm& a : f.inward)
    if (sgn(a(q)) < 0) return false;
  const Rational h = scaled_height(f, x);
  return squared_length(p - x) * f.normal_sq <= (1 + u.mu() * u.mu()) * h * h;
}

Vec3q nearest_contact_point(const UnionVolume& u, const Vec3q& x) {
  return nearest_point(u.polygon(), x, plane_region(u.polygon(), integer_point(x)));
}

}  // namespace regrasp
