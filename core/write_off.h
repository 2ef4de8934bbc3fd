// Writes a Polyhedron as OFF with every coordinate exact: an integer, a terminating decimal when the
// denominator is 2^a 5^b, "p/q" otherwise (not standard OFF; read_polyhedron reads all three).
#pragma once

#include "core/polyhedron.h"

#include <ostream>
#include <string>

namespace regrasp {

void write_off(std::ostream& out, const Polyhedron& polyhedron);

// "3", "-0.125", "1/3": the exact text write_off uses for one coordinate.
std::string exact_off_number(const Rational& q);

}  // namespace regrasp
