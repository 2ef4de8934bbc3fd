// Pictures of a plan like the paper's Fig. 9: one SVG per state (the convex object with back faces culled,
// seen from one fixed direction; the five fingers labelled at their contacts, the free finger apart, the
// concurrency point x0 and the four force lines), an index.html stepping through them, and PNG copies.
#pragma once

#include "core/polyhedron.h"
#include "graph/plan/plan.h"

#include <iosfwd>
#include <string>

namespace regrasp {

// The SVG of state k of the plan (floating point: presentation only).
void write_state_svg(std::ostream& out, const Polyhedron& polyhedron, const Plan& plan, std::size_t k);

// Writes DIR/state-NNN.svg, DIR/state-NNN.png (with rsvg-convert when it is installed) and DIR/index.html.
// Returns false when no PNG converter was found (the SVGs and the page are written regardless).
bool write_plan_pictures(const std::string& directory, const Polyhedron& polyhedron, const Plan& plan);

}  // namespace regrasp
