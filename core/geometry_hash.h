// A 64-bit fingerprint of a polyhedron's exact geometry, as 16 hex digits, tying output files to
// the object they were computed for. FNV-1a over a canonical text of vertices and face lists.
#pragma once

#include "core/polyhedron.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace regrasp {

// The canonical text: "v x y z\n" per vertex (lowest-terms rationals), then "f i j k ...\n" per face.
std::string canonical_geometry_text(const Polyhedron& polyhedron);

// 64-bit FNV-1a of the bytes.
std::uint64_t fnv1a_64(std::string_view bytes);

// fnv1a_64(canonical_geometry_text(p)) as 16 lower-case hex digits.
std::string geometry_hash(const Polyhedron& polyhedron);

}  // namespace regrasp
