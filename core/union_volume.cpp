#include "core/union_volume.h"

#include "core/input_error.h"

namespace regrasp {
namespace {

const Rational& checked_mu(const Rational& mu) {
  if (sgn(mu) < 0) throw InputError("union volume: mu = " + to_string(mu) + " is negative");
  return mu;
}

}  // namespace

UnionVolume::UnionVolume(const Polyhedron& polyhedron, std::size_t face, const Rational& mu)
    : face_(face),
      mu_(checked_mu(mu)),
      mu_sq_(mu * mu),
      polygon_(face_polygon(polyhedron, face)),
      filter_(polygon_, mu_) {}

Location UnionVolume::locate(const Vec3q& x) const {
  const Rational h = scaled_height(polygon_, x);
  const PlaneRegion region = plane_region(polygon_, x);
  const int s = sgn(Rational(mu_sq_ * h * h - scaled_squared_distance(polygon_, x, region)));
  if (s != 0) return s > 0 ? Location::inside : Location::outside;
  // Equality. Over the open polygon (dist = 0, so h = 0 or mu = 0) a neighbourhood of x still
  // projects into F: inside. Elsewhere pi(x) is on or beyond F's rim and moving it outward leaves U.
  return region.kind == PlaneRegion::Kind::interior ? Location::inside : Location::boundary;
}

Location UnionVolume::locate(const Vec3q& x, Side side) const {
  const int s = sgn(scaled_height(polygon_, x)) * static_cast<int>(side);
  if (s < 0) return Location::outside;
  if (s > 0) return locate(x);  // the open half-space is a neighbourhood of x: P± agrees with U there
  // On the plane P± is F, and every point of F has points of the other side arbitrarily close.
  return locate(x) == Location::outside ? Location::outside : Location::boundary;
}

bool UnionVolume::contains_exactly(const Vec3d& x) const {
  return locate(Vec3q{rational_from_double(x.x), rational_from_double(x.y), rational_from_double(x.z)}) !=
         Location::outside;
}

}  // namespace regrasp
