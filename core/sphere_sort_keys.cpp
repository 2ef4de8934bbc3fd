#include "core/sphere_sort_keys.h"

namespace regrasp {

Rational polar_key(const Vec3q& v) {
  Rational k = v.z * v.z / squared_length(v);
  return v.z > 0 ? Rational(-k) : k;
}

// Quadrant number plus a ratio in [0, 1) that increases with the angle inside the quadrant:
// the key is 0, 1, 2, 3 at alpha = 0, pi/2, pi, 3 pi/2.
Rational azimuth_key(const Vec3q& v) {
  const Rational& x = v.x;
  const Rational& y = v.y;
  if (x == 0 && y == 0) return 0;
  if (y >= 0) return x > 0 ? Rational(y / (x + y)) : Rational(1 - x / (y - x));
  return x < 0 ? Rational(2 + y / (x + y)) : Rational(3 + x / (x - y));
}

}  // namespace regrasp
