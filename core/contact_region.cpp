#include "core/contact_region.h"

namespace regrasp {

bool in_contact_region(const UnionVolume& u, const Vec3q& x, const Vec3q& p) {
  const FacePolygon& f = u.polygon();
  if (sgn(scaled_height(f, p)) != 0) return false;
  for (std::size_t i = 0; i < f.corners.size(); ++i)
    if (dot(f.inward[i], p) < f.inward_offset[i]) return false;
  const Rational h = scaled_height(f, x);
  return squared_length(p - x) * f.normal_sq <= (1 + u.mu() * u.mu()) * h * h;
}

Vec3q nearest_contact_point(const UnionVolume& u, const Vec3q& x) {
  return nearest_point(u.polygon(), x, plane_region(u.polygon(), x));
}

}  // namespace regrasp
