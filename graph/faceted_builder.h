// The faceted graph method (SPEC §4, paper §III-D's alternative): every cone replaced by an inner or
// outer m-facet pyramid, every cell and link of the faceted union volumes decided exactly by piece LPs.
//
// A cell is interior if one of its up to 16 pieces is, touching if one touches and none is interior,
// else empty; a link likewise over the 32 pieces of its five faces, skipping a piece when the
// four-face sub-piece of either cell is known to be empty.
#pragma once

#include "core/combos.h"
#include "core/polyhedron.h"
#include "core/progress.h"
#include "graph/switching_graph.h"
#include "quadric/faceted/faceted_pyramid.h"

#include <cstddef>
#include <vector>

namespace regrasp {

struct FacetedOptions {
  std::size_t facets = 16;
  PyramidKind side = PyramidKind::inner;
  Progress* progress = nullptr;  // advanced once per combo and once per candidate link
  // Optional facts from other graphs of the same object, mu and combos that spare LPs; no status changes
  // (papers/faceted.md §5c). `containing`: a graph known to contain this one (for inner: any outer graph or
  // the exact one); its empty cells and links are empty here, unsolved. `points`: a graph whose interior
  // witnesses are tried first; one strictly inside the faceted volumes of a piece (checked exactly) makes
  // the cell or link interior here, with that witness.
  const SwitchingGraph* containing = nullptr;
  const SwitchingGraph* points = nullptr;
};

// Inputs: polyhedron, mu > 0, its combos (sorted), options.
// Output: a cell for every combo and a link for every pair of non-empty cells sharing three faces, each
// with its status for the faceted volumes and a witness (interior: strictly inside every faceted volume of
// one piece; touching: in all of them); components unknown. Method "faceted" with parameters facets and
// side; stats pieces_solved (LPs), link_candidates, links_by_reuse, settled_by_hints; timing cells, links.
// Object left to the caller.
SwitchingGraph build_faceted(const Polyhedron& polyhedron, const Rational& mu, std::vector<Combo> combos,
                             const FacetedOptions& options);

}  // namespace regrasp
