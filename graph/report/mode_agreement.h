// Whether two exact graphs of one object and mu, built in different decision modes (the fast path with the
// algebraic fallback, and --exact-only), say the same thing: the differences, one line each.
#pragma once
//
// Must be equal: the combos, every cell's status and component count, the set of candidate links and
// every link's status; every interior cell and link has a witness in both. Need not be equal: the
// witnesses themselves (each path finds its own points), and whether a touching element has a rational
// witness (the algebraic path may know only an algebraic point). So each witness present is instead
// checked exactly against the union volumes: strictly inside all of them for interior, in all of them
// for touching. Method and figures: papers/exact-graph.md §7.

#include "core/polyhedron.h"
#include "graph/switching_graph.h"

#include <string>
#include <vector>

namespace regrasp {

// Inputs: the object and mu both graphs were built for, the two graphs. Output: empty iff they agree.
std::vector<std::string> mode_disagreements(const Polyhedron& polyhedron, const Rational& mu,
                                            const SwitchingGraph& fast, const SwitchingGraph& exact_only);

}  // namespace regrasp
