// The half-spaces of a faceted piece F ⊕ sC (C an inner or outer m-facet pyramid of the friction cone)
// built in doubles, as rows of the double piece LP: the proposer's cheap copy of faceted_volume.
#pragma once
//
// Same facets as papers/faceted.md §2 (face plane, pyramid facets, generator x edge planes), with the
// pyramid's margin 2^-20 and tolerances in place of exact tests: nothing built here is trusted. Each row
// has an exact counterpart for certificates (exact_row), made so that rows meeting at a corner or edge of
// F in doubles meet there exactly too.

#include "core/polyhedron.h"
#include "core/union_volume.h"
#include "quadric/faceted/faceted_pyramid.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/lp_frame.h"

#include <vector>

namespace regrasp {

// What a row is: the face plane, a pyramid facet, or the plane through a polygon edge and a generator.
struct RowKind {
  enum class Type { face_plane, facet, edge } type;
  std::size_t edge = 0;
};

struct FacetedRows {
  std::vector<LpRow> rows;
  std::vector<RowKind> kinds;
};

// Inputs: the frame, polyhedron, a face, its side, mu > 0 as a double, m >= 3.
FacetedRows faceted_rows(const LpFrame& frame, const Polyhedron& polyhedron, std::size_t face, Side side, double mu,
                         std::size_t m, PyramidKind kind);

// The exact half-space g·x >= b = min over F's corners of g·v, valid for F ⊕ sK whenever g is in (sK)*:
// g = s N for the face plane (every corner tight), the row's normal a exactly for a facet, and a made
// exactly orthogonal to edge k for an edge row (both ends of the edge tight).
HalfSpace exact_row(const LpRow& row, const RowKind& kind, const Polyhedron& polyhedron, std::size_t face, Side side);

}  // namespace regrasp
