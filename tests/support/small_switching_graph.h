// Test fixture: a small switching graph with interior, touching and isolated cells (tests/graph, tests/plan).
#pragma once

#include "graph/switching_graph.h"

namespace regrasp::testing {

// Cells 0123 (interior), 0124 (interior), 0125 (touching), 1234 (interior), 4567 (interior, isolated).
// Links 0123–0124 (interior), 0124–0125 (touching), 0124–1234 (interior).
inline SwitchingGraph small_graph() {
  SwitchingGraph g;
  g.object = {"cube.off", 8, "abc"};
  g.mu = Rational(1, 5);
  g.combos = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}, {1, 2, 3, 4}, {4, 5, 6, 7}};
  for (const Combo& c : g.combos) g.cells[c].witness = Vec3q{0, 0, 0};  // default status: interior
  g.cells[{0, 1, 2, 5}].status = CellStatus::touching;
  g.links[make_link_key({0, 1, 2, 3}, {0, 1, 2, 4})].witness = Vec3q{1, 2, 3};
  Link& touching = g.links[make_link_key({0, 1, 2, 4}, {0, 1, 2, 5})];
  touching.status = CellStatus::touching;
  touching.witness = Vec3q{0, 0, 0};
  g.links[make_link_key({0, 1, 2, 4}, {1, 2, 3, 4})];  // interior without a witness
  return g;
}

}  // namespace regrasp::testing
