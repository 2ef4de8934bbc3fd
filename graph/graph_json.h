// Writes and reads a SwitchingGraph as the JSON document `regrasp-switching-graph/1` (SPEC §4;
// every key is described in papers/switching-graph-format.md). Rationals are written as "p/q" strings.
#pragma once

#include "graph/switching_graph.h"

#include <iosfwd>
#include <string>

namespace regrasp {

inline constexpr const char* kSwitchingGraphFormat = "regrasp-switching-graph/1";

// Deterministic: keys and arrays sorted, one cell or link per line; equal graphs give equal bytes.
void write_switching_graph(std::ostream& out, const SwitchingGraph& g);
std::string switching_graph_json(const SwitchingGraph& g);

// Reads and validates a document (format, keys, types, rationals, face ids, combos, consistency of the
// counts); `source` names it in messages. With `expected`, the object's face count and geometry hash
// must match it (the graph must be about this object). Throws InputError "<source>: <where>: <why>".
SwitchingGraph read_switching_graph(std::istream& in, const std::string& source,
                                    const ObjectInfo* expected = nullptr);
SwitchingGraph read_switching_graph_file(const std::string& path, const ObjectInfo* expected = nullptr);

}  // namespace regrasp
