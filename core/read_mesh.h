// The per-format readers behind read_polyhedron: each turns a file's contents into vertices and
// facets exactly as written (not yet validated), failing with an InputError naming line or record.
#pragma once

#include "core/vec3.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace regrasp {

struct RawMesh {
  std::vector<Vec3q> vertices;
  std::vector<std::vector<std::size_t>> facets;  // 0-based vertex ids, in file order
};

// Inputs: the whole file contents; source (the path, for messages).
RawMesh read_off(std::string_view text, const std::string& source);
RawMesh read_obj(std::string_view text, const std::string& source);
// ASCII or binary, told apart by content; vertices with exactly equal coordinates are welded.
RawMesh read_stl(std::string_view bytes, const std::string& source);

}  // namespace regrasp
