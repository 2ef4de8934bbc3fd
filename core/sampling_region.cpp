#include "core/sampling_region.h"

#include "core/input_error.h"

#include <algorithm>

namespace regrasp {

bool contains(const Box& box, const Vec3q& x) {
  return box.lo.x <= x.x && x.x <= box.hi.x && box.lo.y <= x.y && x.y <= box.hi.y && box.lo.z <= x.z &&
         x.z <= box.hi.z;
}

bool contains(const Box& outer, const Box& inner) { return contains(outer, inner.lo) && contains(outer, inner.hi); }

Vec3q centre(const Box& box) { return Rational(1, 2) * (box.lo + box.hi); }

Rational largest_extent(const Box& box) {
  const Rational dx = box.hi.x - box.lo.x, dy = box.hi.y - box.lo.y, dz = box.hi.z - box.lo.z;
  return std::max({dx, dy, dz});
}

Box bounding_box(const Polyhedron& polyhedron) {
  if (polyhedron.faces.empty()) throw InputError("bounding box: the polyhedron has no faces");
  const Vec3q& first = polyhedron.vertices[polyhedron.faces.front().vertices.front()];
  Box box{first, first};
  for (const Face& face : polyhedron.faces)
    for (std::size_t v : face.vertices) {
      const Vec3q& p = polyhedron.vertices[v];
      box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y), std::min(box.lo.z, p.z)};
      box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y), std::max(box.hi.z, p.z)};
    }
  return box;
}

Box paper_sampling_region(const Polyhedron& polyhedron, const Rational& factor) {
  if (sgn(factor) <= 0) throw InputError("sampling region: the factor must be positive, got " + to_string(factor));
  const Box box = bounding_box(polyhedron);
  const Rational half = factor * largest_extent(box) / 2;
  const Vec3q c = centre(box), h{half, half, half};
  return {c - h, c + h};
}

}  // namespace regrasp
