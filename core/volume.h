// The exact volume of a closed polyhedron whose faces are CCW seen from outside (divergence theorem:
// a sum of signed tetrahedra from the origin over a fan of every face; positive for valid input).
#pragma once

#include "core/polyhedron.h"

namespace regrasp {

Rational volume(const Polyhedron& polyhedron);

}  // namespace regrasp
