// Reads an OFF, OBJ or STL (ASCII or binary) file into a validated Polyhedron, every number exact.
// Throws InputError naming the file, the line or face, and the reason.
#pragma once

#include "core/make_polyhedron.h"

#include <string>

namespace regrasp {

// The format is chosen by the file extension (.off, .obj, .stl; case-insensitive).
Polyhedron read_polyhedron(const std::string& path, const PolyhedronOptions& options = {});

}  // namespace regrasp
