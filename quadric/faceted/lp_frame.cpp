#include "quadric/faceted/lp_frame.h"

#include <algorithm>

namespace regrasp {

LpFrame lp_frame(const Polyhedron& polyhedron) {
  Vec3q lo = polyhedron.vertices.at(0), hi = lo;
  for (const Vec3q& v : polyhedron.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  LpFrame f;
  f.centre = Rational(1, 2) * (lo + hi);
  const Rational half = Rational(1, 2) * std::max({Rational(hi.x - lo.x), Rational(hi.y - lo.y), Rational(hi.z - lo.z)});
  f.scale = 1;
  while (f.scale < half) f.scale *= 2;
  while (f.scale / 2 >= half && sgn(half) > 0) f.scale /= 2;
  f.scale_d = f.scale.get_d();
  f.centre_d = {f.centre.x.get_d(), f.centre.y.get_d(), f.centre.z.get_d()};
  return f;
}

}  // namespace regrasp
