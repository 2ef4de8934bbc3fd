// The exact polyhedron model: rational vertices and convex planar faces with internal normals.
// Faces keep input order (face ids in every output are indices into `faces`).
#pragma once

#include "core/vec3.h"

#include <cstddef>
#include <string>
#include <vector>

namespace regrasp {

struct Face {
  std::vector<std::size_t> vertices;        // indices into Polyhedron::vertices, CCW seen from outside
  Vec3q normal;                             // internal normal: primitive integer vector pointing into the object
  std::vector<std::size_t> source_facets;   // the input facets this face was made of ({i} unless merged)
};

struct Polyhedron {
  std::vector<Vec3q> vertices;
  std::vector<Face> faces;
};

// Vertex `k` of face `f` (k taken modulo the face's size).
inline const Vec3q& face_vertex(const Polyhedron& p, std::size_t f, std::size_t k) {
  const Face& face = p.faces[f];
  return p.vertices[face.vertices[k % face.vertices.size()]];
}

// The internal normals of all faces, in face order: what theta-spanning and the combos are about.
inline std::vector<Vec3q> face_normals(const Polyhedron& p) {
  std::vector<Vec3q> normals;
  normals.reserve(p.faces.size());
  for (const Face& f : p.faces) normals.push_back(f.normal);
  return normals;
}

}  // namespace regrasp
