#include "core/object_properties.h"

#include <algorithm>
#include <set>
#include <utility>

namespace regrasp {

std::size_t edge_count(const Polyhedron& p) {
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (const Face& f : p.faces)
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      std::size_t a = f.vertices[k], b = f.vertices[(k + 1) % f.vertices.size()];
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  return edges.size();
}

bool is_convex(const Polyhedron& p) {
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const Vec3q& o = face_vertex(p, f, 0);
    for (const Vec3q& v : p.vertices)
      if (dot(v - o, p.faces[f].normal) < 0) return false;  // the internal normal points to the object
  }
  return true;
}

}  // namespace regrasp
