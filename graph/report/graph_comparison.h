// Compares a switching graph with a reference graph of the same object and friction: the interior cells
// and links found, missing, spurious and unconfirmed, precision and recall (papers/comparison.md).
//
// Only interior cells and links count (they are the graph's vertices and edges, SPEC §3). A link the
// reference does not list is known to it all the same when one of its two cells is listed as touching or
// empty there: the link's region lies inside each of its cells, so it cannot have interior either.
#pragma once

#include "graph/switching_graph.h"

#include <cstddef>
#include <optional>
#include <string>

namespace regrasp {

// What the reference says of a cell or link the other graph calls interior, or of its own interior ones.
struct ElementCounts {
  std::size_t reference = 0;    // interior in the reference
  std::size_t other = 0;        // interior in the other graph (= found + spurious + unconfirmed)
  std::size_t found = 0;        // interior in both
  std::size_t missing = 0;      // interior in the reference, not interior (or not listed) in the other
  std::size_t spurious = 0;     // interior in the other; touching or empty in the reference (listed or implied)
  std::size_t unconfirmed = 0;  // interior in the other; the reference says nothing about it
  friend bool operator==(const ElementCounts&, const ElementCounts&) = default;
};

// found / (found + spurious): the share of the other graph's claims that the reference can judge and
// confirms. None when the reference can judge none of them.
std::optional<double> precision(const ElementCounts& counts);
// found / reference: the share of the reference's interior elements the other graph has. None if there are none.
std::optional<double> recall(const ElementCounts& counts);

struct GraphComparison {
  ElementCounts cells, links;
  friend bool operator==(const GraphComparison&, const GraphComparison&) = default;
};

// Throws InputError "<other>: cannot compare with <reference>: <why>" when the two graphs are about
// different objects (face count or geometry hash), different mu, or list different combos.
void require_comparable(const SwitchingGraph& reference, const std::string& reference_name,
                        const SwitchingGraph& other, const std::string& other_name);

// Precondition: require_comparable holds (same object, mu and combos).
GraphComparison compare_graphs(const SwitchingGraph& reference, const SwitchingGraph& other);

// The method in a few words, e.g. "faceted m=16 outer", "sampling N=20000 seed 1", "exact".
std::string describe_method(const MethodInfo& method);

}  // namespace regrasp
