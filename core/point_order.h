// A strict weak order on exact points (lexicographic in x, y, z), for maps keyed by a point:
// welding STL's vertex soup and finding two vertex ids at one point.
#pragma once

#include "core/vec3.h"

#include <tuple>

namespace regrasp {

struct PointLess {
  bool operator()(const Vec3q& a, const Vec3q& b) const {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  }
};

}  // namespace regrasp
