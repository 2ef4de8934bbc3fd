#include "core/geometry_hash.h"

#include <cstdio>

namespace regrasp {

std::string canonical_geometry_text(const Polyhedron& p) {
  std::string text;
  for (const Vec3q& v : p.vertices) {
    text += "v ";
    text += to_string(v.x);
    text += ' ';
    text += to_string(v.y);
    text += ' ';
    text += to_string(v.z);
    text += '\n';
  }
  for (const Face& face : p.faces) {
    text += "f";
    for (std::size_t v : face.vertices) {
      text += ' ';
      text += std::to_string(v);
    }
    text += "\n";
  }
  return text;
}

std::uint64_t fnv1a_64(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string geometry_hash(const Polyhedron& p) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a_64(canonical_geometry_text(p))));
  return hex;
}

}  // namespace regrasp
