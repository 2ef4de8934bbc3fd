#include "core/volume.h"

namespace regrasp {

Rational volume(const Polyhedron& polyhedron) {
  Rational six_volume = 0;
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f)
    for (std::size_t k = 1; k + 1 < polyhedron.faces[f].vertices.size(); ++k)
      six_volume += determinant(face_vertex(polyhedron, f, 0), face_vertex(polyhedron, f, k),
                                face_vertex(polyhedron, f, k + 1));
  return six_volume / 6;
}

}  // namespace regrasp
