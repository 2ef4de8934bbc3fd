#include "core/union_volume.h"

#include "core/errors.h"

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
      polygon_(face_polygon(polyhedron, face)),
      filter_(polygon_, mu_) {
  // With H = k_h d h', A = k_a d a_i, T = k_t d t_i (IntegerForm scales k, point denominator d):
  // strip: sign(mu^2 |e|^2 h'^2 - a^2) = sign(kappa H^2 - A^2), kappa = mu^2 |e|^2 k_a^2 / k_h^2;
  // cone:  sign(mu^2 |e|^2 h'^2 - a^2 - |N|^2 t^2) = sign(kappa H^2 - A^2 - lambda T^2),
  //        lambda = |N|^2 k_a^2 / k_t^2; both cleared of denominators.
  const Rational& kh = polygon_.height.scale;
  for (std::size_t i = 0; i < polygon_.corners.size(); ++i) {
    const Rational& ka = polygon_.inward[i].scale;
    const Rational& kt = polygon_.along[i].scale;
    const Rational kappa = mu * mu * polygon_.edge_sq[i] * ka * ka / (kh * kh);
    const Rational lambda = polygon_.normal_sq * ka * ka / (kt * kt);
    const Integer &kn = kappa.get_num(), &kd = kappa.get_den(), &ln = lambda.get_num(), &ld = lambda.get_den();
    weights_.push_back({kn, kd, kn * ld, kd * ld, ln * kd});
  }
}

Location UnionVolume::locate(const Vec3q& x) const {
  const IntegerPoint p = integer_point(x);
  const PlaneRegion region = plane_region(polygon_, p);
  // Over the open polygon dist = 0: inside, also at equality (h = 0 or mu = 0), since a
  // neighbourhood of x still projects into F.
  if (region.kind == PlaneRegion::Kind::interior) return Location::inside;
  const std::size_t i = region.index;
  const CornerWeights& w = weights_[i];
  const Integer h = polygon_.height(p), a = polygon_.inward[i](p);
  int s;
  if (region.kind == PlaneRegion::Kind::edge) {
    s = sgn(Integer(w.strip_h * h * h - w.strip_a * a * a));
  } else {
    const Integer t = polygon_.along[i](p);
    s = sgn(Integer(w.cone_h * h * h - w.cone_a * a * a - w.cone_t * t * t));
  }
  // Equality with pi(x) on or beyond F's rim: moving pi(x) outward leaves U.
  return s > 0 ? Location::inside : s < 0 ? Location::outside : Location::boundary;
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
