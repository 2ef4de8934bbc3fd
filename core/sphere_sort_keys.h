// Exact rational surrogates of a direction's angles (paper Fig. 5: beta from +z, alpha the azimuth),
// strictly monotone in them, so sorting and boxing by the keys is sorting and boxing by the angles.
#pragma once

#include "core/vec3.h"

namespace regrasp {

// -sign(z) z^2 / |v|^2 in [-1, 1]: strictly increasing with beta in [0, pi] (v != 0).
Rational polar_key(const Vec3q& v);

// The "diamond angle" of (x, y) in [0, 4): strictly increasing with alpha in [0, 2 pi).
// Directions on the z-axis have no azimuth; they get 0.
Rational azimuth_key(const Vec3q& v);

}  // namespace regrasp
