// The independent contact region R(x) = F ∩ Disk(pi(x), mu |h(x)|) of a point x on a face (paper
// §III-A): where a finger on F keeps x inside its inverted friction cone. Exact predicates.
//
// R(x) is non-empty iff x is in the face's union volume (UnionVolume::locate(x) != outside).
#pragma once

#include "core/union_volume.h"

namespace regrasp {

// p in R(x): p on the face's plane, in the closed polygon, and |p - pi(x)|^2 |N|^2 <= mu^2 h'(x)^2,
// tested as |p - x|^2 |N|^2 <= (1 + mu^2) h'(x)^2 (Pythagoras: p - pi(x) is orthogonal to N).
// A point off the plane is not in R(x).
bool in_contact_region(const UnionVolume& u, const Vec3q& x, const Vec3q& p);

// The point of F nearest to pi(x): rational, and a point of R(x) whenever R(x) is non-empty
// (no point of F is closer to the disk's centre).
Vec3q nearest_contact_point(const UnionVolume& u, const Vec3q& x);

}  // namespace regrasp
