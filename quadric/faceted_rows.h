// The half-spaces of a faceted piece F ⊕ sC (C an inner or outer m-facet pyramid of the friction cone)
// built in doubles, as rows of the double piece LP: the proposer's cheap copy of faceted_volume.
#pragma once
//
// Same facets as papers/faceted.md §2 (face plane, pyramid facets, generator x edge planes), with the
// pyramid's margin 2^-20 and tolerances in place of exact tests: nothing built here is trusted. A row's
// normal a (a double vector, hence exactly rational) gives the exact half-space a·x >= min_F a·v when a
// certificate needs one (exact_row).

#include "core/polyhedron.h"
#include "core/union_volume.h"
#include "quadric/faceted_pyramid.h"
#include "quadric/faceted_volume.h"
#include "quadric/lp_frame.h"

#include <vector>

namespace regrasp {

// Inputs: the frame, polyhedron, a face, its side, mu > 0 as a double, m >= 3.
std::vector<LpRow> faceted_rows(const LpFrame& frame, const Polyhedron& polyhedron, std::size_t face, Side side,
                                double mu, std::size_t m, PyramidKind kind);

// The exact half-space g·x >= b with g = the row's normal (exactly) and b = min over F's corners of g·v:
// valid for F ⊕ sK whenever g is in (sK)*.
HalfSpace exact_row(const LpRow& row, const Polyhedron& polyhedron, std::size_t face);

}  // namespace regrasp
