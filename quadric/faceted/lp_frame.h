// The coordinates of the double piece LP: x = centre + scale x', which put the object in [-1, 1]^3, so
// that the LP's fixed tolerances are relative to the object's size.
#pragma once

#include "core/polyhedron.h"
#include "quadric/faceted/double_piece_lp.h"

#include <vector>

namespace regrasp {

struct LpFrame {
  Vec3q centre;    // the middle of the vertices' bounding box
  Rational scale;  // a power of two >= half its largest extent
  double scale_d = 1;
  Vec3d centre_d;
  Vec3d to_world(const std::array<double, 3>& x) const {
    return {centre_d.x + scale_d * x[0], centre_d.y + scale_d * x[1], centre_d.z + scale_d * x[2]};
  }
};

// Inputs: a polyhedron with at least one vertex.
LpFrame lp_frame(const Polyhedron& polyhedron);

}  // namespace regrasp
